// Hand-computed values of equation (7), term by term, for the CPU reference.
#include "phong/core/inspection.h"
#include "phong/core/reference.h"

#include <cmath>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>
#include <random>

using namespace phong;

namespace {

constexpr float kEps = 1e-5f;

Scene oneLightScene(glm::vec3 lightPosition) {
    Scene s;
    s.material() = Material{"Test", {1, 1, 1}, {1, 0.5f, 0.25f}, {1, 1, 1}, 0.1f, 0.8f, 0.5f, 2.0f, 1.0f, {}, {}};
    s.ambient = {0.2f, 0.2f, 0.2f};
    s.lights = {Light{"l", lightPosition, {1, 1, 1}, {1, 1, 1}, true}};
    return s;
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float eps = kEps) {
    EXPECT_NEAR(actual.r, expected.r, eps);
    EXPECT_NEAR(actual.g, expected.g, eps);
    EXPECT_NEAR(actual.b, expected.b, eps);
}

const glm::vec3 P{0, 0, 0}, N{0, 0, 1};

} // namespace

TEST(Reference, HeadOnLightGivesEachTermItsFullValue) {
    const LightingTerms t = evaluateLighting(oneLightScene({0, 0, 1}), P, N, {0, 0, 1});
    expectNear(t.ambient, glm::vec3(0.02f));                // ka Oa la = 0.1 * 1 * 0.2
    expectNear(t.diffuse, glm::vec3(0.8f, 0.4f, 0.2f));     // kd Od ld (L.N), L.N = 1
    expectNear(t.specular, glm::vec3(0.5f));                // ks Os ls (R.V)^n, R.V = 1
}

TEST(Reference, LightAt45DegreesGivesCosineDiffuseAndPoweredSpecular) {
    const LightingTerms t = evaluateLighting(oneLightScene({1, 0, 1}), P, N, {0, 0, 2});
    const float cos45 = std::sqrt(0.5f);
    expectNear(t.diffuse, 0.8f * glm::vec3(1, 0.5f, 0.25f) * cos45);
    // R = (-cos45, 0, cos45), V = (0,0,1): R.V = cos45, squared = 0.5.
    expectNear(t.specular, glm::vec3(0.5f * 0.5f));
}

TEST(Reference, BlinnPhongUsesTheHalfVector) {
    Scene s = oneLightScene({1, 0, 1});
    s.shading = ShadingModel::BlinnPhong;
    const LightingTerms t = evaluateLighting(s, P, N, {0, 0, 2});
    const float nDotH = 1.70710678f / std::sqrt(0.5f + 1.70710678f * 1.70710678f);
    expectNear(t.specular, glm::vec3(0.5f * nDotH * nDotH));
}

TEST(Reference, GouraudBlendsTheVertexValuesAndMissesAHighlightInside) {
    // A triangle around P whose vertices lie well off the highlight, which sits at P.
    Scene s = oneLightScene({0, 0, 1});
    s.material().n = 50.0f;
    s.material().ks = 1.0f;
    s.shading = ShadingModel::Gouraud;
    const glm::vec3 eye{0, 0, 2};
    const std::array<glm::vec3, 3> corners = {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(0, 1.2f, 0)};
    const std::array<glm::vec3, 3> normals = {N, N, N};
    // At a vertex, Gouraud is the equation there.
    expectNear(shadeGouraudReference(s, corners, normals, {1, 0, 0}, eye), shadeReference(s, corners[0], N, eye));
    // Inside, it is the blend of the vertex values, not the equation at the point.
    const glm::vec3 weights{0.3f, 0.3f, 0.4f};
    glm::vec3 blend(0.0f);
    for (int i = 0; i < 3; ++i) blend += weights[i] * evaluateLighting(s, corners[std::size_t(i)], N, eye).sum();
    expectNear(shadeGouraudReference(s, corners, normals, weights, eye), glm::clamp(blend, 0.0f, 1.0f));
    const glm::vec3 centre = weights.x * corners[0] + weights.y * corners[1] + weights.z * corners[2];
    const float phong = shadeReference(s, centre, N, eye).r, gouraud = shadeGouraudReference(s, corners, normals, weights, eye).r;
    EXPECT_GT(phong - gouraud, 0.3f) << "the highlight inside the triangle shows in Phong only";
    // The normals view stays per point.
    s.view = DebugView::Normals;
    expectNear(shadeGouraudReference(s, corners, normals, weights, eye), shadeReference(s, centre, N, eye));
}

TEST(Reference, AttenuationModes) {
    Scene s = oneLightScene({1, 0, 1}); // d = sqrt(2)
    const glm::vec3 eye{0, 0, 2};
    const LightingTerms none = evaluateLighting(s, P, N, eye);

    s.attenuation = {AttenuationMode::Constant, 0.3f};
    LightingTerms t = evaluateLighting(s, P, N, eye);
    expectNear(t.diffuse, 0.3f * none.diffuse);
    expectNear(t.specular, 0.3f * none.specular);
    expectNear(t.ambient, none.ambient); // Fatt never touches the ambient term

    s.attenuation = {AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f}; // the seed's 1/d^2
    t = evaluateLighting(s, P, N, eye);
    expectNear(t.diffuse, 0.5f * none.diffuse);

    s.attenuation = {AttenuationMode::Distance, 1.0f, 1.0f, 0.5f, 0.0f}; // 1 / (1 + 0.5 sqrt 2)
    t = evaluateLighting(s, P, N, eye);
    expectNear(t.specular, none.specular / (1.0f + 0.5f * std::sqrt(2.0f)));

    s.attenuation = {AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 0.1f}; // 1/(0.2) > 1: capped at 1
    t = evaluateLighting(s, P, N, eye);
    expectNear(t.diffuse, none.diffuse);
}

TEST(Reference, DistanceAttenuationIsPerLight) {
    Scene s = oneLightScene({0, 0, 2});
    s.lights.push_back(Light{"far", {0, 0, 4}, {1, 1, 1}, {0, 0, 0}, true});
    s.attenuation = {AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f};
    s.material().ks = 0.0f;
    const LightingTerms t = evaluateLighting(s, P, N, {0, 0, 5});
    expectNear(t.diffuse, 0.8f * glm::vec3(1, 0.5f, 0.25f) * (1.0f / 4.0f + 1.0f / 16.0f));
}

TEST(Reference, AttenuationFactorNeverDividesByZero) {
    const Attenuation a{AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 0.0f};
    EXPECT_EQ(a.factor(0.0f), 1.0f);
    EXPECT_EQ(a.factor(5.0f), 1.0f);
    const Attenuation seed{AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f};
    EXPECT_EQ(seed.factor(0.0f), 1.0f);
    EXPECT_FLOAT_EQ(seed.factor(4.0f), 1.0f / 16.0f);
}

TEST(Reference, NoDiffuseOrSpecularWhenTheLightIsBehindTheSurface) {
    const LightingTerms t = evaluateLighting(oneLightScene({0, 0, -1}), P, N, {0, 0, 2});
    expectNear(t.diffuse, glm::vec3(0));
    expectNear(t.specular, glm::vec3(0)); // the seed's vertex shader would still add specular here
    expectNear(t.ambient, glm::vec3(0.02f));
    // Grazing: L.N == 0 exactly is also unlit.
    const LightingTerms grazing = evaluateLighting(oneLightScene({1, 0, 0}), P, N, {0, 0, 2});
    expectNear(grazing.diffuse + grazing.specular, glm::vec3(0));
}

TEST(Reference, NormalsFacingAwayAreFlippedTowardTheViewer) {
    const LightingTerms flipped = evaluateLighting(oneLightScene({0, 0, 1}), P, -N, {0, 0, 1});
    expectNear(flipped.diffuse, glm::vec3(0.8f, 0.4f, 0.2f));
}

TEST(Reference, DisabledLightsContributeNothing) {
    Scene s = oneLightScene({0, 0, 1});
    s.lights[0].enabled = false;
    const LightingTerms t = evaluateLighting(s, P, N, {0, 0, 1});
    expectNear(t.diffuse + t.specular, glm::vec3(0));
}

TEST(Reference, ViewsPickOneTermAndOutputIsClampedAndEncoded) {
    Scene s = oneLightScene({0, 0, 1});
    const glm::vec3 eye{0, 0, 1};
    s.view = DebugView::Ambient;
    expectNear(shadeReference(s, P, N, eye), glm::vec3(0.02f));
    s.view = DebugView::Diffuse;
    expectNear(shadeReference(s, P, N, eye), glm::vec3(0.8f, 0.4f, 0.2f));
    s.view = DebugView::Specular;
    expectNear(shadeReference(s, P, N, eye), glm::vec3(0.5f));
    s.view = DebugView::Normals;
    expectNear(shadeReference(s, P, N, eye), glm::vec3(0.5f, 0.5f, 1.0f));
    s.view = DebugView::Full; // 0.02 + 0.8 + 0.5 > 1 in red: clamped
    expectNear(shadeReference(s, P, N, eye), glm::vec3(1.0f, 0.92f, 0.72f));
    s.output = OutputEncoding::Srgb;
    s.view = DebugView::Specular;
    expectNear(shadeReference(s, P, N, eye), glm::vec3(1.055f * std::pow(0.5f, 1 / 2.4f) - 0.055f), 1e-4f);
    expectNear(encodeOutput(OutputEncoding::Srgb, glm::vec3(0.001f)), glm::vec3(0.01292f));
}

TEST(Reference, NeverProducesNanOrInfForAcceptedValues) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    Scene s = oneLightScene({0, 0, 1});
    for (const float n : {kShininessMin, 1.5f, 128.0f, kShininessMax}) {
        s.material().n = n;
        for (int i = 0; i < 2000; ++i) {
            s.lights[0].position = {u(rng), u(rng), u(rng)};
            const glm::vec3 normal{u(rng), u(rng), u(rng) + 0.01f};
            for (const ShadingModel m : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
                s.shading = m;
                const glm::vec3 c = evaluateLighting(s, P, normal, {u(rng), u(rng), 5.0f}).sum();
                ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << "n=" << n;
            }
        }
    }
    s.lights[0].position = P; // a light exactly at the surface point
    const glm::vec3 c = evaluateLighting(s, P, N, {0, 0, 1}).sum();
    EXPECT_TRUE(std::isfinite(c.r));
}

TEST(Reference, ADirectionalLightLightsAlongItsDirectionWithNoFalloff) {
    Scene s = oneLightScene({0, 0, 0});
    s.lights[0].kind = LightKind::Directional;
    s.lights[0].direction = {0, 0, -5}; // straight down onto the +z surface, any length
    s.attenuation = {AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f};
    const LightTerms t = evaluateLight(s, s.material(), s.lights[0], P, N, {0, 0, 1});
    EXPECT_FLOAT_EQ(t.LdotN, 1.0f);
    EXPECT_FLOAT_EQ(t.fatt, 1.0f) << "no distance to fall off with";
    EXPECT_FLOAT_EQ(t.spot, 1.0f);
    // The same at any point of the surface, unlike a point light.
    const LightTerms far = evaluateLight(s, s.material(), s.lights[0], {40, -30, 0}, N, {0, 0, 1});
    EXPECT_FLOAT_EQ(far.LdotN, 1.0f);
    // A zero direction is -Y: grazing the +z surface, so no diffuse.
    s.lights[0].direction = {0, 0, 0};
    EXPECT_NEAR(evaluateLight(s, s.material(), s.lights[0], P, N, {0, 0, 1}).LdotN, 0.0f, kEps);
}

TEST(Reference, ASpotFallsOffAsTheSquareOfItsLinearRampBetweenTheCones) {
    Light spot("s", {0, 0, 1});
    spot.kind = LightKind::Spot;
    spot.direction = {0, 0, -1};
    spot.innerDeg = 10.0f;
    spot.outerDeg = 30.0f;
    const float kDegrees = 3.14159265358979f / 180.0f;
    const auto at = [&](float deg) { return spotFactor(spot, {0, 0, -1}, {std::sin(deg * kDegrees), 0.0f, -std::cos(deg * kDegrees)}); };
    EXPECT_FLOAT_EQ(at(0.0f), 1.0f);
    EXPECT_FLOAT_EQ(at(10.0f), 1.0f);
    EXPECT_FLOAT_EQ(at(30.0f), 0.0f);
    EXPECT_FLOAT_EQ(at(45.0f), 0.0f);
    const float t = (std::cos(20.0f * kDegrees) - std::cos(30.0f * kDegrees)) / (std::cos(10.0f * kDegrees) - std::cos(30.0f * kDegrees));
    EXPECT_NEAR(at(20.0f), t * t, 1e-5f);
    // An outer cone inside the inner one is the inner one; point lights have no cone.
    spot.outerDeg = 5.0f;
    EXPECT_FLOAT_EQ(at(9.0f), 1.0f);
    EXPECT_FLOAT_EQ(at(11.0f), 0.0f);
    spot.kind = LightKind::Point;
    EXPECT_FLOAT_EQ(at(80.0f), 1.0f);
    // In equation (7): f_l = fatt spot.
    Scene s = oneLightScene({0, 0, 1});
    s.lights[0] = spot;
    s.lights[0].kind = LightKind::Spot;
    s.lights[0].outerDeg = 30.0f;
    const glm::vec3 point{std::tan(20.0f * kDegrees), 0.0f, 0.0f};
    const LightTerms lit = evaluateLight(s, s.material(), s.lights[0], point, N, {0, 0, 1});
    EXPECT_NEAR(lit.spot, t * t, 1e-5f);
    EXPECT_NEAR(lit.diffuse.r, lit.spot * lit.fatt * 0.8f * lit.LdotN, 1e-5f);
}

TEST(Reference, ALightsOwnAttenuationReplacesTheScenesAndAHeadlightFollowsTheCamera) {
    Scene s = oneLightScene({0, 0, 2});
    s.attenuation = {AttenuationMode::Constant, 0.5f};
    EXPECT_FLOAT_EQ(evaluateLight(s, s.material(), s.lights[0], P, N, {0, 0, 1}).fatt, 0.5f) << "the scene's";
    s.lights[0].attenuation = LightAttenuation::Distance;
    s.lights[0].own.c0 = 0.0f, s.lights[0].own.c1 = 0.0f, s.lights[0].own.c2 = 1.0f;
    EXPECT_FLOAT_EQ(evaluateLight(s, s.material(), s.lights[0], P, N, {0, 0, 1}).fatt, 0.25f) << "its own 1/d^2";
    s.lights[0].attenuation = LightAttenuation::None;
    EXPECT_FLOAT_EQ(evaluateLight(s, s.material(), s.lights[0], P, N, {0, 0, 1}).fatt, 1.0f);
    // A headlight at the camera's origin is at the eye, wherever the camera goes.
    Light head("h", {0, 0, 0});
    head.headlight = true;
    Camera camera;
    camera.eye = {3, 4, 5};
    camera.target = {0, 0, 0};
    expectNear(lightWorldPosition(head, camera), camera.eye, 1e-5f);
    head.direction = {0, 0, -1}; // the camera's view direction
    expectNear(lightWorldDirection(head, camera), glm::normalize(camera.target - camera.eye), 1e-5f);
    head.headlight = false;
    expectNear(lightWorldPosition(head, camera), {0, 0, 0});
}

TEST(LightMarkers, ADirectionalLightsMarkerIsItsArrowsHeadAndDraggingItTurnsTheLight) {
    Camera camera;
    camera.eye = {0, 0, 5};
    camera.target = {0, 1, 0};
    Light sun("sun");
    sun.kind = LightKind::Directional;
    sun.direction = {0, -2, 0};
    expectNear(lightMarkerPosition(sun, camera), camera.target + glm::vec3(0, kSunMarkerDistance, 0));
    // Dragged to the right of the target: the light travels from there toward the target.
    const LightMarkerEdit turned = lightMarkerDraggedTo(sun, camera, camera.target + glm::vec3(3, 0, 0));
    EXPECT_EQ(turned.field, "direction");
    expectNear(turned.value, {-1, 0, 0});
    // Its own marker position changes nothing.
    sun.direction = glm::normalize(sun.direction);
    expectNear(lightMarkerDraggedTo(sun, camera, lightMarkerPosition(sun, camera)).value, sun.direction);
    // A point light moves; a headlight's position is written in the camera's frame.
    Light lamp("lamp", {1, 2, 3});
    expectNear(lightMarkerPosition(lamp, camera), {1, 2, 3});
    EXPECT_EQ(lightMarkerDraggedTo(lamp, camera, {4, 5, 6}).field, "position");
    expectNear(lightMarkerDraggedTo(lamp, camera, {4, 5, 6}).value, {4, 5, 6});
    lamp.headlight = true;
    const LightMarkerEdit moved = lightMarkerDraggedTo(lamp, camera, {0.5f, 1.0f, 2.0f});
    lamp.position = moved.value;
    expectNear(lightMarkerPosition(lamp, camera), {0.5f, 1.0f, 2.0f}, 1e-5f);
}

TEST(LightMarkers, ASpotsAimHandleEndsItsConeAndDraggingItTurnsTheSpot) {
    Camera camera;
    camera.eye = {0, 0, 5};
    camera.target = {0, 0, 0};
    Light spot("spot", {0, 2, 0});
    spot.kind = LightKind::Spot;
    spot.direction = {0, -3, 0};
    spot.innerDeg = 10.0f, spot.outerDeg = 25.0f;
    expectNear(spotAimPosition(spot, camera), {0, 2 - kSpotAimDistance, 0});
    // Dragged to the side, it points from the light toward the mouse.
    const LightMarkerEdit turned = spotAimDraggedTo(spot, camera, {1, 2, 0});
    EXPECT_EQ(turned.field, "direction");
    expectNear(turned.value, {1, 0, 0});
    expectNear(spotAimDraggedTo(spot, camera, spot.position).value, spot.direction); // on the light: unchanged
    // The cone: its axis to the aim handle, then every other end on the circle of the outer half-angle.
    std::vector<glm::vec3> ends;
    lightGuideLines(spot, camera, ends);
    ASSERT_EQ(ends.size() % 2, 0u);
    ASSERT_LE(ends.size(), kMaxGuideLineEnds);
    expectNear(ends[0], spot.position);
    expectNear(ends[1], spotAimPosition(spot, camera));
    int onTheRim = 0;
    for (std::size_t i = 2; i < ends.size(); ++i) {
        if (ends[i] == spot.position) continue;
        const glm::vec3 d = glm::normalize(ends[i] - spot.position);
        EXPECT_NEAR(glm::degrees(std::acos(glm::dot(d, glm::vec3(0, -1, 0)))), 25.0f, 1e-3f) << i;
        ++onTheRim;
    }
    EXPECT_GE(onTheRim, 24);
    // A directional light's arrow: its head at the marker, the shaft behind it against the way it travels.
    Light sun("sun");
    sun.kind = LightKind::Directional;
    sun.direction = {1, 0, 0};
    ends.clear();
    lightGuideLines(sun, camera, ends);
    ASSERT_GE(ends.size(), 2u);
    expectNear(ends[1], lightMarkerPosition(sun, camera));
    EXPECT_LT(ends[0].x, ends[1].x);
    // A point light has none.
    ends.clear();
    lightGuideLines(Light("lamp"), camera, ends);
    EXPECT_TRUE(ends.empty());
}

TEST(ShadowRays, ALightBehindABlockerGivesVisibilityZeroInTheReferenceAndTheInspector) {
    // A unit quad at z = 0.5 between the plane z = 0 and a light above it.
    MeshData blocker;
    blocker.vertices = {{{-0.5f, -0.5f, 0.5f}, {0, 0, 1}, {0, 0}}, {{0.5f, -0.5f, 0.5f}, {0, 0, 1}, {1, 0}},
                        {{0.5f, 0.5f, 0.5f}, {0, 0, 1}, {1, 1}}, {{-0.5f, 0.5f, 0.5f}, {0, 0, 1}, {0, 1}}};
    blocker.indices = {0, 1, 2, 0, 2, 3};
    const ShadowRays rays(blocker, glm::mat4(1.0f));
    Scene scene;
    scene.camera.eye = {0, 0, 3};
    scene.lights = {Light("key", {0, 0, 1})};
    scene.lights[0].shadows = true;
    EXPECT_EQ(rays.visibility(scene, 0, {0, 0, 0}, {0, 0, 1}), 0.0f);
    EXPECT_EQ(rays.visibility(scene, 0, {2, 0, 0}, {0, 0, 1}), 1.0f) << "past the quad's edge";
    EXPECT_EQ(rays.visibility(scene, 0, {0, 0, 0.5f}, {0, 0, 1}), 1.0f) << "on the blocker itself";
    const PointInspection shadowed = inspectPoint(scene, kDefaultMaterialId, {0, 0, 0}, {0, 0, 1}, std::nullopt, nullptr, &rays);
    ASSERT_EQ(shadowed.lights.size(), 1u);
    EXPECT_EQ(shadowed.lights[0].terms.visibility, 0.0f);
    EXPECT_EQ(shadowed.lights[0].terms.diffuse, glm::vec3(0.0f));
    expectNear(shadowed.total, shadowed.ambient);
    const std::uint8_t rendered[3] = {0, 0, 0};
    EXPECT_EQ(inspectionJson(1, 2, &shadowed, "model", rendered)["lights"][0]["visibility"], 0.0f);
    // Without "shadows", or without rays, the light reaches the point.
    scene.lights[0].shadows = false;
    EXPECT_EQ(rays.visibility(scene, 0, {0, 0, 0}, {0, 0, 1}), 1.0f);
    scene.lights[0].shadows = true;
    const PointInspection lit = inspectPoint(scene, kDefaultMaterialId, {0, 0, 0}, {0, 0, 1});
    EXPECT_EQ(lit.lights[0].terms.visibility, 1.0f);
    EXPECT_GT(lit.total.r, lit.ambient.r);
}
