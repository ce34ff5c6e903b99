// Fitting a material to pixels: round trips through the CPU reference (the 8-bit references a
// render would give) for dull, glossy, metal-like and coloured-highlight materials, n from 2 to
// 1000, both encodings and both per-pixel shading models.
#include "phong/core/material_fit.h"
#include "phong/core/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <gtest/gtest.h>

using namespace phong;

namespace {

// The visible half of the unit sphere seen from the default camera, as a width x width image would
// sample it, each pixel's reference the reference's colour rounded to 8 bits.
std::vector<FitSample> sphereSamples(const Scene& scene, const Material& m, int width, const EnvironmentShading* environment = nullptr) {
    std::vector<FitSample> samples;
    const glm::vec3 eye = scene.camera.eye;
    for (int y = 0; y < width; ++y)
        for (int x = 0; x < width; ++x) {
            // A ray through the pixel, orthographic enough: the point on the sphere's front.
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width) * 2.4f - 1.2f;
            const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(width) * 2.4f - 1.2f;
            const float r2 = u * u + v * v;
            if (r2 >= 1.0f) continue;
            const glm::vec3 P(u, v, std::sqrt(1.0f - r2));
            glm::vec3 c = shadeReference(scene, m, P, P, eye, nullptr, environment);
            for (int ch = 0; ch < 3; ++ch) c[ch] = std::round(c[ch] * 255.0f) / 255.0f;
            samples.push_back({P, P, c});
        }
    return samples;
}

Material named(glm::vec3 Od, float kd, glm::vec3 Os, float ks, float n, float ka = 0.1f) {
    Material m;
    m.Oa = Od;
    m.Od = Od, m.kd = kd;
    m.Os = Os, m.ks = ks;
    m.n = n, m.ka = ka;
    return m;
}

} // namespace

// A reference made under a tone map and an exposure (the editor's new scenes use PBR Neutral)
// is read back through the transform's inverse: the material comes back as without one.
TEST(MaterialFit, RecoversTheMaterialThroughEachToneMapAndAnExposure) {
    const Material materials[] = {
        named({0.8f, 0.1f, 0.1f}, 0.6f, {1, 1, 1}, 0.6f, 73.0f),
        named({0.9f, 0.7f, 0.3f}, 0.3f, {1.0f, 0.8f, 0.4f}, 0.9f, 230.0f),
    };
    for (const ToneMap toneMap : {ToneMap::Neutral, ToneMap::Aces, ToneMap::Agx})
        for (const Material& truth : materials) {
            Scene scene = defaultScene();
            scene.output = OutputEncoding::Srgb;
            scene.toneMap = toneMap;
            scene.exposure = 0.5f; // the highlight well into each curve's shoulder
            const std::vector<FitSample> samples = sphereSamples(scene, truth, 128);
            const FitResult fit = fitMaterial(scene, Material{}, samples);
            const std::string what = std::string(toString(toneMap)) + " n=" + std::to_string(truth.n);
            EXPECT_LE(fit.rmse, 1.0) << what;
            EXPECT_NEAR(fit.material.n, truth.n, truth.n * 0.03f) << what;
            EXPECT_NEAR(fit.material.kd * fit.material.Od.r, truth.kd * truth.Od.r, 0.02f) << what;
            EXPECT_NEAR(fit.material.ks * fit.material.Os.g, truth.ks * truth.Os.g, 0.05f) << what;
        }
}

// Under an environment (the built-in studio, as a new scene has it), alone and with the lights:
// its light is in the prediction, so a reference lit by it gives its material back. The
// references are the environment as drawn (EnvironmentLighting, what the renderer's pixels are).
TEST(MaterialFit, RecoversTheMaterialUnderAnEnvironmentAloneOrWithLights) {
    const EnvironmentLighting studio(builtinEnvironment("studio"));
    const Material materials[] = {
        named({0.8f, 0.1f, 0.1f}, 0.6f, {1, 1, 1}, 0.6f, 73.0f),
        named({0.9f, 0.7f, 0.3f}, 0.3f, {1.0f, 0.8f, 0.4f}, 0.9f, 230.0f),
    };
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong})
        for (const bool lights : {false, true})
            for (const Material& truth : materials) {
                Scene scene = starterScene();
                scene.camera.eye = {0.0f, 0.0f, 5.0f};
                scene.camera.target = glm::vec3(0.0f);
                scene.shading = shading;
                scene.environment.rotationDeg = 30.0f;
                if (!lights) scene.lights.clear();
                const std::vector<FitSample> samples = sphereSamples(scene, truth, 128, &studio);
                const FitResult fit = fitMaterial(scene, Material{}, samples, {}, &studio);
                const std::string what = std::string(toString(shading)) + (lights ? " with lights" : " alone") + " n=" + std::to_string(truth.n);
                EXPECT_LE(fit.rmse, 1.0) << what;
                EXPECT_NEAR(fit.material.n, truth.n, truth.n * 0.05f) << what;
                EXPECT_NEAR(fit.material.kd * fit.material.Od.r, truth.kd * truth.Od.r, 0.02f) << what;
                EXPECT_NEAR(fit.material.ks * fit.material.Os.g, truth.ks * truth.Os.g, 0.05f) << what;
            }
}

TEST(MaterialFit, RoundTripsThroughTheReferenceForVariedMaterialsModelsAndEncodings) {
    const Material materials[] = {
        named({0.6f, 0.5f, 0.4f}, 0.9f, {1, 1, 1}, 0.05f, 2.0f),           // dull
        named({0.8f, 0.1f, 0.1f}, 0.6f, {1, 1, 1}, 0.6f, 73.0f),           // glossy plastic
        named({0.9f, 0.7f, 0.3f}, 0.3f, {1.0f, 0.8f, 0.4f}, 0.9f, 230.0f), // metal-like: coloured, strong highlight
        named({0.2f, 0.3f, 0.8f}, 0.5f, {0.3f, 1.0f, 0.4f}, 0.5f, 1000.0f),
        named({0.5f, 0.5f, 0.5f}, 0.7f, {1, 1, 1}, 0.3f, 12.0f),
    };
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong})
        for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb})
            for (const Material& truth : materials) {
                Scene scene = defaultScene();
                scene.shading = shading;
                scene.output = output;
                const std::vector<FitSample> samples = sphereSamples(scene, truth, 128);
                const FitResult fit = fitMaterial(scene, Material{}, samples);
                const std::string what = std::string(toString(shading)) + "/" + std::string(toString(output)) + " n=" + std::to_string(truth.n);
                EXPECT_LE(fit.rmse, 1.0) << what;
                EXPECT_NEAR(fit.material.n, truth.n, truth.n * 0.015f) << what; // exact data: much better than the 5 % asked
                EXPECT_NEAR(fit.material.kd * fit.material.Od.r, truth.kd * truth.Od.r, 0.02f) << what;
                EXPECT_NEAR(fit.material.ks * fit.material.Os.g, truth.ks * truth.Os.g, 0.05f) << what;
                EXPECT_FALSE(fit.cancelled);
                EXPECT_GT(fit.iterations, 48);
            }
}

TEST(MaterialFit, IsDeterministicAndCancellable) {
    const Scene scene = defaultScene();
    const std::vector<FitSample> samples = sphereSamples(scene, named({0.3f, 0.6f, 0.2f}, 0.7f, {1, 1, 1}, 0.4f, 40.0f), 64);
    const FitResult a = fitMaterial(scene, Material{}, samples), b = fitMaterial(scene, Material{}, samples);
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.rmse, b.rmse);
    int calls = 0;
    const FitResult cancelled = fitMaterial(scene, Material{}, samples, [&](float fraction) {
        EXPECT_GT(fraction, 0.0f);
        EXPECT_LE(fraction, 1.0f);
        return ++calls < 5;
    });
    EXPECT_TRUE(cancelled.cancelled);
    EXPECT_EQ(cancelled.iterations, 5);
    // Nothing to fit: the start comes back.
    Material start;
    start.name = "Mine";
    EXPECT_EQ(fitMaterial(scene, start, {}).material, start);
}

TEST(MaterialFit, WhatThePixelsCannotTellKeepsTheStartsValue) {
    Scene scene = defaultScene();
    scene.ambient = glm::vec3(0.0f); // no ambient light: ka Oa is invisible
    const std::vector<FitSample> samples = sphereSamples(scene, named({0.3f, 0.6f, 0.2f}, 0.7f, {1, 1, 1}, 0.4f, 40.0f), 64);
    Material start;
    start.ka = 0.37f, start.Oa = {0.2f, 0.4f, 1.0f};
    const FitResult fit = fitMaterial(scene, start, samples);
    EXPECT_NEAR(fit.material.ka, 0.37f, 1e-5f);
    EXPECT_NEAR(fit.material.Oa.g, 0.4f, 1e-5f);
    EXPECT_NEAR(fit.material.n, 40.0f, 1.0f);
}

TEST(MaterialFit, ClippedReferencePixelsAndNormalisedLobesStillFit) {
    Scene scene = defaultScene();
    scene.normalizeEnergy = true;
    scene.lights[0].ls = glm::vec3(3.0f); // the highlight clips at 255
    const Material truth = named({0.7f, 0.4f, 0.2f}, 0.8f, {1, 1, 1}, 0.5f, 60.0f);
    const std::vector<FitSample> samples = sphereSamples(scene, truth, 128);
    const FitResult fit = fitMaterial(scene, Material{}, samples);
    EXPECT_LE(fit.rmse, 1.0);
    EXPECT_NEAR(fit.material.n, 60.0f, 3.0f);
}

TEST(MaterialFit, WithANoisyReferenceTheErrorIsMeasuredInTheOutputsEncoding) {
    // A dark sRGB material with +-3/255 of deterministic noise: the fit's error (in sRGB units)
    // stays at the noise's own. (Weighting the linear error alike everywhere instead of by the
    // encoding's slope measured the same here, 2.003 against 2.007: the weighting is the
    // principled measure, not one this test can tell apart.)
    Scene scene = defaultScene();
    scene.output = OutputEncoding::Srgb;
    scene.ambient = glm::vec3(0.02f);
    const Material truth = named({0.05f, 0.08f, 0.3f}, 0.4f, {1, 1, 1}, 0.3f, 30.0f);
    std::vector<FitSample> samples = sphereSamples(scene, truth, 128);
    unsigned state = 12345u;
    double noise = 0.0;
    for (FitSample& s : samples)
        for (int c = 0; c < 3; ++c) {
            state = state * 1664525u + 1013904223u;
            const int offset = static_cast<int>((state >> 16) % 7u) - 3;
            const float v = std::clamp(std::round(s.reference[c] * 255.0f) + static_cast<float>(offset), 0.0f, 254.0f);
            noise += std::pow(v - s.reference[c] * 255.0f, 2.0);
            s.reference[c] = v / 255.0f;
        }
    noise = std::sqrt(noise / (3.0 * static_cast<double>(samples.size())));
    const FitResult fit = fitMaterial(scene, Material{}, samples);
    EXPECT_LE(fit.rmse, noise * 1.02) << "noise " << noise;
}

// Emission (Ke) is held fixed: a glowing material's reference gives back its lobes and keeps its
// Ke, rather than a brighter diffuse colour that would explain the glow.
TEST(MaterialFit, AnEmissiveMaterialsKeIsHeldFixedAndItsLobesComeBack) {
    Material truth = named({0.2f, 0.5f, 0.8f}, 0.6f, {1, 1, 1}, 0.5f, 60.0f);
    truth.Ke = {0.3f, 0.1f, 0.05f};
    Scene scene = defaultScene();
    const std::vector<FitSample> samples = sphereSamples(scene, truth, 96);
    Material start;
    start.Ke = truth.Ke; // what the scene holds: the fit does not look for it
    const FitResult fit = fitMaterial(scene, start, samples);
    EXPECT_EQ(fit.material.Ke, truth.Ke);
    EXPECT_LE(fit.rmse, 1.0);
    EXPECT_NEAR(fit.material.kd * fit.material.Od.r, truth.kd * truth.Od.r, 0.02f);
    EXPECT_NEAR(fit.material.n, truth.n, truth.n * 0.05f);
}
