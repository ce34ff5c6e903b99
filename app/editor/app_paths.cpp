#include "app_paths.h"

#include <cstdio>
#include <cstdlib>

namespace phong {
namespace {

std::filesystem::path xdg(const char* variable, const char* fallbackUnderHome) {
    if (const char* v = std::getenv(variable); v && *v) return std::filesystem::path(v) / "phong-editor";
    const char* home = std::getenv("HOME");
    const std::filesystem::path base = home && *home ? std::filesystem::path(home) : std::filesystem::temp_directory_path();
    return base / fallbackUnderHome / "phong-editor";
}

} // namespace

AppPaths AppPaths::fromEnvironment() {
    return AppPaths{xdg("XDG_CONFIG_HOME", ".config"), xdg("XDG_DATA_HOME", ".local/share"),
                    xdg("XDG_STATE_HOME", ".local/state")};
}

std::filesystem::path firstFreeNumbered(const std::filesystem::path& folder, const std::string& stem,
                                        const std::string& extension) {
    for (int i = 1;; ++i) {
        char number[16];
        std::snprintf(number, sizeof number, "-%04d", i);
        std::filesystem::path candidate = folder / (stem + number + extension);
        std::error_code ec;
        if (!std::filesystem::exists(std::filesystem::symlink_status(candidate, ec))) return candidate;
    }
}

} // namespace phong
