#pragma once
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"
#include "phong/core/texture_map.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <tiny_obj_loader.h>
#include <vector>

namespace phong {

// What one "newmtl" block says that tinyobjloader does not keep: whether it has an "illum" line
// and that line's number as written (tinyobjloader wraps one beyond int), its Kd and Ks lines,
// and its texture statements (mtl_maps.h).
struct MtlBlock {
    bool hasIllum = false;
    std::string illum;
    bool hasKd = false, hasKs = false;
    // The PBR extension Blender 4 and tinyobjloader write: roughness, metalness, and the IOR line.
    bool hasPr = false, hasPm = false, hasNi = false;
    MaterialMaps maps;                     // paths as written
    std::array<std::uint32_t, kMapSlotCount> mapLines{}; // the line of each map, by slot, for messages
    std::vector<std::string> undrawnMaps;  // disp, decal, ...: named in one warning
    std::vector<std::string> undrawnValues; // the PBR extension's Ps, Pc, ... that are not 0
    std::vector<std::string> undrawnOptions;
    std::vector<std::string> badMaps;      // "line 12: map_Kd: no file name"
};

// MTL's Ka/Kd/Ks are k * O combined; Ns is n. Values above 1 are scaled into [0,1] with a warning.
// `block`: what the editor's own scan of the material's lines found (its illum line, which
// tinyobjloader reads as 0 when missing; its Kd and Ks lines; its texture maps).
Material materialFromMtl(const tinyobj::material_t& m, const MtlBlock& block, const std::string& file,
                         Diagnostics* diagnostics);

} // namespace phong
