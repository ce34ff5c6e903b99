#pragma once
// The environment's share of equation (7) at a point, two ways behind one interface:
// - ExactEnvironment: the integral itself, by quadrature (evaluateEnvironment, reference.h), the
//   yardstick;
// - EnvironmentLighting: as the renderer draws it. Its prefiltered chain is laid out as the GPU
//   holds it (every level resampled to the largest level's size, row 0 at the bottom, each value
//   rounded to the half float it is stored as) with the horizon table, and read on the CPU as
//   lighting.glsl reads them (bilinear, repeating across u, clamped at the poles, linear in
//   log2 n). Made once per image: the renderer uploads its arrays, the fit predicts with it and
//   the inspector reports it, so all three see the same numbers.
#include "phong/core/environment.h"
#include "phong/core/environment_sampling.h"
#include "phong/core/scene.h"

#include <array>
#include <vector>
#include <glm/vec3.hpp>

namespace phong {

inline constexpr int kHorizonElevations = 48; // the horizon table's rows: elevations from -90 to 90 degrees

// The environment's diffuse and specular terms at a point.
struct EnvironmentShare {
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};

class EnvironmentShading {
public:
    virtual ~EnvironmentShading() = default;
    // At unit normal N (turned toward the viewer) seen along unit V, both in world space.
    virtual EnvironmentShare share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const = 0;
};

// The exact integral over `image` (scene.environment's, unturned). Holds a reference: the image
// outlives it.
class ExactEnvironment final : public EnvironmentShading {
public:
    explicit ExactEnvironment(const EnvironmentImage& image) : image_(image) {}
    EnvironmentShare share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const override;

private:
    const EnvironmentImage& image_;
};

// The estimate by importance sampling (environment_sampling.h, sampleEnvironmentLight) times the
// material's coefficients, colours and lobe scales: what the converged view draws. Holds a
// reference: the distribution outlives it.
class SampledEnvironment final : public EnvironmentShading {
public:
    SampledEnvironment(const EnvironmentDistribution& distribution, int samples, std::uint32_t seed = 1)
        : distribution_(distribution), samples_(samples), seed_(seed) {}
    EnvironmentShare share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const override;

private:
    const EnvironmentDistribution& distribution_;
    int samples_;
    std::uint32_t seed_;
};

// The light the environment adds to the diffuse and specular sums, before kd Od and ks Os and
// the energy normalisation's lobe scales (so that a fit can solve for those): what addEnvironment
// in lighting.glsl adds.
struct EnvironmentLight {
    glm::vec3 diffuse{0.0f};  // factor pi A(N, 1)
    glm::vec3 specular{0.0f}; // factor (the lobe's integral) (its share above the horizon) A(R, n)
};

class EnvironmentLighting final : public EnvironmentShading {
public:
    explicit EnvironmentLighting(const EnvironmentImage& image);

    int width() const { return width_; }
    int height() const { return height_; }
    // kEnvironmentLevels layers of width x height RGB texels in GL's row order: the GPU's upload.
    const std::vector<float>& texels() const { return texels_; }
    // kEnvironmentLevels rows of kHorizonElevations: lobeShareAbove per level and elevation.
    const std::vector<float>& horizon() const { return *horizon_; }
    // The image's luminance distribution, for the converged view's and the measured materials'
    // sampling (environment_sampling.h): made with the chain, uploaded beside it.
    const EnvironmentDistribution& distribution() const { return distribution_; }

    // A(R, n): the lobe-weighted mean radiance about R, in the image's frame.
    glm::vec3 lobeMean(glm::vec3 R, float n) const;
    // The share of the lobe of n about R above a surface where R.N = `RdotN`.
    float aboveHorizon(float RdotN, float n) const;
    // At unit N seen along unit V (world space) with shininess n, under the scene's shading
    // model, rotation, intensity and Fatt.
    EnvironmentLight light(const Scene& scene, glm::vec3 N, glm::vec3 V, float n) const;
    // The n-independent part of light().specular at a point: the lobe's mean and its share above
    // the horizon read at every level of the chain, so that a fit trying many n reads the
    // textures once per sample. specularAt(levels, n) is light(...).specular, bit for bit.
    struct SpecularLevels {
        std::array<glm::vec3, kEnvironmentLevels> mean;
        std::array<float, kEnvironmentLevels> above;
    };
    SpecularLevels specularLevels(const Scene& scene, glm::vec3 N, glm::vec3 V) const;
    glm::vec3 specularAt(const Scene& scene, const SpecularLevels& levels, float n) const;
    // light() times the material's coefficients, colours and lobe scales: the terms as drawn.
    EnvironmentShare share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const override;

private:
    glm::vec3 texel(int level, int x, int y) const;
    // Bilinear in level `level` at uv (GL_LINEAR, repeating across u, clamped in v).
    glm::vec3 sampleLevel(int level, glm::vec2 uv) const;
    // The horizon table's row `level` at R.N, linear across the elevations.
    float horizonRow(int level, float RdotN) const;

    int width_ = 0, height_ = 0;
    std::vector<float> texels_;
    const std::vector<float>* horizon_; // the same for every image: made once
    EnvironmentDistribution distribution_;
};

} // namespace phong
