#pragma once
// The files of data/, embedded into the binary at build time (data/CMakeLists.txt).
#include <cstddef>
#include <string_view>
#include <vector>

namespace phong::data {

struct ShippedFile {
    std::string_view name; // the path under data/, e.g. "measured/merl-nbrdf.json"
    const char* bytes;     // NUL-terminated
    std::size_t size;      // bytes, the NUL not counted

    std::string_view contents() const { return {bytes, size}; }
};

// Every shipped file, sorted by name.
const std::vector<ShippedFile>& embedded();
// The file `name`, or nullptr.
const ShippedFile* shippedFile(std::string_view name);

} // namespace phong::data
