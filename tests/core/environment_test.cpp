// Light from an environment (phong/core/environment.h): the closed forms a uniform one must give,
// a small bright disc as the directional light of its power, the rotation, the prefiltered chain
// against the exact integral, and the readers' answers to bad files.
#include "phong/core/environment.h"

#include "phong/core/document.h"
#include "phong/core/environment_library.h"
#include "phong/core/environment_sun.h"
#include "phong/core/radiance_hdr.h"
#include "phong/core/reference.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>
#include <chrono>
#include <numbers>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <random>
#include <stb_image.h>

namespace phong {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

EnvironmentImage uniform(glm::vec3 radiance, int width = 64) {
    return EnvironmentImage{width, width / 2, std::vector<glm::vec3>(static_cast<std::size_t>(width * width / 2), radiance)};
}

// Black but for a disc of `radius` radians around `direction` of radiance `power` / its solid angle.
EnvironmentImage disc(glm::vec3 direction, float radius, glm::vec3 power, int width = 512) {
    EnvironmentImage image = uniform(glm::vec3(0.0f), width);
    float solidAngle = 0.0f;
    std::vector<std::pair<int, int>> inside;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(width), 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(image.height));
            if (glm::dot(equirectDirection(uv), glm::normalize(direction)) < std::cos(radius)) continue;
            const float top = kPi * (0.5f - static_cast<float>(y) / static_cast<float>(image.height));
            const float bottom = kPi * (0.5f - static_cast<float>(y + 1) / static_cast<float>(image.height));
            solidAngle += 2.0f * kPi / static_cast<float>(width) * (std::sin(top) - std::sin(bottom));
            inside.emplace_back(x, y);
        }
    for (const auto& [x, y] : inside) image.texels[static_cast<std::size_t>(y * width + x)] = power / solidAngle;
    return image;
}

Scene normalisedScene() {
    Scene scene = defaultScene();
    scene.lights.clear();
    scene.ambient = glm::vec3(0.0f);
    scene.normalizeEnergy = true;
    scene.environment.file = "studio"; // the image is passed in; the name only switches it on
    return scene;
}

TEST(Environment, AUniformOneGivesTheClosedForms) {
    const glm::vec3 L(0.7f, 0.5f, 0.3f);
    const EnvironmentImage image = uniform(L);
    Scene scene = normalisedScene();
    for (const float n : {1.0f, 8.0f, 64.0f, 512.0f}) {
        Material m;
        m.n = n;
        const glm::vec3 N(0.0f, 0.0f, 1.0f);
        const EnvironmentShare share = evaluateEnvironment(scene, m, image, N, N); // V along N
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(share.diffuse[c], m.kd * m.Od[c] * L[c], 2e-3f * L[c]) << "n " << n;
            EXPECT_NEAR(share.specular[c], m.ks * m.Os[c] * L[c] * (n + 2.0f) / (n + 1.0f), 3e-3f * L[c]) << "n " << n;
        }
    }
    // The chain's every level is the mean radiance: L itself.
    const EnvironmentLobes lobes = environmentLobes(image);
    for (const float n : {1.0f, 3.0f, 100.0f, 4096.0f, 20000.0f})
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(lobeMean(lobes, glm::vec3(0.3f, 0.8f, -0.2f), n)[c], L[c], 2e-3f * L[c]) << n;
}

TEST(Environment, ASmallBrightDiscIsTheDirectionalLightOfItsPower) {
    const glm::vec3 toLight = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f)), power(2.0f, 1.5f, 1.0f);
    const EnvironmentImage image = disc(toLight, 0.02f, power);
    for (const bool normalise : {false, true}) {
        Scene scene = normalisedScene();
        scene.normalizeEnergy = normalise;
        Scene lit = scene;
        lit.environment = Environment{};
        Light sun;
        sun.id = "sun";
        sun.kind = LightKind::Directional;
        sun.direction = -toLight;
        sun.ld = sun.ls = power;
        lit.lights = {sun};
        Material m;
        m.n = 16.0f;
        const glm::vec3 P(0.0f), N = glm::normalize(glm::vec3(0.1f, 0.9f, 0.3f)), eye(0.0f, 0.3f, 3.0f);
        const LightingTerms expected = evaluateLighting(lit, m, P, N, eye);
        const EnvironmentShare share = evaluateEnvironment(scene, m, image, N, glm::normalize(eye - P));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(share.diffuse[c], expected.diffuse[c], 0.01f * expected.diffuse[c]) << normalise;
            EXPECT_NEAR(share.specular[c], expected.specular[c], 0.03f * expected.specular[c] + 1e-4f) << normalise;
        }
    }
}

TEST(Environment, RotationTurnsTheImageAboutUp) {
    const glm::vec3 toLight = glm::normalize(glm::vec3(1.0f, 0.3f, 0.0f));
    const EnvironmentImage image = disc(toLight, 0.05f, glm::vec3(1.0f), 256);
    Scene scene = normalisedScene();
    Material m;
    // Turned 90 degrees counter-clockwise seen from above, +X goes to -Z: a normal there sees it.
    scene.environment.rotationDeg = 90.0f;
    const float lit = evaluateEnvironment(scene, m, image, glm::normalize(glm::vec3(0.0f, 0.3f, -1.0f)), {0, 0, 1}).diffuse.r;
    const float dark = evaluateEnvironment(scene, m, image, glm::normalize(glm::vec3(1.0f, 0.3f, 0.0f)), {0, 0, 1}).diffuse.r;
    EXPECT_GT(lit, 0.1f);
    EXPECT_LT(dark, lit * 0.5f);
    EXPECT_NEAR(glm::length(unrotated(glm::vec3(0.0f, 0.0f, -1.0f), 90.0f) - glm::vec3(1.0f, 0.0f, 0.0f)), 0.0f, 1e-5f);
}

TEST(Environment, ThePrefilteredChainMatchesTheExactIntegral) {
    // The renderer's reading of P(R, n) against the integral, over the studio's directions: the
    // figures the docs give. Mean radiance, so an error is a fraction of what the lobe sees.
    const EnvironmentImage image = builtinEnvironment("studio");
    const EnvironmentLobes lobes = environmentLobes(image);
    for (const float n : {1.0f, 8.0f, 64.0f, 512.0f, 4096.0f}) {
        float worst = 0.0f, scale = 0.0f;
        for (int i = 0; i < 200; ++i) {
            const float t = static_cast<float>(i) / 200.0f;
            const glm::vec3 R = equirectDirection({std::fmod(t * 7.31f, 1.0f), 0.05f + 0.9f * std::fmod(t * 3.17f, 1.0f)});
            const glm::vec3 exact = (n + 1.0f) / (2.0f * kPi) * lobeIntegral(image, R, n);
            const glm::vec3 chain = lobeMean(lobes, R, n);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(chain[c] - exact[c])), scale = std::max(scale, exact[c]);
        }
        EXPECT_LT(worst, (n <= 64.0f ? 0.02f : 0.12f) * scale) << "n " << n << ": worst " << worst << " of " << scale;
    }
}

// Our .hdr reader against stb_image's on what stb's writer makes: run-length scanlines (width 8
// and up) and flat ones (narrower), texels over five decades.
TEST(Environment, TheHdrReaderReadsWhatStbReads) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> decades(-3.0f, 2.0f);
    for (const auto& [w, h] : {std::pair{64, 5}, std::pair{7, 3}, std::pair{300, 2}}) {
        EnvironmentImage image{w, h, std::vector<glm::vec3>(static_cast<std::size_t>(w * h))};
        for (std::size_t i = 0; i < image.texels.size(); ++i)
            image.texels[i] = i % 5 == 0 ? glm::vec3(0.25f) // runs for the encoder
                                         : glm::vec3(std::pow(10.0f, decades(random)), std::pow(10.0f, decades(random)), 0.0f);
        const std::string bytes = encodeHdr(image);
        const RadianceImage ours = decodeRadianceHdr(bytes, "t.hdr", 1 << 14, 1 << 13);
        int sw = 0, sh = 0, channels = 0;
        float* theirs = stbi_loadf_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &sw, &sh, &channels, 3);
        ASSERT_NE(theirs, nullptr);
        ASSERT_EQ(ours.width, sw);
        ASSERT_EQ(ours.height, sh);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < ours.texels.size(); ++i)
            for (int k = 0; k < 3; ++k) differing += ours.texels[i][k] != theirs[3 * i + static_cast<std::size_t>(k)];
        stbi_image_free(theirs);
        EXPECT_EQ(differing, 0u) << w << "x" << h;
    }
}

TEST(Environment, BadFilesAreRefusedNamingTheFile) {
    test::TempDir dir;
    const auto refused = [&](const std::string& name, const std::string& bytes, const std::string& expected) {
        test::writeText(dir / name, bytes);
        try {
            loadEnvironmentImage(dir / name);
            ADD_FAILURE() << name << " was read";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(name), std::string::npos) << what;
            EXPECT_NE(what.find(expected), std::string::npos) << what;
        }
    };
    refused("garbage.hdr", "not an image at all", "not a readable environment image");
    refused("huge.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 9000 +X 20000\n", "texels");
    refused("truncated.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n\x80\x80", "ends before its 2 scanlines");
    // A run of length 0 (stb_image 2.27 loops for ever on it: what the fuzzer found), a run past
    // the scanline's end, a scanline cut short, another format, another orientation.
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 8\n";
    refused("zero_run.hdr", header + std::string("\x02\x02\x00\x08\x00\x00\x00\x00", 8), "scanline 1 of 2: a run of length 0");
    refused("long_run.hdr", header + std::string("\x02\x02\x00\x08\x89\x10\x00\x00", 8), "scanline 1 of 2: a run goes past");
    refused("cut.hdr", header + std::string("\x02\x02\x00\x08\x88\x10\x88\x10", 8), "scanline 1 of 2: it ends inside");
    refused("width.hdr", header + std::string("\x02\x02\x00\x09\x88\x10\x88\x10", 8), "another width");
    refused("xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 2\n12345678", "32-bit_rle_xyze is not read");
    refused("flipped.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 1 +X 2\n12345678", "other orientations");
    refused("endless.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", "never ends");
    // A PNG header declaring 16384 x 8192 in 29 bytes: refused before 1.5 GB is set aside for it.
    refused("lying.png", std::string("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x40\x00\x00\x00\x20\x00\x08\x02\x00\x00\x00", 29),
            "declares 16384x8192 texels, more than 1024 per byte of its 29 bytes");
    EXPECT_THROW(loadEnvironmentImage(dir / "none.hdr"), InputError);
    EXPECT_THROW(builtinEnvironment("moon"), InputError);
    // A flat 2x1 RGBE file: (1, 0.5, 0.25) and black, read as radiance.
    const std::string flat = std::string("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n") + std::string("\x80\x40\x20\x81", 4) + std::string("\0\0\0\0", 4);
    test::writeText(dir / "flat.hdr", flat);
    const EnvironmentImage image = loadEnvironmentImage(dir / "flat.hdr");
    ASSERT_EQ(image.width, 2);
    EXPECT_NEAR(image.at(0, 0).r, 1.0f, 1e-2f);
    EXPECT_NEAR(image.at(0, 0).g, 0.5f, 1e-2f);
    EXPECT_EQ(image.at(1, 0), glm::vec3(0.0f));
}

} // namespace
} // namespace phong

namespace phong {
namespace {

// One prefilter per environment for every renderer: asked again, the same chain; a file written
// since is read again; only the few most recent are kept.
// The fit's reading (every level once per sample, then each n) is the renderer's, bit for bit.
TEST(Environment, TheSpecularReadAtEveryLevelIsTheLightsSpecular) {
    const EnvironmentLighting studio(builtinEnvironment("studio"));
    Scene scene = starterScene();
    scene.environment.rotationDeg = 55.0f;
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
        scene.shading = shading;
        for (const glm::vec3 N : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.3f, 0.8f, -0.2f))})
            for (const float n : {1.0f, 3.0f, 64.0f, 700.0f, 5000.0f}) {
                const glm::vec3 V = glm::normalize(N + glm::vec3(0.4f, -0.1f, 0.3f));
                EXPECT_EQ(studio.specularAt(scene, studio.specularLevels(scene, N, V), n), studio.light(scene, N, V, n).specular) << n;
            }
    }
}

TEST(Environment, TheLibraryPrefiltersEachEnvironmentOnceAndSeesAFileChange) {
    test::TempDir dir;
    const auto write = [&](const std::string& name, float value) {
        EnvironmentImage image{8, 4, std::vector<glm::vec3>(32, glm::vec3(value))};
        test::writeText(dir / name, encodeHdr(image));
    };
    write("a.hdr", 0.5f);
    EnvironmentLibrary library;
    Environment a;
    a.file = (dir / "a.hdr").string();
    const auto first = library.lighting(a);
    EXPECT_EQ(library.lighting(a), first) << "read once";
    EXPECT_NEAR(first->lobeMean(glm::vec3(0, 1, 0), 8.0f).r, 0.5f, 1e-2f);
    // Written again (a second later, as a file system's clock sees it): read again.
    write("a.hdr", 2.0f);
    std::filesystem::last_write_time(dir / "a.hdr", std::filesystem::last_write_time(dir / "a.hdr") + std::chrono::seconds(1));
    const auto second = library.lighting(a);
    EXPECT_NE(second, first);
    EXPECT_NEAR(second->lobeMean(glm::vec3(0, 1, 0), 8.0f).r, 2.0f, 4e-2f);
    // Three others push it out; the built-ins are cached by name.
    Environment studio, sky, b;
    studio.file = "studio";
    sky.file = "sky";
    write("b.hdr", 1.0f);
    b.file = (dir / "b.hdr").string();
    const auto studioChain = library.lighting(studio);
    EXPECT_EQ(library.lighting(studio), studioChain);
    (void)library.lighting(sky);
    (void)library.lighting(b);
    EXPECT_NE(library.lighting(a), second) << "only the three most recent are kept";
    EXPECT_THROW(library.lighting(Environment{(dir / "none.hdr").string()}), InputError);
}

} // namespace
} // namespace phong

namespace phong {
namespace {

// A dim sky with a small bright disc: the sun the test puts there, in a 256 x 128 panorama.
EnvironmentImage skyWithSun(glm::vec3 towards, float radiusDeg, float radiance) {
    EnvironmentImage image{256, 128, std::vector<glm::vec3>(256 * 128, glm::vec3(0.2f, 0.25f, 0.3f))};
    towards = glm::normalize(towards);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 d = equirectDirection({(static_cast<float>(x) + 0.5f) / 256.0f, 1.0f - (static_cast<float>(y) + 0.5f) / 128.0f});
            if (glm::dot(d, towards) > std::cos(glm::radians(radiusDeg))) image.texels[static_cast<std::size_t>(y * 256 + x)] = glm::vec3(radiance);
        }
    return image;
}

TEST(EnvironmentSun, TheBrightCompactRegionIsFoundWithItsPowerAndTakenOut) {
    const glm::vec3 towards = glm::normalize(glm::vec3(0.4f, 0.6f, -0.7f));
    const EnvironmentImage image = skyWithSun(towards, 3.0f, 500.0f);
    const std::optional<EnvironmentSun> sun = findSun(image);
    ASSERT_TRUE(sun.has_value());
    EXPECT_GT(glm::dot(sun->towards, towards), std::cos(glm::radians(0.5f)));
    EXPECT_NEAR(sun->radiusDeg, 3.0f, 1.5f);
    // Its power: what the disc adds over the sky, the texels' own solid angles summed.
    const std::vector<float> omega = rowSolidAngles(image.width, image.height);
    double disc = 0.0;
    for (std::size_t i = 0; i < image.texels.size(); ++i)
        if (image.texels[i].r == 500.0f) disc += omega[i / 256];
    EXPECT_NEAR(sun->irradiance.r, (500.0 - 0.2) * disc, 1e-3 * 500.0 * disc);
    EXPECT_NEAR(sun->surround.b, 0.3f, 1e-4f);
    // Taken out, the panorama is the sky alone.
    const EnvironmentImage rest = withoutSun(image, *sun);
    for (const glm::vec3& t : rest.texels) ASSERT_LE(t.r, 0.2f + 1e-5f);
    // A sky with no sun, or a bright half of the sphere, has none.
    EXPECT_FALSE(findSun(EnvironmentImage{64, 32, std::vector<glm::vec3>(64 * 32, glm::vec3(1.0f))}).has_value());
    EXPECT_FALSE(findSun(skyWithSun({0, 1, 0}, 40.0f, 500.0f)).has_value()) << "a 40-degree glow is a sky, not a sun";
}

// The sun as a light plus the rest of the environment lights a surface as the whole did, and
// taking it out is one undo step.
TEST(EnvironmentSun, TheLightAndTheRestLightASurfaceAsTheWholeDid) {
    test::TempDir dir;
    const glm::vec3 towards = glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f));
    test::writeText(dir / "sunny.hdr", encodeHdr(skyWithSun(towards, 2.5f, 800.0f)));
    Scene scene = starterScene();
    scene.lights.clear();
    scene.environment.file = (dir / "sunny.hdr").string();
    scene.environment.rotationDeg = 70.0f;
    scene.environment.intensity = 0.5f;
    const EnvironmentImage whole = environmentImage(scene.environment);
    Document document(scene);
    document.execute(makeSunFromEnvironment(document.scene(), whole));
    const Scene& taken = document.scene();
    EXPECT_TRUE(taken.environment.sun);
    ASSERT_EQ(taken.lights.size(), 1u);
    const Light& light = taken.lights[0];
    EXPECT_EQ(light.id, "sun");
    EXPECT_EQ(light.kind, LightKind::Directional);
    EXPECT_TRUE(light.shadows);
    EXPECT_GT(glm::dot(-light.direction, glm::transpose(unrotation(70.0f)) * towards), std::cos(glm::radians(0.5f)));
    const EnvironmentImage rest = environmentImage(taken.environment);
    const ExactEnvironment before(whole), after(rest);
    for (const glm::vec3 N : {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(1, 1, 1)), glm::normalize(glm::vec3(-0.2f, 0.5f, 0.9f))}) {
        const glm::vec3 P(0.0f), eye = P + 4.0f * glm::normalize(N + glm::vec3(0.1f, 0.0f, 0.2f));
        const glm::vec3 a = evaluateLighting(scene, scene.material(), P, N, eye, nullptr, &before).diffuse;
        const glm::vec3 b = evaluateLighting(taken, taken.material(), P, N, eye, nullptr, &after).diffuse;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], a[c], 0.02f * a[c]) << "N " << N.x << "," << N.y << "," << N.z;
    }
    EXPECT_THROW(makeSunFromEnvironment(taken, rest), InputError) << "taken once";
    document.undo();
    EXPECT_FALSE(document.scene().environment.sun);
    EXPECT_TRUE(document.scene().lights.empty());
}

} // namespace
} // namespace phong
