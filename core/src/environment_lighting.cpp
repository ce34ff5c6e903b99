#include "phong/core/environment_lighting.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

namespace phong {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// What an RGB16F texel keeps of a float.
float asHalf(float value) { return glm::unpackHalf1x16(glm::packHalf1x16(value)); }

// The chain's level for shininess n, as the shaders have it: log2 n, from 0 to the last level.
float levelOf(float n) { return std::clamp(std::log2(std::max(n, 1.0f)), 0.0f, static_cast<float>(kEnvironmentLevels - 1)); }

// The horizon table is the same for every image, and takes a third of a second: made once, on
// first use, and never changed after (a function-local constant, not mutable state).
const std::vector<float>& sharedHorizonTable() {
    static const std::vector<float> table = horizonTable(kHorizonElevations);
    return table;
}

} // namespace

EnvironmentShare ExactEnvironment::share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const {
    return evaluateEnvironment(scene, material, image_, N, V);
}

EnvironmentLighting::EnvironmentLighting(const EnvironmentImage& image)
    : horizon_(&sharedHorizonTable()), distribution_(image) {
    const EnvironmentLobes lobes = environmentLobes(image);
    // Every level at the largest level's size: a 2D array's layers are one size, and a level's
    // values vary no faster than its lobe, so bilinear resampling keeps them.
    for (const EnvironmentImage& level : lobes.levels) width_ = std::max(width_, level.width), height_ = std::max(height_, level.height);
    texels_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3u * kEnvironmentLevels);
    for (int k = 0; k < kEnvironmentLevels; ++k) {
        const EnvironmentImage& level = lobes.levels[static_cast<std::size_t>(k)];
        for (int y = 0; y < height_; ++y) // GL's row 0 is the bottom: v = 0, straight down
            for (int x = 0; x < width_; ++x) {
                const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(width_), (static_cast<float>(y) + 0.5f) / static_cast<float>(height_));
                const glm::vec3 c = level.width == width_ ? level.at(x, height_ - 1 - y) : level.sample(uv);
                const std::size_t at = ((static_cast<std::size_t>(k) * static_cast<std::size_t>(height_) + static_cast<std::size_t>(y)) *
                                            static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3u;
                for (int i = 0; i < 3; ++i) texels_[at + static_cast<std::size_t>(i)] = asHalf(c[i]);
            }
    }
}

glm::vec3 EnvironmentLighting::texel(int level, int x, int y) const {
    const std::size_t at = ((static_cast<std::size_t>(level) * static_cast<std::size_t>(height_) + static_cast<std::size_t>(y)) *
                                static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3u;
    return {texels_[at], texels_[at + 1], texels_[at + 2]};
}

glm::vec3 EnvironmentLighting::sampleLevel(int level, glm::vec2 uv) const {
    // GL_LINEAR: texel centres at (i + 0.5) / size; GL_REPEAT across u, GL_CLAMP_TO_EDGE in v.
    const float fx = uv.x * static_cast<float>(width_) - 0.5f, fy = uv.y * static_cast<float>(height_) - 0.5f;
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    const auto wrapX = [&](int x) { return ((x % width_) + width_) % width_; };
    const auto clampY = [&](int y) { return std::clamp(y, 0, height_ - 1); };
    const glm::vec3 bottom = glm::mix(texel(level, wrapX(x0), clampY(y0)), texel(level, wrapX(x0 + 1), clampY(y0)), tx);
    const glm::vec3 top = glm::mix(texel(level, wrapX(x0), clampY(y0 + 1)), texel(level, wrapX(x0 + 1), clampY(y0 + 1)), tx);
    return glm::mix(bottom, top, ty);
}

glm::vec3 EnvironmentLighting::lobeMean(glm::vec3 R, float n) const {
    const glm::vec2 uv = equirectUv(R);
    const float level = levelOf(n);
    const int below = std::min(static_cast<int>(level), kEnvironmentLevels - 2);
    return glm::mix(sampleLevel(below, uv), sampleLevel(below + 1, uv), level - static_cast<float>(below));
}

float EnvironmentLighting::horizonRow(int level, float RdotN) const {
    // The shader's lookup: the elevation's texel coordinate is e (rows - 1), the level's is k.
    const float e = std::asin(std::clamp(RdotN, -1.0f, 1.0f)) / kPi + 0.5f;
    const float fx = e * static_cast<float>(kHorizonElevations - 1);
    const int x0 = std::min(static_cast<int>(fx), kHorizonElevations - 2);
    const float tx = fx - static_cast<float>(x0);
    const auto at = [&](int x) { return (*horizon_)[static_cast<std::size_t>(level * kHorizonElevations + x)]; };
    return std::lerp(at(x0), at(x0 + 1), tx);
}

float EnvironmentLighting::aboveHorizon(float RdotN, float n) const {
    const float fy = levelOf(n);
    const int y0 = std::min(static_cast<int>(fy), kEnvironmentLevels - 2);
    return std::lerp(horizonRow(y0, RdotN), horizonRow(y0 + 1, RdotN), fy - static_cast<float>(y0));
}

EnvironmentLighting::SpecularLevels EnvironmentLighting::specularLevels(const Scene& scene, glm::vec3 N, glm::vec3 V) const {
    const glm::vec3 R = 2.0f * glm::dot(N, V) * N - V;
    const glm::vec2 uv = equirectUv(unrotated(R, scene.environment.rotationDeg));
    SpecularLevels levels;
    for (int k = 0; k < kEnvironmentLevels; ++k) {
        levels.mean[static_cast<std::size_t>(k)] = sampleLevel(k, uv);
        levels.above[static_cast<std::size_t>(k)] = horizonRow(k, glm::dot(R, N));
    }
    return levels;
}

glm::vec3 EnvironmentLighting::specularAt(const Scene& scene, const SpecularLevels& levels, float n) const {
    const bool blinn = scene.shading == ShadingModel::BlinnPhong;
    const float lobeN = blinn ? 0.25f * n : n, integral = blinn ? 8.0f * kPi / (n + 2.0f) : 2.0f * kPi / (n + 1.0f);
    const float level = levelOf(lobeN);
    const std::size_t below = static_cast<std::size_t>(std::min(static_cast<int>(level), kEnvironmentLevels - 2));
    const float t = level - static_cast<float>(below);
    const float above = std::lerp(levels.above[below], levels.above[below + 1], t);
    return environmentFactor(scene) * integral * above * glm::mix(levels.mean[below], levels.mean[below + 1], t);
}

EnvironmentLight EnvironmentLighting::light(const Scene& scene, glm::vec3 N, glm::vec3 V, float n) const {
    const float f = environmentFactor(scene), rotation = scene.environment.rotationDeg;
    const glm::vec3 R = 2.0f * glm::dot(N, V) * N - V;
    EnvironmentLight light;
    light.diffuse = f * kPi * lobeMean(unrotated(N, rotation), 1.0f);
    // Blinn-Phong's (N.H)^n taken as the Phong lobe of n / 4 about R, scaled to its integral
    // 8pi / (n + 2); Phong's lobe integrates to 2pi / (n + 1).
    const bool blinn = scene.shading == ShadingModel::BlinnPhong;
    const float lobeN = blinn ? 0.25f * n : n, integral = blinn ? 8.0f * kPi / (n + 2.0f) : 2.0f * kPi / (n + 1.0f);
    light.specular = f * integral * aboveHorizon(glm::dot(R, N), lobeN) * lobeMean(unrotated(R, rotation), lobeN);
    return light;
}

EnvironmentShare EnvironmentLighting::share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const {
    const EnvironmentLight l = light(scene, N, V, material.n);
    const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, material.n);
    return {scale.diffuse * material.kd * material.Od * l.diffuse, scale.specular * material.ks * material.Os * l.specular};
}

} // namespace phong
