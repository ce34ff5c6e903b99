#pragma once
// Fitting a material to a reference image: "make my material look like this". The renderer draws
// the scene's surfaces once (a point and a normal per covered pixel); this finds the material
// (Oa, Od, Os, ka, kd, ks, n) whose equation (7) at those points, under the scene's lights, shading
// model, energy setting and output encoding, best matches the reference pixels.
//
// Method. At a fixed n each channel's I = (ka Oa) la + (kd Od) D + (ks Os) S(n) is linear in the
// three combined reflectances (D and S(n) include an environment's light, as the renderer draws
// it), so they come in closed form: a least-squares solve of a 3x3 system,
// bounded to [0, 1] by trying every bound set (27 small solves), weighted by the square of the
// encoding's slope at the reference value so the error is measured in the output's encoding.
// Reference values at 255 are clipped (the true value is anything above) and left out of their
// channel. n is searched over log n: a coarse grid of 48 values from kShininessMin to
// kShininessMax first, so the search does not stop in a local minimum, then golden-section
// refinement around the best. Every step is sequential and deterministic: the same inputs give
// the same result, bit for bit.
#include "phong/core/environment_lighting.h"
#include "phong/core/material.h"
#include "phong/core/scene.h"

#include <functional>
#include <glm/vec3.hpp>
#include <span>

namespace phong {

// One covered pixel: the surface there and the reference's colour, encoded, in [0, 1].
struct FitSample {
    glm::vec3 position; // world space
    glm::vec3 normal;   // need not be unit length or face the viewer; bump and normal maps applied
    glm::vec3 reference;
    // The material's maps at the sample (texture_map.h's rule: each multiplies its term), which
    // the fit holds fixed while it finds the scalars and colours they multiply: the fitted
    // material with these maps gives the reference. 1 where the material has no map.
    glm::vec3 ambientMap{1.0f}, diffuseMap{1.0f}, specularMap{1.0f};
    float shininessMap = 1.0f;
};

struct FitResult {
    Material material;
    double rmse = 0.0;     // in 8-bit units, over every sample and channel, the fit's own prediction against the reference
    double p99Error = 0.0; // the 99th percentile of the samples' largest channel error, 8-bit units
    int iterations = 0;    // values of n tried
    bool cancelled = false;
};

// Called after each value of n with the fraction done; returning false cancels the fit (the
// result then holds the best material so far, and `cancelled`).
using FitProgress = std::function<bool(float fraction)>;

// The colour `material` gives at a sample, in the output's encoding: the sample's maps applied by
// the MTL rule, as the renderer draws it. The fit's errors and the Fit panel's difference map.
// `environment`: the scene's environment as the renderer draws it (PhongRenderer's), where the
// scene has one; without it the environment adds nothing.
glm::vec3 fitPrediction(const Scene& scene, const Material& material, const FitSample& sample,
                        const EnvironmentLighting* environment = nullptr);

// `start` gives the name and whatever the samples cannot tell (the ambient colour when la is 0, say).
FitResult fitMaterial(const Scene& scene, const Material& start, std::span<const FitSample> samples,
                      const FitProgress& progress = {}, const EnvironmentLighting* environment = nullptr);

} // namespace phong
