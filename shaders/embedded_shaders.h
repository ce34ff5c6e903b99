#pragma once
// The GLSL files of shaders/, embedded into the binary at build time.
#include <cstddef>
#include <string_view>
#include <vector>

namespace phong::shaders {

struct EmbeddedShader {
    std::string_view name; // file name, e.g. "phong.frag"
    const char* source;    // NUL-terminated
    std::size_t size;      // bytes, the NUL not counted
};

const std::vector<EmbeddedShader>& embedded();

} // namespace phong::shaders
