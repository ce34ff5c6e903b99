#pragma once
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"

#include <string>
#include <string_view>
#include <tiny_obj_loader.h>

namespace phong {

// MTL's Ka/Kd/Ks are k * O combined; Ns is n. Values above 1 are scaled into [0,1] with a warning.
// `hasIllum`: the material's block has an illum line (tinyobjloader reads a missing one as 0);
// `illumText`: its number as written, for messages.
Material materialFromMtl(const tinyobj::material_t& m, bool hasIllum, std::string_view illumText, const std::string& file,
                         Diagnostics* diagnostics);

} // namespace phong
