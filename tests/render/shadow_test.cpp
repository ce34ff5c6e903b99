// Shadows against the reference's ray cast (phong/core/shadows.h): a plane with a cube floating in
// front of it, lit by each kind of light that casts shadows. Shadow maps are approximate at the
// edge (the filter's footprint, the map's texels): pixels within kEdgeBand of the ray-cast edge
// need only lie between the lit and the unlit values; every other pixel of the plane matches the
// reference within 2/255, in shadow and out. Gouraud is left out: it shadows at the vertices, as
// it lights.
#include "render_paths.h"

#include "phong/core/mesh.h"
#include "phong/core/reference.h"
#include "phong/core/shadows.h"

#include <cmath>

#include <glm/trigonometric.hpp>
#include <sstream>

using namespace phong;

namespace {

constexpr int kSize = 128;
// The documented band (docs/rendering.md, "Shadows"): at 128 x 128 over a 2 x 2 plane, a pixel is
// about 2.5 shadow-map texels of a 1024 map fitted to this scene.
constexpr int kEdgeBand = 2;

// The plane z = 0 (2 x 2) and a cube of half-size 0.15 centred 0.35 in front of it.
MeshData planeAndCube() {
    MeshData mesh = makePrimitive(Primitive::Plane);
    const MeshData cube = makePrimitive(Primitive::Cube);
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (Vertex v : cube.vertices) {
        v.position = v.position * 0.15f + glm::vec3(0.0f, 0.0f, 0.35f);
        mesh.vertices.push_back(v);
    }
    for (const std::uint32_t i : cube.indices) mesh.indices.push_back(base + i);
    mesh.tangents.insert(mesh.tangents.end(), cube.tangents.begin(), cube.tangents.end());
    mesh.bounds = computeBounds(mesh.vertices);
    mesh.closedOutward = false;
    return mesh;
}

Scene shadowScene(std::vector<Light> lights) {
    Scene s;
    s.model.primitive = Primitive::Plane;
    s.camera = Camera{{0.1f, -0.05f, 1.6f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 70.0f, 0.1f, 10.0f};
    s.material() = Material{"Test", {0.9f, 0.9f, 1.0f}, {0.2f, 0.6f, 0.9f}, {1.0f, 0.9f, 0.8f}, 0.3f, 0.7f, 0.6f, 24.0f, 1.0f, {}, {}};
    s.ambient = {0.2f, 0.15f, 0.1f};
    for (Light& l : lights) l.shadows = true;
    s.lights = std::move(lights);
    return s;
}

Light pointLight() { return Light{"point", {0.35f, 0.3f, 1.0f}, {0.9f, 0.8f, 0.7f}, {0.6f, 0.6f, 0.6f}}; }
Light spotLight() {
    Light l{"spot", {-0.3f, 0.25f, 1.1f}, {0.8f, 0.8f, 0.9f}, {0.5f, 0.5f, 0.5f}};
    l.kind = LightKind::Spot;
    l.direction = glm::vec3(0.3f, -0.25f, -1.1f);
    l.innerDeg = 30.0f, l.outerDeg = 45.0f;
    return l;
}
Light sunLight() {
    Light l{"sun", {0, 0, 0}, {0.6f, 0.5f, 0.4f}, {0.4f, 0.4f, 0.4f}};
    l.kind = LightKind::Directional;
    l.direction = {-1.0f, 0.7f, -1.0f};
    return l;
}

struct Comparison {
    std::string worst;   // empty when every pixel outside the band matched
    int compared = 0;    // pixels outside the band
    int shadowed = 0;    // of which some light is occluded
    int band = 0;        // pixels in the band
    std::string outside; // a band pixel outside [unlit, lit], or empty
};

Comparison compareShadows(const Scene& scene, const Image& image, const ShadowRays& rays) {
    // Per pixel: -1 (not the plane, or next to the cube's silhouette) or the bits of the lights
    // that reach it.
    std::vector<int> mask(kSize * kSize, -1);
    std::vector<glm::vec3> hits(kSize * kSize);
    const glm::vec3 eye = scene.camera.eye;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const glm::vec3 d = phong::test::cameraRayThrough(scene, px, py, kSize);
            const glm::vec3 hit = eye + rays.nearestHit(eye, d) * d;
            if (std::abs(hit.z) > 1e-4f || std::abs(hit.x) > 0.97f || std::abs(hit.y) > 0.97f) continue;
            int bits = 0;
            for (std::size_t l = 0; l < scene.lights.size(); ++l)
                if (rays.visibility(scene, l, hit, {0, 0, 1}) > 0.5f) bits |= 1 << l;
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
            bool nearEdge = false, nearCube = false;
            for (int dy = -kEdgeBand; dy <= kEdgeBand; ++dy)
                for (int dx = -kEdgeBand; dx <= kEdgeBand; ++dx) {
                    const int x = px + dx, y = py + dy;
                    if (x < 0 || y < 0 || x >= kSize || y >= kSize) continue;
                    const int other = mask[static_cast<std::size_t>(y * kSize + x)];
                    if (other < 0 && std::abs(dx) <= 1 && std::abs(dy) <= 1) nearCube = true;
                    if (other >= 0 && other != bits) nearEdge = true;
                }
            if (nearCube) continue; // the cube's silhouette: MSAA blends it in
            const glm::vec3 hit = hits[static_cast<std::size_t>(py * kSize + px)];
            const std::uint8_t* actual = image.pixel(px, py);
            if (nearEdge) {
                // Between every light reaching it and none of the shadowed ones reaching it.
                Scene unlit = scene;
                for (Light& l : unlit.lights) l.enabled = false;
                Scene lit = scene;
                for (Light& l : lit.lights) l.shadows = false;
                const glm::vec3 low = shadeReference(unlit, scene.material(), hit, {0, 0, 1}, eye) * 255.0f;
                const glm::vec3 high = shadeReference(lit, scene.material(), hit, {0, 0, 1}, eye) * 255.0f;
                ++c.band;
                for (int ch = 0; ch < 3; ++ch)
                    if (actual[ch] + 2.5f < std::min(low[ch], high[ch]) || actual[ch] - 2.5f > std::max(low[ch], high[ch])) {
                        std::ostringstream s;
                        s << "band pixel (" << px << "," << py << ") channel " << ch << ": " << int(actual[ch]) << " outside ["
                          << low[ch] << ", " << high[ch] << "]";
                        c.outside = s.str();
                    }
                continue;
            }
            ++c.compared;
            if (bits != all) ++c.shadowed;
            const glm::vec3 expected = shadeReference(scene, scene.material(), hit, {0, 0, 1}, eye, &rays) * 255.0f;
            for (int ch = 0; ch < 3; ++ch) {
                const int difference = std::abs(static_cast<int>(actual[ch]) - static_cast<int>(std::lround(expected[ch])));
                if (difference > worst) {
                    worst = difference;
                    std::ostringstream s;
                    s << "pixel (" << px << "," << py << ") channel " << ch << ": rendered " << int(actual[ch]) << ", reference "
                      << expected[ch] << (bits != all ? " (in shadow)" : " (lit)");
                    c.worst = s.str();
                }
            }
        }
    if (worst <= 2) c.worst.clear();
    return c;
}

class Shadows : public phong::test::RenderPathTest {
protected:
    Shadows() : RenderPathTest(planeAndCube(), kSize) {}
    ShadowRays rays{mesh, glm::mat4(1.0f)};
};

} // namespace

TEST_P(Shadows, EachKindOfLightCastsTheCubesShadowWhereTheRayCastSaysWithinTheBand) {
    const std::vector<std::pair<std::string, std::vector<Light>>> cases = {
        {"point", {pointLight()}}, {"spot", {spotLight()}}, {"directional", {sunLight()}},
        {"all three", {pointLight(), spotLight(), sunLight()}}};
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
        for (const auto& [name, lights] : cases) {
            Scene scene = shadowScene(lights);
            scene.shading = shading;
            const Comparison c = compareShadows(scene, render(scene), rays);
            EXPECT_EQ(c.worst, "") << name << ", " << toString(shading);
            EXPECT_EQ(c.outside, "") << name << ", " << toString(shading);
            EXPECT_GT(c.compared, kSize * kSize / 3) << name;
            EXPECT_GT(c.shadowed, 150) << name << ": the shadow falls on the plane"; // the cube's shadow is about 30 x 30 pixels
            EXPECT_LT(c.band, c.compared / 4) << name;
        
        }
    }
}

TEST_P(Shadows, LightsPastTheLastShadowSlotAreDrawnUnshadowedAsTheReferenceSays) {
    std::vector<Light> lights;
    for (int i = 0; i < kMaxShadowedLights + 1; ++i) {
        Light l = pointLight();
        l.id = "l" + std::to_string(i);
        l.position.x = -0.4f + 0.2f * static_cast<float>(i);
        l.ld = l.ls = glm::vec3(0.15f);
        lights.push_back(l);
    }
    Scene scene = shadowScene(lights);
    EXPECT_EQ(shadowSlot(scene, 4), -1);
    EXPECT_EQ(shadowedLightsLeftOut(scene), 1);
    const Comparison c = compareShadows(scene, render(scene), rays);
    EXPECT_EQ(c.worst, "");
    EXPECT_GT(c.shadowed, 150);
    const std::vector<std::string> notes = renderer->takeNotes();
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0], "1 light asks for shadows past the first 4 that cast them: drawn unshadowed");
    render(scene);
    EXPECT_TRUE(renderer->takeNotes().empty()) << "said once";
    // Disabling one of the first four gives the fifth its slot.
    scene.lights[0].enabled = false;
    EXPECT_EQ(shadowSlot(scene, 4), 3);
    EXPECT_EQ(compareShadows(scene, render(scene), rays).worst, "");
}

TEST_P(Shadows, AMaterialEditOrAnOrbitDrawsNoShadowMapAndALightMoveDrawsItsOwn) {
    Scene scene = shadowScene({pointLight(), sunLight()});
    Scene plain = scene;
    for (Light& l : plain.lights) l.shadows = false;
    render(plain);
    EXPECT_EQ(renderer->shadowLayersDrawn(), 0) << "lights without shadows draw no shadow map";
    render(scene);
    EXPECT_EQ(renderer->shadowLayersDrawn(), 7) << "six cube faces and the sun's map";
    scene.material().kd = 0.3f;
    scene.camera.eye = {0.3f, 0.1f, 1.5f};
    render(scene);
    EXPECT_EQ(renderer->shadowLayersDrawn(), 7);
    scene.lights[1].direction = {-0.9f, 0.8f, -1.0f};
    const Image moved = render(scene);
    EXPECT_EQ(renderer->shadowLayersDrawn(), 8) << "the sun's map alone";
    EXPECT_EQ(compareShadows(scene, moved, rays).worst, "") << "after the sun turned";
}

INSTANTIATE_TEST_SUITE_P(Paths, Shadows, phong::test::allRenderPaths(), phong::test::renderPathName);
