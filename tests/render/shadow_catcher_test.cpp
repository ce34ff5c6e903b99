// The shadow catcher (phong/core/shadow_catcher.h) against its CPU rule: a 2 x 2 x 2 cube over the
// invisible ground at y = -1, lit by a sun and a point light that cast shadows and by ambient
// light that does not. Every ground pixel away from a shadow's edge (the maps' filter blurs the
// edge over a few pixels) shows what is behind it times shadowCatcherShare with the reference's
// ray-cast visibility, within 2/255; lit ground shows it unchanged, on every path.
#include "render_paths.h"

#include "phong/core/mesh.h"
#include "phong/core/reference.h"
#include "phong/core/shadow_catcher.h"
#include "phong/core/shadows.h"

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

using namespace phong;

namespace {

constexpr int kSize = 128;
constexpr int kEdgeBand = 3; // pixels; the shadow maps' soft edge (shadow_test.cpp) seen from further off

Scene catcherScene() {
    Scene s;
    s.model.primitive = Primitive::Cube;
    s.camera = Camera{{0.0f, 3.0f, 6.0f}, {0.0f, -0.5f, 0.0f}, {0, 1, 0}, 50.0f, 0.1f, 30.0f};
    s.ambient = {0.2f, 0.25f, 0.3f};
    s.background = {0.5f, 0.45f, 0.4f};
    s.shadowCatcher = true;
    Light sun{"sun", {0, 0, 0}, {0.8f, 0.7f, 0.6f}, {0.5f, 0.5f, 0.5f}};
    sun.kind = LightKind::Directional;
    sun.direction = {-1.0f, -1.0f, -0.3f};
    sun.shadows = true;
    Light point{"point", {1.5f, 2.0f, -1.5f}, {0.6f, 0.6f, 0.9f}, {0.5f, 0.5f, 0.5f}};
    point.shadows = true;
    s.lights = {sun, point};
    return s;
}

struct Comparison {
    std::string worst; // empty when every compared pixel matched within 2/255
    int compared = 0;
    int shadowed = 0; // compared pixels with some light occluded
};

// `behind(px, py)`: the linear colour behind the ground at that pixel, before the catcher.
template <typename Behind>
Comparison compareGround(const Scene& scene, const Image& image, const ShadowRays& rays, const EnvironmentShading* environment,
                         Behind behind) {
    const glm::vec3 eye = scene.camera.eye;
    // Per pixel: -1 (not the ground, or the model) or the bits of the lights reaching it.
    std::vector<int> mask(kSize * kSize, -1);
    std::vector<glm::vec3> hits(kSize * kSize);
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const glm::vec3 d = phong::test::cameraRayThrough(scene, px, py, kSize);
            if (d.y >= 0.0f || rays.nearestHit(eye, d) >= 0.0f) continue; // the sky, or the model
            const glm::vec3 hit = eye + d * ((-1.0f - eye.y) / d.y);
            int bits = 0;
            for (std::size_t l = 0; l < scene.lights.size(); ++l)
                if (rays.visibility(scene, l, hit, {0, 1, 0}) > 0.5f) bits |= 1 << l;
            mask[static_cast<std::size_t>(py * kSize + px)] = bits;
            hits[static_cast<std::size_t>(py * kSize + px)] = hit;
        }
    Comparison c;
    int worst = 0;
    const int all = (1 << scene.lights.size()) - 1;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const int bits = mask[static_cast<std::size_t>(py * kSize + px)];
            if (bits < 0) continue;
            bool nearEdge = false;
            for (int dy = -kEdgeBand; dy <= kEdgeBand; ++dy)
                for (int dx = -kEdgeBand; dx <= kEdgeBand; ++dx) {
                    const int x = px + dx, y = py + dy;
                    if (x < 0 || y < 0 || x >= kSize || y >= kSize) continue;
                    if (mask[static_cast<std::size_t>(y * kSize + x)] != bits) nearEdge = true;
                }
            if (nearEdge) continue;
            ++c.compared;
            if (bits != all) ++c.shadowed;
            const glm::vec3 share = scene.shadowCatcher
                                        ? shadowCatcherShare(scene, hits[static_cast<std::size_t>(py * kSize + px)], &rays, environment)
                                        : glm::vec3(1.0f);
            const glm::vec3 expected = encodeOutput(scene.output, share * behind(px, py)) * 255.0f;
            const std::uint8_t* actual = image.pixel(px, py);
            for (int ch = 0; ch < 3; ++ch) {
                const int difference = std::abs(static_cast<int>(actual[ch]) - static_cast<int>(std::lround(expected[ch])));
                if (difference > worst) {
                    worst = difference;
                    std::ostringstream s;
                    s << "pixel (" << px << "," << py << ") channel " << ch << ": rendered " << int(actual[ch]) << ", expected "
                      << expected[ch] << (bits != all ? " (in shadow)" : " (lit)");
                    c.worst = s.str();
                }
            }
        }
    if (worst <= 2) c.worst.clear();
    return c;
}

class ShadowCatcher : public phong::test::RenderPathTest {
protected:
    ShadowCatcher() : RenderPathTest(makePrimitive(Primitive::Cube), kSize) {}
    ShadowRays rays{mesh, glm::mat4(1.0f)};
};

} // namespace

TEST(ShadowCatcherRule, TheGroundIsUnderTheModelsLowestPointAndItsShareIsTheLightTheShadowsLeave) {
    const Bounds box{{-1.0f, -2.0f, -1.0f}, {1.0f, 2.0f, 1.0f}};
    EXPECT_FLOAT_EQ(groundHeight(box, glm::mat4(1.0f)), -2.0f);
    // Lying on its side (turned 90 degrees about Z) and raised by 3: its half-width of 1 is below.
    const glm::mat4 turned = glm::rotate(glm::translate(glm::mat4(1.0f), {0.0f, 3.0f, 0.0f}), glm::radians(90.0f), {0.0f, 0.0f, 1.0f});
    EXPECT_NEAR(groundHeight(box, turned), 2.0f, 1e-5f);

    // One sun straight down, ambient la: fully shadowed ground keeps la / (la + ld).
    Scene scene = catcherScene();
    scene.lights.resize(1);
    scene.lights[0].direction = {0.0f, -1.0f, 0.0f};
    scene.lights[0].ld = glm::vec3(0.6f);
    const MeshData cube = makePrimitive(Primitive::Cube);
    const ShadowRays rays(cube, glm::mat4(1.0f));
    const glm::vec3 under = shadowCatcherShare(scene, {0.0f, -1.0f, 0.0f}, &rays);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(under[c], scene.ambient[c] / (scene.ambient[c] + 0.6f), 1e-5f) << c;
    EXPECT_EQ(shadowCatcherShare(scene, {3.0f, -1.0f, 0.0f}, &rays), glm::vec3(1.0f)) << "lit ground is not there";
    EXPECT_EQ(shadowCatcherShare(scene, {0.0f, -1.0f, 0.0f}, nullptr), glm::vec3(1.0f)) << "no rays: no shadow";
    scene.lights.clear();
    scene.ambient = glm::vec3(0.0f);
    EXPECT_EQ(shadowCatcherShare(scene, {0.0f, -1.0f, 0.0f}, &rays), glm::vec3(1.0f)) << "no light at all: nothing to take";
}

TEST_P(ShadowCatcher, TheGroundDarkensTheBackgroundByTheShareOfItsLightTheShadowsTake) {
    for (const bool normalized : {false, true}) {
        Scene scene = catcherScene();
        scene.normalizeEnergy = normalized;
        const Comparison c = compareGround(scene, render(scene), rays, nullptr, [&](int, int) { return scene.background; });
        EXPECT_EQ(c.worst, "") << (normalized ? "normalized" : "plain");
        EXPECT_GT(c.compared, kSize * kSize / 3);
        EXPECT_GT(c.shadowed, 400) << "both shadows fall on the ground";
    }
}

TEST_P(ShadowCatcher, WithoutTheCatcherOrSeenFromBelowTheGroundIsNotThere) {
    Scene scene = catcherScene();
    scene.shadowCatcher = false;
    const auto plain = [&](int, int) { return scene.background; };
    const Comparison off = compareGround(scene, render(scene), rays, nullptr, plain);
    EXPECT_EQ(off.worst, "") << "off: the background everywhere";
    EXPECT_GT(off.shadowed, 400) << "where the shadows would fall";
    // From below, the ground would hide the model: it is not drawn.
    scene.shadowCatcher = true;
    scene.camera.eye = {0.0f, -3.0f, 5.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    const Image below = render(scene);
    scene.shadowCatcher = false;
    EXPECT_EQ(below.rgb, render(scene).rgb);
}

TEST_P(ShadowCatcher, OverTheEnvironmentsImageTheShadowDarkensTheImageAndTheEnvironmentLightensIt) {
    Scene scene = catcherScene();
    scene.environment.file = "studio";
    scene.environment.intensity = 0.5f;
    scene.environment.background = EnvironmentBackground::Image;
    Scene without = scene;
    without.shadowCatcher = false;
    const Image behind = render(without);
    const std::shared_ptr<const EnvironmentLighting> lighting = renderer->environmentLighting(scene);
    ASSERT_NE(lighting, nullptr);
    const Comparison c = compareGround(scene, render(scene), rays, lighting.get(), [&](int px, int py) {
        const std::uint8_t* p = behind.pixel(px, py);
        return glm::vec3(p[0], p[1], p[2]) / 255.0f; // linear output, no tone map: the image's light itself
    });
    EXPECT_EQ(c.worst, "");
    EXPECT_GT(c.shadowed, 400);
}

INSTANTIATE_TEST_SUITE_P(Paths, ShadowCatcher, phong::test::allRenderPaths(), phong::test::renderPathName);
