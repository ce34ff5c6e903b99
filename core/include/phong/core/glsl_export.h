#pragma once
// A material as a self-contained GLSL fragment shader ("Copy as GLSL", --export-material glsl):
// equation (7) per fragment with the material's values as constants and the lights as uniforms,
// the seed's shader with its mistakes corrected (README.md, its opening). It compiles on its own as a
// GLSL 3.30 core fragment stage (tests: glslangValidator).
#include "phong/core/material.h"
#include "phong/core/scene.h"

#include <string>

namespace phong {

// The largest light count the exported shader's uniform arrays hold.
inline constexpr int kGlslExportMaxLights = 16;

// The shader for `material` as `scene` draws it: its shading model's specular term ((R.V)^n, or
// (N.H)^n for Blinn-Phong; Gouraud is exported per fragment too), the energy normalisation's
// scale folded into kd and ks, and the output's encoding (sRGB encoded at the end for "srgb").
// Texture maps are not sampled: they are named in a comment, and the constants are the values
// the maps multiply.
std::string materialToGlsl(const Material& material, const Scene& scene);

} // namespace phong
