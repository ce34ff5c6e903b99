#pragma once
// The debug views that show why a textured part looks as it does (DebugView::TexCoords and the
// map views), as the CPU reference computes them; shaders/phong.frag draws the same.
#include "phong/core/scene.h"
#include "phong/core/texture_image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phong {

// The colour of a point with texture coordinates `uv` of a part in `material`, for a view that
// reads the texture coordinates (viewReadsTexcoords):
// - texcoords: (u, v, 0) with the whole part dropped (fract), so coordinates repeating past 1
//   repeat their colours.
// - map_Ka, map_Kd, map_Ks: the map's linear colour (-o -s -clamp -mm applied), encoded as the
//   output is, so it looks as the image does; 1 (white) where the material has none.
// - map_Ns, map_d, map_Pr: the map's value as data, clamped to [0,1]; 1 where there is none.
// - map_Pm: the metalness as data, clamped to [0,1]; 0 where there is none.
// - bump: the height map's texel (its -imfchan channel, before -bm); 0 where there is none.
// - norm: the normal map's texel as stored, (x, y, z) * 0.5 + 0.5; the flat (0.5, 0.5, 1) where
//   there is none. bump and norm follow normal_maps.h's rule for a map_Bump holding a normal map.
// `hasTexCoords` false (a model without them): texcoords is black, every map is as if absent.
glm::vec3 mapViewColour(DebugView view, OutputEncoding output, const Material& material, const TexCoordSets& uv, bool hasTexCoords,
                        TextureLibrary& textures, TextureFilter filter);

} // namespace phong
