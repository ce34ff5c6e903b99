#pragma once
// The environment by importance sampling: what the viewport's converged view computes at rest
// (app/render/viewport_renderer.h), where the prefiltered chain (environment_lighting.h) is
// replaced by an unbiased estimate of the same integrals, refined frame after frame, and what
// draws measured materials under an environment (a measured BRDF has no lobe to prefilter).
//
// Two ways to pick a direction w, combined by the balance heuristic (Veach 1997: each sample is
// weighted by f / (p_environment + p_lobe), so either strategy covers what the other misses):
// - by the image: a texel in proportion to its luminance times its solid angle (the rows' CDF,
//   then the texel's within its row), then a point uniformly within the texel;
// - by the lobe: cosine-weighted about N for the diffuse sum (and a measured BRDF), the Phong
//   lobe max(R.w, 0)^n about R, or Blinn-Phong's (N.H)^n about N through the half vector.
// lighting.glsl's sampling functions read this class's tables and follow these steps; the CPU
// estimator below is their reference in the tests, and the exact quadrature (ExactEnvironment)
// is the yardstick of both.
#include "phong/core/environment.h"
#include "phong/core/scene.h"

#include <cstdint>
#include <functional>
#include <vector>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phong {

// A direction and its probability density per steradian.
struct DirectionSample {
    glm::vec3 direction{0.0f, 1.0f, 0.0f};
    float pdf = 0.0f;
};

class EnvironmentDistribution {
public:
    // Images wider than this are halved (downsampled: each texel the solid-angle weighted mean of
    // the four it covers) until they fit: 2048 x 1024 keeps a 2k HDR's sun texel for texel.
    static constexpr int kMaxWidth = 2048;

    explicit EnvironmentDistribution(const EnvironmentImage& image);

    // The radiance sampled and evaluated (row 0 at the top, as EnvironmentImage has it).
    const EnvironmentImage& radiance() const { return radiance_; }
    // Per row from the top: P(row <= y), the last 1.
    const std::vector<float>& rowCdf() const { return rowCdf_; }
    // Per row, width values each: P(column <= x | row), each row's last 1.
    const std::vector<float>& columnCdf() const { return columnCdf_; }
    // Per texel (row from the top): the probability of picking it.
    const std::vector<float>& texelProbability() const { return probability_; }

    // The direction (in the image's frame) for a uniform point u in [0,1)^2, and its density.
    DirectionSample sample(glm::vec2 u) const;
    // The density sample() has at `direction` (unit, image frame).
    float pdf(glm::vec3 direction) const;

private:
    EnvironmentImage radiance_;
    std::vector<float> rowCdf_, columnCdf_, probability_;
};

// The lobes' samplers, each a unit direction and its density for a uniform point u in [0,1)^2.
DirectionSample sampleCosine(glm::vec3 N, glm::vec2 u);
float cosinePdf(glm::vec3 N, glm::vec3 w);
DirectionSample samplePhongLobe(glm::vec3 R, float n, glm::vec2 u);
float phongLobePdf(glm::vec3 R, float n, glm::vec3 w);
// Blinn-Phong: H drawn with density (n + 1) / 2pi (N.H)^n about N, w the reflection of V about H.
DirectionSample sampleBlinnLobe(glm::vec3 N, glm::vec3 V, float n, glm::vec2 u);
float blinnLobePdf(glm::vec3 N, glm::vec3 V, float n, glm::vec3 w);

// A stratified set of `count` uniform points in [0,1)^2 from a fixed seed: a jittered grid
// (count rounded down to a square), in random order.
std::vector<glm::vec2> stratifiedPoints(int count, std::uint32_t seed);

// The light the environment adds to the diffuse and specular sums at unit N seen along unit V
// (world space) with shininess n, as EnvironmentLighting::light defines it (the scene's shading
// model, rotation, intensity and Fatt; specular 0 where w.N <= 0), estimated from `samples`
// sample pairs (one by the image, one by each lobe) at a fixed seed.
struct SampledEnvironmentLight {
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};
SampledEnvironmentLight sampleEnvironmentLight(const EnvironmentDistribution& distribution, const Scene& scene,
                                               glm::vec3 N, glm::vec3 V, float n, int samples, std::uint32_t seed);

// integral L(w) f(w) (N.w) dw over w.N > 0 for any reflectance f (a measured BRDF), in world
// space under the scene's rotation, intensity and Fatt, by the image and the cosine lobe.
glm::vec3 sampleEnvironmentReflection(const EnvironmentDistribution& distribution, const Scene& scene, glm::vec3 N,
                                      const std::function<glm::vec3(glm::vec3 w)>& reflectance, int samples,
                                      std::uint32_t seed);

} // namespace phong
