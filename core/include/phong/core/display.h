#pragma once
// The display transform: what turns the equation's I_p (radiance, unbounded) into the value a
// pixel is written with. exposure (EV) scales, the tone map brings it into [0,1], the output
// encoding (reference.h, encodeOutput) writes it linear or sRGB. The shaders compute the same
// (shaders/display.glsl); docs/file-formats.md gives each formula and its source.
#include "phong/core/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace phong {

// 2^ev: the factor an exposure of `ev` stops applies.
float exposureScale(float ev);

// The tone curve alone, on linear radiance; every result is in [0,1] (None clamps).
glm::vec3 applyToneMap(ToneMap toneMap, glm::vec3 linear);

// The whole transform for a pixel that shows light (the full equation or one of its terms):
// exposure, tone map, then the scene's output encoding. The background, the normals and the map
// views are not light: they are only encoded (encodeOutput).
glm::vec3 displayLight(const Scene& scene, glm::vec3 linear);

// The inverse, for reading a reference image as light (the fit): the linear I_p that
// displayLight turns into `shown` (each channel in [0,1]). Where the transform saturates (None's
// clamp at 1, a curve's asymptote) the result is the value that first reaches it.
glm::vec3 inverseDisplayLight(const Scene& scene, glm::vec3 shown);

// displayLight's derivative at `linear`: column c is how the three shown channels move with
// channel c of the light. Curves like PBR Neutral and AgX mix the channels, so it is not diagonal.
glm::mat3 displayJacobian(const Scene& scene, glm::vec3 linear);

} // namespace phong
