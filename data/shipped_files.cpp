// Finding a shipped file by name (shipped_files.h); the table itself is generated.
#include "phong/data/shipped_files.h"

#include <algorithm>

namespace phong::data {

const ShippedFile* shippedFile(std::string_view name) {
    const std::vector<ShippedFile>& files = embedded();
    const auto it = std::lower_bound(files.begin(), files.end(), name, [](const ShippedFile& f, std::string_view n) { return f.name < n; });
    return it != files.end() && it->name == name ? &*it : nullptr;
}

} // namespace phong::data
