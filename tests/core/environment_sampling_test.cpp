// The environment by importance sampling (phong/core/environment_sampling.h): the image's
// distribution is a density that follows the light, the lobes' samplers are densities, and the
// estimate they make together reaches the exact integral (ExactEnvironment) to 1/255 for every n
// and both shading models, grazing views included, and a uniform environment's closed forms.
#include "phong/core/environment_sampling.h"

#include "phong/core/reference.h"

#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include <glm/geometric.hpp>

namespace phong {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

EnvironmentImage uniform(glm::vec3 radiance, int width = 64) {
    return EnvironmentImage{width, width / 2, std::vector<glm::vec3>(static_cast<std::size_t>(width * width / 2), radiance)};
}

// A sky whose light varies with direction, a dark ground and a small sun: what an HDR has.
EnvironmentImage skyWithSun(int width = 256) {
    EnvironmentImage image = uniform(glm::vec3(0.0f), width);
    const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.6f, -0.4f));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(width),
                               1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(image.height));
            const glm::vec3 d = equirectDirection(uv);
            glm::vec3 c = d.y > 0.0f ? glm::vec3(0.3f, 0.5f, 0.9f) * (0.4f + 0.6f * d.y) + glm::vec3(0.2f) * std::max(d.x, 0.0f)
                                     : glm::vec3(0.12f, 0.1f, 0.08f);
            if (glm::dot(d, sun) > std::cos(0.06f)) c = glm::vec3(60.0f, 55.0f, 45.0f);
            image.texels[static_cast<std::size_t>(y * width + x)] = c;
        }
    return image;
}

Scene lit(ShadingModel shading) {
    Scene scene = defaultScene();
    scene.lights.clear();
    scene.ambient = glm::vec3(0.0f);
    scene.normalizeEnergy = true;
    scene.shading = shading;
    scene.environment.file = "studio"; // the image is passed in; the name only switches it on
    return scene;
}

TEST(EnvironmentSampling, TheImagesDistributionIsADensityThatFollowsTheLight) {
    const EnvironmentImage image = skyWithSun();
    const EnvironmentDistribution distribution(image);
    // It integrates to 1 over the sphere (a fine grid in latitude and longitude).
    double total = 0.0;
    const int rows = 1024, columns = 2048;
    for (int j = 0; j < rows; ++j) {
        const double lat = (static_cast<double>(j) + 0.5) / rows * kPi - kPi / 2.0;
        for (int i = 0; i < columns; ++i) {
            const double phi = (static_cast<double>(i) + 0.5) / columns * 2.0 * kPi;
            const glm::vec3 d(static_cast<float>(std::cos(lat) * std::cos(phi)), static_cast<float>(std::sin(lat)),
                              static_cast<float>(std::cos(lat) * std::sin(phi)));
            total += distribution.pdf(d) * std::cos(lat) * (kPi / rows) * (2.0 * kPi / columns);
        }
    }
    EXPECT_NEAR(total, 1.0, 2e-3);
    // A sample's density is the density at its direction, and the sun, a thousandth of the
    // sphere, takes the share of the samples its share of the light is (a fifth).
    const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.6f, -0.4f));
    double sunShare = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(image.width),
                               1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(image.height));
            if (glm::dot(equirectDirection(uv), sun) > std::cos(0.08f))
                sunShare += distribution.texelProbability()[static_cast<std::size_t>(y * image.width + x)];
        }
    EXPECT_GT(sunShare, 0.15);
    int inSun = 0;
    const std::vector<glm::vec2> points = stratifiedPoints(4096, 7);
    for (const glm::vec2 u : points) {
        const DirectionSample s = distribution.sample(u);
        EXPECT_NEAR(glm::length(s.direction), 1.0f, 1e-4f);
        EXPECT_NEAR(s.pdf, distribution.pdf(s.direction), 1e-3f * s.pdf);
        if (glm::dot(s.direction, sun) > std::cos(0.08f)) ++inSun;
    }
    EXPECT_NEAR(static_cast<double>(inSun) / static_cast<double>(points.size()), sunShare, 0.02) << inSun << " of " << points.size();
}

TEST(EnvironmentSampling, TheLobesSamplersAreTheDensitiesTheySay) {
    const glm::vec3 N = glm::normalize(glm::vec3(0.2f, 0.9f, 0.3f)), V = glm::normalize(glm::vec3(-0.6f, 0.5f, 0.7f));
    const glm::vec3 R = 2.0f * glm::dot(N, V) * N - V;
    for (const float n : {1.0f, 20.0f, 500.0f}) {
        // E[1 / p] over p's own samples is the measure of its support: 2pi for a hemisphere...
        double cosine = 0.0, phong = 0.0;
        const std::vector<glm::vec2> points = stratifiedPoints(65536, 3);
        for (const glm::vec2 u : points) {
            const DirectionSample c = sampleCosine(N, u);
            cosine += glm::dot(N, c.direction) / c.pdf; // E[cos / p] = pi
            const DirectionSample l = samplePhongLobe(R, n, u);
            phong += std::pow(std::max(glm::dot(R, l.direction), 0.0f), n) / l.pdf; // = 2pi / (n + 1)
            EXPECT_NEAR(l.pdf, phongLobePdf(R, n, l.direction), 1e-3f * l.pdf + 1e-6f);
            const DirectionSample b = sampleBlinnLobe(N, V, n, u);
            if (b.pdf > 0.0f) {
                EXPECT_NEAR(b.pdf, blinnLobePdf(N, V, n, b.direction), 2e-3f * b.pdf + 1e-6f);
            }
        }
        EXPECT_NEAR(cosine / static_cast<double>(points.size()), kPi, 1e-3);
        EXPECT_NEAR(phong / static_cast<double>(points.size()), 2.0 * kPi / (n + 1.0), 1e-3 * 2.0 * kPi / (n + 1.0));
    }
}

TEST(EnvironmentSampling, AUniformEnvironmentGivesTheClosedForms) {
    const glm::vec3 L(0.7f, 0.5f, 0.3f);
    const EnvironmentImage image = uniform(L);
    const EnvironmentDistribution distribution(image);
    const Scene scene = lit(ShadingModel::Phong);
    const SampledEnvironment sampled(distribution, 4096);
    for (const float n : {1.0f, 8.0f, 64.0f, 512.0f, 4096.0f}) {
        Material m;
        m.n = n;
        const glm::vec3 N(0.0f, 0.0f, 1.0f);
        const EnvironmentShare share = sampled.share(scene, m, N, N); // V along N: the whole lobe above
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(share.diffuse[c], m.kd * m.Od[c] * L[c], 1.0f / 255.0f) << "n " << n;
            EXPECT_NEAR(share.specular[c], m.ks * m.Os[c] * L[c] * (n + 2.0f) / (n + 1.0f), 1.0f / 255.0f) << "n " << n;
        }
    }
}

TEST(EnvironmentSampling, TheEstimateReachesTheExactIntegralForEveryLobe) {
    // The sky and its sun, seen head on, at 45 degrees and at grazing angles (where the
    // horizon clips the lobe: the prefiltered chain's weak point, which sampling does not have).
    const EnvironmentImage image = skyWithSun();
    const EnvironmentDistribution distribution(image);
    const ExactEnvironment exact(image);
    const SampledEnvironment sampled(distribution, 16384);
    const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.6f, -0.4f));
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
        const Scene scene = lit(shading);
        for (const float n : {1.0f, 8.0f, 64.0f, 512.0f, 4096.0f}) {
            Material m;
            m.n = n;
            m.kd = 0.5f, m.ks = 0.5f;
            for (const float grazing : {0.0f, 0.8f, 1.45f}) {
                // V so that R points at the sun, then tipped toward the horizon by `grazing`.
                const glm::vec3 N = glm::normalize(glm::vec3(0.1f, 1.0f, -0.2f));
                const glm::vec3 tangent = glm::normalize(glm::cross(N, glm::vec3(1.0f, 0.0f, 0.0f)));
                const glm::vec3 V = glm::normalize(std::cos(grazing) * N + std::sin(grazing) * tangent);
                for (const glm::vec3 viewer : {V, glm::normalize(2.0f * glm::dot(N, sun) * N - sun)}) {
                    const EnvironmentShare e = exact.share(scene, m, N, viewer), s = sampled.share(scene, m, N, viewer);
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_NEAR(s.diffuse[c], e.diffuse[c], 1.0f / 255.0f) << toString(shading) << " n " << n;
                        // Within 1/255, or 1 % of a highlight brighter than white. Blinn-Phong's
                        // exact integral (halfVectorIntegral) is quadrature over whole texels: at
                        // n = 4096 it is 1.35 % high on this sun against a 4096 x 8192 grid, which
                        // the estimate matches to 0.01 %: there the yardstick gets 2 %.
                        const float share = shading == ShadingModel::BlinnPhong && n >= 4096.0f ? 0.02f : 0.01f;
                        EXPECT_NEAR(s.specular[c], e.specular[c], std::max(1.0f / 255.0f, share * e.specular[c]))
                            << toString(shading) << " n " << n << " grazing " << grazing;
                    }
                }
            }
        }
    }
}

TEST(EnvironmentSampling, AnyReflectanceIsIntegratedByTheImageAndTheCosine) {
    // A Lambertian reflectance albedo / pi gives what the diffuse term gives with kd Od = albedo.
    const EnvironmentImage image = skyWithSun();
    const EnvironmentDistribution distribution(image);
    Scene scene = lit(ShadingModel::Phong);
    scene.environment.rotationDeg = 70.0f;
    const ExactEnvironment exact(image);
    const glm::vec3 albedo(0.8f, 0.5f, 0.2f);
    Material m;
    m.kd = 1.0f, m.Od = albedo, m.ks = 0.0f;
    for (const glm::vec3 N : {glm::vec3(0.0f, 1.0f, 0.0f), glm::normalize(glm::vec3(0.7f, 0.2f, -0.6f)), glm::vec3(0.0f, -1.0f, 0.0f)}) {
        const glm::vec3 sum = sampleEnvironmentReflection(distribution, scene, N, [&](glm::vec3) { return albedo / kPi; }, 16384, 5);
        const EnvironmentShare e = exact.share(scene, m, N, N);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], e.diffuse[c], 1.0f / 255.0f) << "N " << N.x << " " << N.y << " " << N.z;
    }
}

} // namespace
} // namespace phong
