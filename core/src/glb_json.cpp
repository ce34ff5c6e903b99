#include "glb_json.h"

#include <cstdint>
#include <cstring>

namespace phong {

std::string withJsonReplaced(const std::string& bytes, bool binary, std::string json) {
    if (!binary) return json;
    while (json.size() % 4) json.push_back(' ');
    std::uint32_t oldJson = 0;
    std::memcpy(&oldJson, bytes.data() + 12, 4);
    const std::size_t restAt = 20 + ((static_cast<std::size_t>(oldJson) + 3) / 4) * 4;
    const std::string rest = restAt < bytes.size() ? bytes.substr(restAt) : std::string();
    const std::uint32_t header[5] = {0x46546C67u, 2u, static_cast<std::uint32_t>(20 + json.size() + rest.size()),
                                     static_cast<std::uint32_t>(json.size()), 0x4E4F534Au};
    std::string out(reinterpret_cast<const char*>(header), sizeof header);
    out += json;
    out += rest;
    return out;
}

} // namespace phong
