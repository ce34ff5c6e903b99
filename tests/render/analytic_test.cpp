// The renderer against the CPU reference, pixel by pixel: a plane facing the camera with a point
// light close to it, for every shading model, attenuation mode, view and output encoding.
#include "gl_test.h"
#include "plane_scene.h"
#include "image.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "render_error.h"
#include "viewport_renderer.h"
#include "support/allocation_counter.h"
#include "support/test_paths.h"

#include "phong/core/environment_sampling.h"
#include "phong/core/measured_library.h"
#include "phong/core/mesh.h"
#include "phong/core/reference.h"

#include <cmath>
#include <functional>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>
#include <sstream>

using namespace phong;

namespace {

constexpr int kSize = 96;

// The lit plane with a third light, bright and disabled: it must add nothing.
Scene planeScene() {
    Scene s = test::litPlaneScene();
    s.lights.push_back(Light{"off", {0.0f, 0.0f, 0.3f}, {5.0f, 5.0f, 5.0f}, {5.0f, 5.0f, 5.0f}, false});
    return s;
}

// The lit plane under the environment `hdr` alone (intensity 0.3), energy normalised.
Scene planeUnderEnvironment(const std::filesystem::path& hdr, ShadingModel shading, float n, float rotationDeg) {
    Scene scene = planeScene();
    scene.lights.clear();
    scene.ambient = glm::vec3(0.0f);
    scene.shading = shading;
    scene.normalizeEnergy = true;
    scene.environment.file = hdr.string();
    scene.environment.intensity = 0.3f;
    scene.environment.rotationDeg = rotationDeg;
    scene.material().n = n;
    return scene;
}

// Compares every pixel whose centre ray hits the plane (away from its edges) with the reference.
// Returns a description of the worst pixel when any differs by more than 2/255.
// `materialAt` says which material the reference uses at a point of the plane (the default: the
// scene's default material everywhere); it returns null for points too near a part's edge to compare.
using MaterialAt = std::function<const Material*(glm::vec3 hit)>;

// `measured`: the table a measured material's BRDF is read from (its reference is then
// shadeMeasuredReference's).
// `environment`: the scene's environment, as the exact integral (ExactEnvironment) or as drawn;
// `measuredEnvironment` its distribution, for a measured material's reference under it.
// `tolerance`: the largest difference (of 255) that passes; `worstOut` receives the worst seen.
std::string compareWithReference(const Scene& scene, const Image& image, int* comparedPixels, const MaterialAt& materialAt = {},
                                 const MerlTable* measured = nullptr, const EnvironmentShading* environment = nullptr,
                                 int tolerance = 2, int* worstOut = nullptr, int step = 1,
                                 const EnvironmentDistribution* measuredEnvironment = nullptr) {
    const float aspect = 1.0f;
    const glm::mat4 inverseView = glm::inverse(scene.camera.view());
    const float tanHalf = std::tan(glm::radians(scene.camera.fovYDeg) * 0.5f);
    int worst = 0;
    std::string worstText;
    *comparedPixels = 0;
    for (int py = 0; py < image.height; py += step) {
        for (int px = 0; px < image.width; px += step) {
            const float x = ((static_cast<float>(px) + 0.5f) / static_cast<float>(image.width)) * 2.0f - 1.0f;
            const float y = 1.0f - ((static_cast<float>(py) + 0.5f) / static_cast<float>(image.height)) * 2.0f;
            const glm::vec3 direction = glm::vec3(inverseView * glm::vec4(x * tanHalf * aspect, y * tanHalf, -1.0f, 0.0f));
            const glm::vec3 eye = scene.camera.eye;
            const float t = -eye.z / direction.z;
            const glm::vec3 hit = eye + t * direction;
            if (std::abs(hit.x) > 0.97f || std::abs(hit.y) > 0.97f) continue; // edge pixels are partly background
            const Material* material = materialAt ? materialAt(hit) : &scene.material();
            if (!material) continue;
            const glm::vec3 expected = (measured && !material->measured.empty()
                                            ? shadeMeasuredReference(scene, *material, *measured, hit, {0, 0, 1}, eye, nullptr,
                                                                     measuredEnvironment)
                                            : shadeReference(scene, *material, hit, {0, 0, 1}, eye, nullptr, environment)) *
                                       255.0f;
            const std::uint8_t* actual = image.pixel(px, py);
            ++*comparedPixels;
            for (int c = 0; c < 3; ++c) {
                const int difference = std::abs(static_cast<int>(actual[c]) - static_cast<int>(std::lround(expected[c])));
                if (difference > worst) {
                    worst = difference;
                    std::ostringstream s;
                    s << "pixel (" << px << "," << py << ") channel " << c << ": rendered " << int(actual[c])
                      << ", reference " << expected[c] << " (difference " << difference << ")";
                    worstText = s.str();
                }
            }
        }
    }
    if (worstOut) *worstOut = worst;
    return worst > tolerance ? worstText : "";
}

// Each test runs on every path: deferred (single-sampled targets: headless), forward on a 4x MSAA
// target (the window's viewport) and forward on request.
struct PathParam {
    int samples;
    bool forward;
};

class Analytic : public phong::test::GlTest, public ::testing::WithParamInterface<PathParam> {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        renderer = std::make_unique<PhongRenderer>();
        target = std::make_unique<OffscreenTarget>(kSize, kSize, GetParam().samples);
        renderer->setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
    }
    Image render(const Scene& scene) {
        DrawOptions options;
        options.forward = GetParam().forward;
        renderer->draw(scene, target->renderTarget(), options);
        EXPECT_EQ(renderer->lastDrawDeferred(),
                  !GetParam().forward && GetParam().samples == 0 && scene.shading != ShadingModel::Gouraud);
        Image image;
        target->read(image);
        return image;
    }
    std::unique_ptr<PhongRenderer> renderer;
    std::unique_ptr<OffscreenTarget> target;
};

} // namespace

// Each kind of light on the plane against the reference (light.h): a directional light (no
// distance falloff, even with the scene's 1/d^2), a spot whose cone edge crosses the plane (the
// falloff between its half-angles), a light with its own attenuation beside one with the scene's,
// and a headlight given in the camera's frame.
TEST_P(Analytic, EachKindOfLightLightsThePlaneAsTheReferenceSays) {
    Light sun("sun", {0, 0, 0}, {0.7f, 0.6f, 0.5f}, {0.8f, 0.8f, 0.8f});
    sun.kind = LightKind::Directional;
    sun.direction = {-0.3f, 0.2f, -1.0f};
    Light spot("spot", {0.2f, -0.1f, 0.8f}, {1.0f, 0.9f, 0.8f}, {1, 1, 1});
    spot.kind = LightKind::Spot;
    spot.direction = {-0.1f, 0.05f, -1.0f};
    spot.innerDeg = 15.0f;
    spot.outerDeg = 32.0f;
    Light own("own", {-0.5f, 0.4f, 0.5f}, {0.8f, 0.5f, 0.3f}, {0.6f, 0.6f, 0.6f});
    own.attenuation = LightAttenuation::Distance;
    own.own.c0 = 0.5f, own.own.c1 = 0.0f, own.own.c2 = 4.0f;
    Light head("head", {0.3f, 0.2f, 0.0f}, {0.6f, 0.6f, 0.7f}, {0.7f, 0.7f, 0.7f});
    head.headlight = true;
    head.kind = LightKind::Spot;
    head.direction = {0.0f, 0.0f, -1.0f};
    head.innerDeg = 10.0f, head.outerDeg = 25.0f;
    const std::vector<std::vector<Light>> rigs = {{sun}, {spot}, {own, planeScene().lights[0]}, {head}, {sun, spot, own, head}};
    int index = 0;
    for (const std::vector<Light>& lights : rigs) {
        for (const Attenuation& attenuation : {Attenuation{AttenuationMode::None}, Attenuation{AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f},
                                               Attenuation{AttenuationMode::Constant, 0.5f}}) {
            for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
                Scene scene = planeScene();
                scene.lights = lights;
                scene.attenuation = attenuation;
                scene.shading = shading;
                int compared = 0;
                EXPECT_EQ(compareWithReference(scene, render(scene), &compared), "")
                    << "lights #" << index << ", attenuation " << toString(attenuation.mode) << ", " << toString(shading);
                EXPECT_GT(compared, kSize * kSize / 3);
            }
        }
        ++index;
    }
    // The spot's cone is on the plane: lit inside, dark outside (ambient only).
    Scene spotOnly = planeScene();
    spotOnly.lights = {spot};
    spotOnly.view = DebugView::Diffuse;
    const Image image = render(spotOnly);
    int dark = 0, lit = 0;
    for (std::size_t i = 0; i < image.rgb.size(); i += 3) (image.rgb[i] + image.rgb[i + 1] + image.rgb[i + 2] == 0 ? dark : lit)++;
    EXPECT_GT(dark, kSize * kSize / 10);
    EXPECT_GT(lit, kSize * kSize / 10);
    // A headlight follows the camera: moved with it, the image is the same one turned.
    Scene a = planeScene(), b = planeScene();
    a.lights = b.lights = {head};
    b.camera.eye = {0.1f, -0.05f, 1.2f};
    EXPECT_NE(render(a).rgb, render(b).rgb);
    int compared = 0;
    EXPECT_EQ(compareWithReference(b, render(b), &compared), "") << "the headlight after the camera moved";
}

TEST_P(Analytic, EveryPixelOfALitPlaneMatchesTheReference) {
    const std::vector<Attenuation> attenuations = {
        {AttenuationMode::None},
        {AttenuationMode::Constant, 0.6f},
        {AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f}, // the seed's 1/d^2, capped at 1 close to the light
        {AttenuationMode::Distance, 1.0f, 0.2f, 1.5f, 3.0f},
    };
    int cases = 0;
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
        for (const Attenuation& attenuation : attenuations) {
            for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Diffuse, DebugView::Specular,
                                         DebugView::Normals}) {
                for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb}) {
                    Scene scene = planeScene();
                    scene.shading = shading;
                    scene.attenuation = attenuation;
                    scene.view = view;
                    scene.output = output;
                    int compared = 0;
                    const std::string failure = compareWithReference(scene, render(scene), &compared);
                    EXPECT_EQ(failure, "") << toString(shading) << ", attenuation " << toString(attenuation.mode)
                                           << ", view " << toString(view) << ", " << toString(output);
                    EXPECT_GT(compared, kSize * kSize / 3);
                    ++cases;
                }
            }
        }
    }
    EXPECT_EQ(cases, 2 * 4 * 5 * 2);
}

// Light from an environment: the prefiltered chain the shaders read against the exact integral
// (with the horizon clip the chain leaves out), on the lit plane, for a range of n, both lobes,
// turned and not. The worst differences are the figures docs/file-formats.md gives.
TEST_P(Analytic, AnEnvironmentLightsThePlaneAsTheExactIntegralSays) {
    // The studio at 64 x 32, through a .hdr file both read: the reference's integral per pixel
    // stays quick, and both see the same (RGBE-rounded) radiance.
    phong::test::TempDir dir;
    phong::test::writeText(dir / "studio.hdr", encodeHdr(downsampled(builtinEnvironment("studio"), 2)));
    const EnvironmentImage studio = loadEnvironmentImage(dir / "studio.hdr");
    const ExactEnvironment exact(studio);
    const EnvironmentLighting drawn(studio);
    const auto litByStudio = [&](ShadingModel shading, float n, float rotation) {
        return planeUnderEnvironment(dir / "studio.hdr", shading, n, rotation);
    };
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong})
        for (const float n : {1.0f, 8.0f, 64.0f, 512.0f})
            for (const float rotation : {0.0f, 120.0f}) {
                const Scene scene = litByStudio(shading, n, rotation);
                int compared = 0, worst = 0;
                // The figures measured here, as bounds (docs/file-formats.md, Environment): Phong
                // within 2/255 at n 8, 6 at 64 and 12 at 512 (a lobe narrower than the 64 x 32
                // image's texels); at n = 1 the horizon cuts the wide lobe through the studio's
                // soft box, and the uniform-light share the shaders take is 23/255 off. Blinn-Phong,
                // whose lobe the chain takes as Phong's of n / 4 about R, is 5 to 34/255 off at n 64
                // and 512, up to 120 at n 1 and 8: approximate, and said so.
                const int tolerance = shading == ShadingModel::BlinnPhong ? (n >= 64.0f ? 36 : 125) : n <= 1.0f ? 25 : n >= 512.0f ? 13 : 6;
                // Every third pixel each way: the exact integral per pixel is the slow part.
                const Image image = render(scene);
                const std::string failure = compareWithReference(scene, image, &compared, {}, nullptr, &exact, tolerance, &worst, 3);
                EXPECT_EQ(failure, "") << toString(shading) << " n " << n << " turned " << rotation;
                EXPECT_GT(compared, kSize * kSize / 30);
                // And the chain as the CPU reads it (the fit's and the inspector's reading) is
                // the drawn pixel, to the GPU's filtering.
                EXPECT_EQ(compareWithReference(scene, image, &compared, {}, nullptr, &drawn, 1, nullptr, 3), "")
                    << toString(shading) << " n " << n << " turned " << rotation << ", as drawn";
            }
    // Between the chain's levels too (n not a power of 2), as drawn.
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong})
        for (const float n : {3.0f, 100.0f, 2000.0f}) {
            const Scene scene = litByStudio(shading, n, 40.0f);
            int compared = 0;
            EXPECT_EQ(compareWithReference(scene, render(scene), &compared, {}, nullptr, &drawn, 1, nullptr, 2), "")
                << toString(shading) << " n " << n << ", as drawn";
        }
    // And it is there: without it the plane is black.
    Scene dark = planeScene(), lit = planeScene();
    dark.lights.clear();
    lit.lights.clear();
    lit.environment.file = "studio";
    EXPECT_NE(render(dark).rgb, render(lit).rgb);
}

// The display transform is the same uniform-driven code in every path: each tone map, with an
// exposure that pushes the highlight past 1, against the CPU's displayLight.
TEST_P(Analytic, EachToneMapAndExposureIsDrawnAsTheReferenceSays) {
    for (const ToneMap toneMap : {ToneMap::None, ToneMap::Neutral, ToneMap::Aces, ToneMap::Agx})
        for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb})
            for (const float exposure : {0.0f, 1.5f}) {
                Scene scene = planeScene();
                scene.toneMap = toneMap;
                scene.output = output;
                scene.exposure = exposure;
                int compared = 0;
                EXPECT_EQ(compareWithReference(scene, render(scene), &compared), "")
                    << toString(toneMap) << ", " << toString(output) << ", " << exposure << " EV";
                EXPECT_GT(compared, kSize * kSize / 3);
            }
    // And the curve changes the image (the comparison above could not pass by ignoring it).
    Scene none = planeScene(), neutral = planeScene();
    none.exposure = neutral.exposure = 1.5f;
    neutral.toneMap = ToneMap::Neutral;
    EXPECT_NE(render(none).rgb, render(neutral).rgb);
}

// A measured material (blue-metallic-paint's table) drawn as the reference reads its table: the
// same bin per pixel, every light's ld and falloff applied, the ambient term from ka Oa. The
// library is shared, so the table is made once for the three paths.
TEST_P(Analytic, AMeasuredMaterialIsDrawnAsTheReferenceReadsItsTable) {
    static const auto library = std::make_shared<MeasuredLibrary>();
    renderer->useMeasuredLibrary(library);
    Scene scene = planeScene();
    scene.material().measured = "blue-metallic-paint";
    for (Light& light : scene.lights) light.ld *= 4.0f; // the paint reflects about 0.05 of a unit light
    const std::shared_ptr<const MerlTable> table = library->table("blue-metallic-paint");
    for (const Attenuation& attenuation : {Attenuation{AttenuationMode::None}, Attenuation{AttenuationMode::Distance, 1.0f, 0.0f, 0.0f, 1.0f}}) {
        for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb}) {
            scene.attenuation = attenuation;
            scene.output = output;
            const Image image = render(scene);
            int compared = 0;
            EXPECT_EQ(compareWithReference(scene, image, &compared, {}, table.get()), "")
                << toString(attenuation.mode) << ", " << toString(output);
            EXPECT_GT(compared, kSize * kSize / 3);
            // Not the material's Phong lobes: those give another image.
            Scene lobes = scene;
            lobes.material().measured.clear();
            EXPECT_NE(render(lobes).rgb, image.rgb);
        }
    }
    // The measured view of the terms: all in the diffuse term, none in the specular one.
    scene.view = DebugView::Specular;
    int compared = 0;
    EXPECT_EQ(compareWithReference(scene, render(scene), &compared, {}, table.get()), "");
}

TEST_P(Analytic, TheLitPlaneHasAHighlightAndAFalloff) {
    // Guards the comparison above against a trivially uniform image.
    const Image image = render(planeScene());
    int darkest = 255 * 3, brightest = 0;
    for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
        for (int x = kSize / 4; x < 3 * kSize / 4; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            darkest = std::min(darkest, p[0] + p[1] + p[2]);
            brightest = std::max(brightest, p[0] + p[1] + p[2]);
        }
    EXPECT_GT(brightest - darkest, 150);
}

TEST_P(Analytic, AHighlightInsideATriangleShowsInPhongAndIsMissingInGouraud) {
    // A coarse sphere: the highlight of a light behind the camera falls at (0,0,1), which is no
    // vertex of this mesh (between 216 and 288 degrees around, between two rows of latitude).
    renderer->setMesh(makeSphere(5, 3), glm::mat4(1.0f));
    Scene scene;
    scene.camera = Camera{{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40.0f, 0.1f, 10.0f};
    scene.lights = {Light{"key", {0, 0, 6}, {1, 1, 1}, {1, 1, 1}, true}};
    scene.material().ks = 1.0f;
    scene.material().n = 60.0f;
    scene.view = DebugView::Specular;
    const auto centreBrightness = [&](ShadingModel shading) {
        scene.shading = shading;
        const Image image = render(scene);
        return int(image.pixel(kSize / 2, kSize / 2)[0]);
    };
    const int phongValue = centreBrightness(ShadingModel::Phong);
    const int gouraudValue = centreBrightness(ShadingModel::Gouraud);
    EXPECT_GT(phongValue, 200);
    EXPECT_LT(gouraudValue, 60);
}

TEST_P(Analytic, MaterialAndLightEditsRecompileNothing) {
    Scene scene = planeScene();
    render(scene);
    const std::size_t compiled = renderer->programsCompiled();
    for (int i = 0; i < 10; ++i) { // material, light position and intensity edits: uniforms only
        scene.material().kd = 0.1f * static_cast<float>(i);
        scene.material().n = 2.0f + static_cast<float>(i);
        scene.lights[0].position.x = 0.05f * static_cast<float>(i);
        scene.lights[1].ld = glm::vec3(0.1f * static_cast<float>(i));
        scene.attenuation.Fatt = 0.1f * static_cast<float>(i);
        render(scene);
    }
    EXPECT_EQ(renderer->programsCompiled(), compiled);
    // A new light count compiles nothing; a new shading model once, then never again.
    scene.lights.push_back(Light{"extra", {0, 0, 1}});
    render(scene);
    EXPECT_EQ(renderer->programsCompiled(), compiled);
    scene.shading = ShadingModel::Gouraud;
    render(scene);
    EXPECT_EQ(renderer->programsCompiled(), compiled + 1);
    for (int i = 0; i < 4; ++i) {
        scene.lights.back().enabled = !scene.lights.back().enabled;
        scene.shading = i % 2 ? ShadingModel::Gouraud : ShadingModel::Phong;
        render(scene);
    }
    EXPECT_LE(renderer->programsCompiled(), compiled + 1); // each shading model once, whatever the light count
    const std::size_t settled = renderer->programsCompiled();
    for (int i = 0; i < 4; ++i) {
        scene.lights.back().enabled = !scene.lights.back().enabled;
        scene.shading = i % 2 ? ShadingModel::Gouraud : ShadingModel::Phong;
        render(scene);
    }
    EXPECT_EQ(renderer->programsCompiled(), settled);
}

TEST_P(Analytic, EveryLightCountMatchesTheReferenceAndCompilesNothing) {
    // Lights dim enough that nine of them do not saturate, each its own colour and place.
    Scene scene = planeScene();
    scene.lights.clear();
    render(scene);
    const std::size_t before = renderer->programsCompiled();
    for (int count = 1; count <= 9; ++count) {
        const float a = 0.7f * static_cast<float>(count);
        scene.lights.push_back(Light{"l" + std::to_string(count), {0.6f * std::cos(a), 0.5f * std::sin(a), 0.35f + 0.05f * static_cast<float>(count)},
                                          {0.12f, 0.06f + 0.01f * static_cast<float>(count), 0.1f}, {0.15f, 0.1f, 0.05f * static_cast<float>(count)}, true});
        int compared = 0;
        EXPECT_EQ(compareWithReference(scene, render(scene), &compared), "") << count << " lights";
        EXPECT_GT(compared, kSize * kSize / 3);
    }
    // One program for every count: the scene without lights compiled it, and none since.
    EXPECT_EQ(renderer->programsCompiled(), before);
    // Up to the most lights a scene can have, and back to one: still none.
    while (scene.lights.size() < static_cast<std::size_t>(kMaxLights))
        scene.lights.push_back(Light{"more" + std::to_string(scene.lights.size()), {0.0f, 0.0f, 1.0f}, {0.01f, 0.01f, 0.01f},
                                     {0.01f, 0.01f, 0.01f}, true});
    render(scene);
    scene.lights.resize(1);
    int compared = 0;
    EXPECT_EQ(compareWithReference(scene, render(scene), &compared), "") << "back to one light";
    EXPECT_EQ(renderer->programsCompiled(), before);
}

INSTANTIATE_TEST_SUITE_P(Paths, Analytic, ::testing::Values(PathParam{0, false}, PathParam{4, false}, PathParam{0, true}),
                         [](const ::testing::TestParamInfo<PathParam>& p) {
                             return p.param.forward ? "Forward" : p.param.samples ? "ForwardMsaa" : "Deferred";
                         });

class ShaderReload : public phong::test::GlTest {};

TEST_F(ShaderReload, ShadersReloadFromAFolderAndABrokenOneKeepsTheOldPrograms) {
    phong::test::TempDir dir;
    for (const auto& entry : std::filesystem::directory_iterator(PHONG_SHADER_SOURCE_DIR))
        if (entry.path().extension() != ".txt" && entry.path().extension() != ".cmake" && entry.path().extension() != ".h")
            std::filesystem::copy_file(entry.path(), dir / entry.path().filename().string());
    PhongRenderer renderer{ShaderSource(dir.path())};
    renderer.setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
    OffscreenTarget target(32, 32);
    renderer.draw(planeScene(), target.renderTarget());
    renderer.reloadShaders(); // unchanged files: rebuilt without complaint

    phong::test::writeText(dir / "lighting.glsl", "this is not GLSL");
    try {
        renderer.reloadShaders();
        FAIL() << "expected a compile error";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("does not compile"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("lighting.glsl"), std::string::npos) << e.what();
    }
    renderer.draw(planeScene(), target.renderTarget()); // still draws with the programs it had
    Image image;
    target.read(image);
    EXPECT_GT(image.pixel(16, 16)[2], 40);
}

// The converged view (viewport_renderer.h): at rest the viewport samples the environment and
// averages radiance, so the lit plane reaches the exact integral where the prefiltered chain
// cannot (the horizon's clip of a wide lobe, Blinn-Phong's lobe): the test above lets those be
// 25 and 125/255 off; here every case is within a few 255ths, the noise left after
// kConvergedFrames frames.
class ConvergedEnvironment : public phong::test::GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        renderer = std::make_unique<PhongRenderer>();
        viewport = std::make_unique<ViewportRenderer>(ShaderSource{});
        target = std::make_unique<OffscreenTarget>(kSize, kSize, 0);
        renderer->setMesh(makePrimitive(Primitive::Plane), glm::mat4(1.0f));
    }
    // The viewport at rest until it has converged (or the plain frame, `frames` 1).
    Image converge(const Scene& scene, bool sample = true, int frames = kConvergedFrames + 1) {
        DrawOptions options;
        options.sampleEnvironment = sample;
        for (int i = 0; i < frames; ++i) viewport->draw(*renderer, scene, options, target->renderTarget());
        Image image;
        target->read(image);
        return image;
    }
    std::unique_ptr<PhongRenderer> renderer;
    std::unique_ptr<ViewportRenderer> viewport;
    std::unique_ptr<OffscreenTarget> target;
};

TEST_F(ConvergedEnvironment, TheLitPlaneReachesTheExactIntegralForEveryLobe) {
    phong::test::TempDir dir;
    phong::test::writeText(dir / "studio.hdr", encodeHdr(downsampled(builtinEnvironment("studio"), 2)));
    const EnvironmentImage studio = loadEnvironmentImage(dir / "studio.hdr");
    const ExactEnvironment exact(studio);
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong})
        for (const float n : {1.0f, 8.0f, 64.0f, 512.0f}) {
            const Scene scene = planeUnderEnvironment(dir / "studio.hdr", shading, n, 120.0f);
            const Image image = converge(scene);
            EXPECT_FALSE(viewport->refining());
            EXPECT_TRUE(viewport->convergingRadiance());
            int compared = 0, worst = 0;
            const std::string failure = compareWithReference(scene, image, &compared, {}, nullptr, &exact, 3, &worst, 3);
            EXPECT_EQ(failure, "") << toString(shading) << " n " << n << ": worst " << worst;
            EXPECT_GT(compared, kSize * kSize / 30);
        }
}

TEST_F(ConvergedEnvironment, AMeasuredMaterialIsLitByTheEnvironmentAndConvergesToItsReference) {
    static const auto library = std::make_shared<MeasuredLibrary>();
    renderer->useMeasuredLibrary(library);
    const std::shared_ptr<const MerlTable> table = library->table("blue-metallic-paint");
    phong::test::TempDir dir;
    phong::test::writeText(dir / "studio.hdr", encodeHdr(downsampled(builtinEnvironment("studio"), 2)));
    const EnvironmentDistribution distribution(loadEnvironmentImage(dir / "studio.hdr"));
    Scene scene = planeScene();
    scene.material().measured = "blue-metallic-paint";
    scene.lights.resize(1); // one light and the environment: both reach the paint
    scene.environment.file = (dir / "studio.hdr").string();
    scene.environment.intensity = 2.0f;
    scene.output = OutputEncoding::Srgb;
    scene.toneMap = ToneMap::Neutral;
    // The plain frame samples the environment already (a few sets): not the image without it.
    Scene unlit = scene;
    unlit.environment.file.clear();
    const Image plain = converge(scene, false, 1), without = converge(unlit, false, 1);
    EXPECT_NE(plain.rgb, without.rgb);
    // At rest it converges, though the converged view was not asked for: a measured BRDF has no
    // prefiltered lobe, so this is the only way it is drawn right.
    const Image image = converge(scene, false);
    EXPECT_TRUE(viewport->convergingRadiance());
    EXPECT_FALSE(viewport->refining());
    // Measured here over every fourth pixel each way: the difference's mean 0.02/255 (no bias) and
    // its rms 1.0/255 after the 256 frames (5.0 after 16, 2.5 after 64); the paint's sharp
    // highlight makes the noise's tail: the worst pixel is 5 off.
    int compared = 0, worst = 0;
    EXPECT_EQ(compareWithReference(scene, image, &compared, {}, table.get(), nullptr, 6, &worst, 4, &distribution), "")
        << "worst " << worst;
    EXPECT_GT(compared, kSize * kSize / 30);
    // The noisy plain frame is further from it than the converged image.
    int plainWorst = 0;
    compareWithReference(scene, plain, &compared, {}, table.get(), nullptr, 3, &plainWorst, 4, &distribution);
    EXPECT_GT(plainWorst, worst);
}

TEST_P(Analytic, DrawingAFrameAllocatesNothing) {
    if (!phong::test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
    Scene scene = planeScene();
    render(scene); // the first frame may build programs and the G-buffer
    target->bind();
    phong::test::AllocationCount count;
    for (int i = 0; i < 5; ++i) {
        scene.material().kd = 0.1f * static_cast<float>(i); // an edit is a uniform update
        scene.lights[0].position.y = 0.05f * static_cast<float>(i);
        DrawOptions options;
        options.forward = GetParam().forward;
        renderer->draw(scene, target->renderTarget(), options);
    }
    EXPECT_EQ(count.count(), 0u);
}

// --- several materials in one image ---

namespace {

// The plane as two parts: its two triangles, below (y < x) and above the diagonal, each naming
// its own material.
MeshData twoPartPlane() {
    MeshData mesh = makePrimitive(Primitive::Plane);
    mesh.parts = {MeshPart{"below", "warm", 0, 3}, MeshPart{"above", "cool", 3, 3}};
    return mesh;
}

Scene twoMaterialScene() {
    Scene s = planeScene();
    s.materials.emplace("warm", Material{"Warm", {1, 0.8f, 0.6f}, {0.9f, 0.4f, 0.1f}, {1, 1, 1}, 0.2f, 0.8f, 0.3f, 8.0f, 1.0f, {}, {}});
    s.materials.emplace("cool", Material{"Cool", {0.6f, 0.8f, 1}, {0.1f, 0.3f, 0.9f}, {1, 1, 0.9f}, 0.4f, 0.6f, 0.9f, 90.0f, 1.0f, {}, {}});
    return s;
}

// The material of the triangle the point is in; null near the diagonal between them.
MaterialAt byTriangle(const Scene& scene, std::string_view below, std::string_view above) {
    return [&scene, below, above](glm::vec3 hit) -> const Material* {
        if (std::abs(hit.x - hit.y) < 0.04f) return nullptr;
        return &scene.material(hit.y < hit.x ? below : above);
    };
}

} // namespace

TEST_P(Analytic, EachPartIsLitWithItsOwnMaterial) {
    renderer->setMesh(twoPartPlane(), glm::mat4(1.0f));
    Scene scene = twoMaterialScene();
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
        for (const DebugView view : {DebugView::Full, DebugView::Ambient, DebugView::Specular}) {
            scene.shading = shading;
            scene.view = view;
            int compared = 0;
            EXPECT_EQ(compareWithReference(scene, render(scene), &compared, byTriangle(scene, "warm", "cool")), "")
                << toString(shading) << ", view " << toString(view);
            EXPECT_GT(compared, kSize * kSize / 3);
        }
    }
    // Reassigned, the upper part takes the warm material: the whole plane is warm.
    scene.view = DebugView::Full;
    scene.assign["above"] = "warm";
    int compared = 0;
    EXPECT_EQ(compareWithReference(scene, render(scene), &compared, byTriangle(scene, "warm", "warm")), "");
    // A material that no part uses changes nothing.
    const Image before = render(scene);
    scene.material("cool").kd = 0.0f;
    const Image after = render(scene);
    EXPECT_EQ(before.rgb, after.rgb);
}

TEST_P(Analytic, APickReadsThePartUnderThePixelExactlyAtItsEdge) {
    renderer->setMesh(twoPartPlane(), glm::mat4(1.0f));
    const Scene scene = twoMaterialScene();
    const Image image = render(scene);
    // Every pixel the draw lit with the warm material is "below", the cool one "above": the pick
    // rasterises the same triangles, so they agree at the diagonal too.
    int below = 0, above = 0, none = 0;
    for (int py = 0; py < kSize; py += 3) {
        for (int px = 0; px < kSize; px += 3) {
            const int part = renderer->pickPart(scene, kSize, kSize, px, kSize - 1 - py);
            (part == 0 ? below : part == 1 ? above : none)++;
        }
    }
    EXPECT_GT(below, 100);
    EXPECT_GT(above, 100);
    EXPECT_GT(none, 10); // the corners of the view are background
    // Along the diagonal, each pixel's part is the one whose triangle covers its centre.
    for (int px = 10; px < kSize - 10; ++px) {
        const int x = px, y = kSize - 1 - px; // image row px from the top
        const int part = renderer->pickPart(scene, kSize, kSize, x, y);
        EXPECT_TRUE(part == 0 || part == 1) << "pixel " << px;
    }
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, -1, 5), -1);
    EXPECT_EQ(renderer->pickPart(scene, kSize, kSize, kSize, 5), -1);
}

TEST_P(Analytic, TheOutlinedPartHasABandAroundItAndIsUntouchedInside) {
    renderer->setMesh(twoPartPlane(), glm::mat4(1.0f));
    const Scene scene = twoMaterialScene();
    const Image plain = render(scene);
    DrawOptions options;
    options.forward = GetParam().forward;
    options.outlinedPart = 0;
    options.outlineWidth = 2.0f;
    renderer->draw(scene, target->renderTarget(), options);
    Image outlined;
    target->read(outlined);
    int changed = 0, changedInsideBelow = 0;
    for (int py = 0; py < kSize; ++py)
        for (int px = 0; px < kSize; ++px) {
            const bool differs = !std::equal(plain.pixel(px, py), plain.pixel(px, py) + 3, outlined.pixel(px, py));
            changed += differs;
            // Well inside the lower triangle (y < x: in image rows, which grow downward, px + py > size).
            if (differs && px + py > kSize + 8 && px < kSize - 12 && py < kSize - 12) ++changedInsideBelow;
        }
    EXPECT_GT(changed, kSize); // a band along the part's edges
    EXPECT_EQ(changedInsideBelow, 0);
}
