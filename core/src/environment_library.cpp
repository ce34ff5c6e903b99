#include "phong/core/environment_library.h"

#include <algorithm>

namespace phong {

std::shared_ptr<const EnvironmentLighting> EnvironmentLibrary::lighting(const Environment& environment, Diagnostics* diagnostics) {
    std::filesystem::file_time_type written{};
    if (!isBuiltinEnvironment(environment.file)) {
        std::error_code ec;
        written = std::filesystem::last_write_time(environment.file, ec); // a missing file: the reading says so
    }
    const auto it = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const Entry& e) { return e.file == environment.file && e.sun == environment.sun; });
    if (it != entries_.end() && it->written == written) {
        std::rotate(it, it + 1, entries_.end()); // the most recently used last
        return entries_.back().lighting;
    }
    if (it != entries_.end()) entries_.erase(it);
    auto lighting = std::make_shared<const EnvironmentLighting>(environmentImage(environment, diagnostics));
    if (entries_.size() == kKept) entries_.erase(entries_.begin());
    entries_.push_back({environment.file, environment.sun, written, lighting});
    return lighting;
}

} // namespace phong
