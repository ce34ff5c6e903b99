#pragma once
// A pass's two builds of one program, plain and TEXTURED (texture_maps.glsl), each compiled the
// first time a draw needs it. `build(textured)` makes one; rebuild() makes every one built so far
// again, all before replacing any, so a shader that fails to compile leaves the old ones drawing.
#include "phong/core/material.h"

#include <string>
#include <utility>
#include <vector>

namespace phong {

// The #defines of a geometry program built from the lighting programs' files (for their
// Material struct and vertex stage) that reads no light: the G-buffer and the textured picking
// pass; TEXTURED added for the textured build.
inline std::vector<std::string> geometryDefines(bool textured) {
    std::vector<std::string> d = {"LIGHT_CAPACITY 0", "MATERIAL_CAPACITY " + std::to_string(kMaxMaterials)};
    if (textured) d.emplace_back("TEXTURED");
    return d;
}

template <typename Program>
class ProgramPair {
public:
    template <typename Build>
    const Program& get(bool textured, Build&& build) {
        Program& p = programs_[textured ? 1 : 0];
        if (!p.program) p = build(textured);
        return p;
    }
    template <typename Build>
    void rebuild(Build&& build) {
        Program plain = programs_[0].program ? build(false) : Program{};
        Program textured = programs_[1].program ? build(true) : Program{};
        programs_[0] = std::move(plain);
        programs_[1] = std::move(textured);
    }

private:
    Program programs_[2]; // plain, textured
};

} // namespace phong
