#pragma once
// What a material's bump and normal maps do to the normal (docs/file-formats.md, "Bump and
// normal maps"), computed the same way by the CPU reference as by shaders/texture_maps.glsl.
//
// In the tangent frame of the point (N the interpolated normal, T its tangent along u, w the
// bitangent's sign; mesh.h's computeTangents, MikkTSpace's convention: B = w cross(N, T)):
// - a normal map ("norm") holds a tangent-space vector per texel, rgb = (x, y, z) * 0.5 + 0.5,
//   read linearly; the normal is normalize(bm x T + bm y B + z N), with N, T and B as
//   interpolated (not normalised), as MikkTSpace's bakers expect. -bm scales x and y (1: as baked).
// - a bump map ("bump") holds heights; its slope per texel, by central differences at the base
//   level, (h(s + 1 texel) - h(s - 1 texel)) / 2 along each axis, times -bm, tilts the normal:
//   normalize(N - bm (dh/ds T + dh/dt B)) with N, T and B unit. A height of 1 is thus a rise of
//   bm texel widths: the same look at any image size.
// - a "map_Bump" whose image holds a normal map (looksLikeNormalMap) is drawn as "norm".
#include "phong/core/material.h"
#include "phong/core/texture_image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace phong {

// An image whose texels are unit vectors around +Z once decoded (2 rgb - 1): not grey (a bump
// map's texels have r = g = b), and at least 95 % of its texels of length 0.8 to 1.2 with z > 0.
bool looksLikeNormalMap(const TextureImage& image);

// The maps that change the normal, after the rule above: `normal` the map drawn as a normal map
// (norm, or a map_Bump holding one where there is no norm), `bump` the one drawn as heights.
struct NormalChangingMaps {
    const TextureMap* normal = nullptr;
    const TextureMap* bump = nullptr;
    bool bumpIsNormalMap = false; // map_Bump holds a normal map: `normal` is it
    explicit operator bool() const { return normal || bump; }
};
NormalChangingMaps normalChangingMaps(const Material& material, TextureLibrary& textures);

// The unit normal at texture coordinates `uv` with the material's normal and bump maps applied
// (the normal map first, then the bump map's tilt); N itself, normalised, where there are none.
glm::vec3 perturbedNormal(const Material& material, glm::vec3 N, glm::vec4 tangent, const TexCoordSets& uv, TextureLibrary& textures,
                          TextureFilter filter);

} // namespace phong
