// The equation made visible, against the CPU reference: the pixel inspector's terms at many
// pixels of varied scenes (the renderer's probe of the surface, then the reference there, must
// give back the pixel drawn), energy normalisation on the GPU, one light solo, the A/B split
// and the headless lobe file.
#include "exit_codes.h"
#include "gl_test.h"
#include "headless.h"
#include "headless_gpu.h"
#include "support/test_paths.h"

#include "phong/core/command.h"
#include "phong/core/framing.h"
#include "phong/core/inspection.h"
#include "phong/core/lobe.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/preset.h"

#include <fstream>
#include <glm/geometric.hpp>
#include <sstream>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

constexpr int kSize = 96;

class EquationViews : public phong::test::GlTest {
protected:
    static HeadlessCommon common() {
        HeadlessCommon c;
        c.size = {kSize, kSize};
        c.quiet = true;
        return c;
    }
};

Scene variedLights() {
    Scene s = defaultScene();
    s.shading = ShadingModel::BlinnPhong;
    s.output = OutputEncoding::Srgb;
    s.attenuation.mode = AttenuationMode::Distance;
    s.attenuation.c0 = 0.2f, s.attenuation.c2 = 0.05f;
    s.lights.push_back(Light{"behind", {0.5f, -0.5f, -3.0f}, {0.6f, 0.6f, 1.0f}, {1, 1, 1}, true});
    s.material().n = 200.0f;
    return s;
}

Scene threeMaterials() {
    Scene s = defaultScene();
    const ModelSource model{Primitive::Sphere, (std::filesystem::path(PHONG_TEST_FIXTURES_DIR) / "obj" / "three_materials.obj").string()};
    LoadModelCommand(model, modelMaterials(model)).apply(s);
    MeshCache meshes;
    s.camera = framingCamera(s, *meshes.get(s.model), viewDirection(CameraView::ThreeQuarter), 1.0f);
    return s;
}

struct Checked {
    int hits = 0, misses = 0;
    std::set<std::string> materials;
};

// Every 6th pixel of the image: the inspector's terms add up, its pixel is the image's, and the
// reference's colour there is the drawn one within 1/255.
Checked inspectEverywhere(HeadlessGpu& gpu, const Scene& scene) {
    Image image;
    gpu.render(scene, image);
    Checked c;
    for (int y = 3; y < kSize; y += 6)
        for (int x = 3; x < kSize; x += 6) {
            const Json j = gpu.inspect(scene, image, x, y);
            EXPECT_EQ(j["pixel"], Json({x, y}));
            const std::uint8_t* p = image.pixel(x, y);
            EXPECT_EQ(j["rendered"], Json({p[0], p[1], p[2]}));
            if (!j["hit"]) {
                ++c.misses;
                EXPECT_FALSE(j.contains("lights"));
                continue;
            }
            ++c.hits;
            c.materials.insert(j["material"].get<std::string>());
            EXPECT_TRUE(j["agrees"]) << "pixel " << x << "," << y << ": " << j.dump();
            for (int ch = 0; ch < 3; ++ch) {
                double sum = j["ambient"][ch].get<double>();
                EXPECT_EQ(j.contains("environment"), scene.environment.on());
                if (j.contains("environment"))
                    sum += j["environment"]["diffuse"][ch].get<double>() + j["environment"]["specular"][ch].get<double>();
                for (const Json& l : j["lights"]) {
                    sum += l["diffuse"][ch].get<double>() + l["specular"][ch].get<double>();
                    if (l["L_dot_N"].get<double>() <= 0.0) {
                        EXPECT_EQ(l["diffuse"][ch].get<double>(), 0.0);
                        EXPECT_EQ(l["specular"][ch].get<double>(), 0.0);
                    }
                }
                EXPECT_NEAR(sum, j["total"][ch].get<double>(), 1e-5);
            }
            EXPECT_EQ(j["lights"].size(), static_cast<std::size_t>(std::count_if(
                                                scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.enabled; })));
        }
    return c;
}

} // namespace

TEST_F(EquationViews, TheInspectorsTermsAreThePixelDrawnAtEveryPixelOfVariedScenes) {
    HeadlessGpu gpu(common());
    Scene plain = defaultScene();
    const Checked a = inspectEverywhere(gpu, plain);
    EXPECT_GT(a.hits, 60);
    EXPECT_GT(a.misses, 30);
    const Checked b = inspectEverywhere(gpu, variedLights());
    EXPECT_GT(b.hits, 60);
    Scene normalised = variedLights();
    normalised.normalizeEnergy = true;
    normalised.shading = ShadingModel::Phong;
    EXPECT_GT(inspectEverywhere(gpu, normalised).hits, 60);
    // Under an environment (a new scene's studio, turned, and the sky under Blinn-Phong): its
    // terms are in the readout, and the pixel is still the reference's.
    Scene lit = starterScene();
    lit.environment.rotationDeg = 75.0f;
    EXPECT_GT(inspectEverywhere(gpu, lit).hits, 40); // the starter frames the sphere with room around it
    lit.environment.file = "sky";
    lit.shading = ShadingModel::BlinnPhong;
    lit.lights.clear();
    EXPECT_GT(inspectEverywhere(gpu, lit).hits, 40); // the starter frames the sphere with room around it
    const Checked parts = inspectEverywhere(gpu, threeMaterials());
    EXPECT_GT(parts.hits, 30);
    EXPECT_GE(parts.materials.size(), 3u) << "each part is inspected with its own material";
}

TEST_F(EquationViews, TheProbedSurfaceIsOnTheSphereWithItsNormal) {
    HeadlessGpu gpu(common());
    const Scene scene = defaultScene();
    Image image;
    gpu.render(scene, image);
    const Json j = gpu.inspect(scene, image, kSize / 2 + 7, kSize / 2 - 5);
    ASSERT_TRUE(j["hit"]);
    const glm::vec3 P(j["position"][0].get<float>(), j["position"][1].get<float>(), j["position"][2].get<float>());
    const glm::vec3 N(j["normal"][0].get<float>(), j["normal"][1].get<float>(), j["normal"][2].get<float>());
    EXPECT_NEAR(glm::length(P), 1.0f, 0.01f); // the unit sphere
    EXPECT_GT(glm::dot(N, glm::normalize(P)), 0.999f);
    EXPECT_GT(P.z, 0.0f); // the front, toward the camera
    EXPECT_EQ(j["part"], "sphere");
}

TEST_F(EquationViews, EnergyNormalisationChangesTheImageAsTheReferenceSays) {
    HeadlessGpu gpu(common());
    Scene scene = defaultScene();
    Image off, on;
    gpu.render(scene, off);
    scene.normalizeEnergy = true;
    gpu.render(scene, on);
    EXPECT_NE(off.rgb, on.rgb);
    const std::size_t before = gpu.renderer().programsCompiled();
    scene.normalizeEnergy = false;
    gpu.render(scene, off);
    EXPECT_EQ(gpu.renderer().programsCompiled(), before) << "the option is a uniform update, not a new program";
}

TEST_F(EquationViews, ALightSoloShowsItsOwnDiffuseAndSpecularOnly) {
    HeadlessGpu gpu(common());
    const Scene scene = variedLights();
    Image full;
    gpu.render(scene, full);
    for (const int solo : {0, 2}) {
        gpu.drawOptions().soloLight = solo;
        Image image;
        gpu.render(scene, image);
        int compared = 0;
        for (int y = 5; y < kSize; y += 9)
            for (int x = 5; x < kSize; x += 9) {
                gpu.drawOptions().soloLight = -1;
                const Json j = gpu.inspect(scene, full, x, y);
                if (!j["hit"]) continue;
                glm::vec3 alone(0.0f);
                for (int ch = 0; ch < 3; ++ch)
                    alone[ch] = j["lights"][static_cast<std::size_t>(solo)]["diffuse"][ch].get<float>() +
                                j["lights"][static_cast<std::size_t>(solo)]["specular"][ch].get<float>();
                const std::array<int, 3> expected = toEightBit(encodeOutput(scene.output, alone));
                ASSERT_TRUE(agreesWithin1(expected, image.pixel(x, y)))
                    << "solo " << solo << " at " << x << "," << y << ": " << int(image.pixel(x, y)[0]) << " vs " << expected[0];
                ++compared;
            }
        EXPECT_GT(compared, 30);
        gpu.drawOptions().soloLight = -1;
    }
}

TEST_F(EquationViews, TheReplayWritesAnInspectionBesideEachSnapshotAndRefusesAPixelOutside) {
    TempDir dir;
    const std::filesystem::path session = dir.path() / "s.json";
    writeText(session, R"({"format": "phong-session", "version": 2, "events": [
        {"op": "snapshot", "name": "one"},
        {"op": "set", "path": "materials.default.kd", "value": 0.3},
        {"op": "snapshot", "name": "two"}]})");
    ReplayOptions o;
    o.common = common();
    o.session = session;
    o.outDir = dir.path() / "out";
    o.inspect = PixelPosition{kSize / 2, kSize / 2};
    std::ostringstream out, err;
    ASSERT_EQ(runReplay(o, out, err), exit_code::kOk) << err.str();
    std::ifstream one(o.outDir / "one.inspect.json"), two(o.outDir / "two.inspect.json");
    const Json a = Json::parse(one), b = Json::parse(two);
    EXPECT_TRUE(a["hit"]);
    EXPECT_NE(a["lights"][0]["diffuse"], b["lights"][0]["diffuse"]); // kd changed between them
    EXPECT_TRUE(b["agrees"]);

    o.inspect = PixelPosition{kSize, 0};
    o.outDir = dir.path() / "out2";
    std::ostringstream err2;
    EXPECT_EQ(runReplay(o, out, err2), exit_code::kBadInput);
    EXPECT_NE(err2.str().find("--inspect"), std::string::npos) << err2.str();
    EXPECT_FALSE(std::filesystem::exists(o.outDir));
}

TEST_F(EquationViews, TheSplitDrawsAAndBEachAsAloneWithANarrowDivider) {
    TempDir dir;
    const std::filesystem::path a = dir.path() / "a.json", b = dir.path() / "b.json";
    Material red, blue;
    red.Od = {0.9f, 0.1f, 0.1f}, blue.Od = {0.1f, 0.2f, 0.9f}, blue.n = 300.0f;
    savePreset(a, red);
    savePreset(b, blue);
    const auto still = [&](std::vector<std::string> presets, std::optional<std::string> compare, float split, const char* name) {
        StillOptions o{common(), std::nullopt, "sphere", std::move(presets), std::nullopt, dir.path() / name};
        o.compare = compare;
        o.split = split;
        std::ostringstream out, err;
        EXPECT_EQ(runStill(o, out, err), exit_code::kOk) << err.str();
        return readPng(dir.path() / name);
    };
    const Image aloneA = still({a.string()}, std::nullopt, 0.5f, "a.png");
    const Image aloneB = still({b.string()}, std::nullopt, 0.5f, "b.png");
    for (const float split : {0.5f, 0.3f}) {
        const Image both = still({b.string()}, a.string(), split, "split.png");
        const int column = static_cast<int>(std::lround(split * kSize));
        int divider = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const std::uint8_t* p = both.pixel(x, y);
                const bool fromA = std::equal(p, p + 3, aloneA.pixel(x, y)), fromB = std::equal(p, p + 3, aloneB.pixel(x, y));
                if (x < column - 1) {
                    ASSERT_TRUE(fromA) << x << "," << y;
                } else if (x > column) {
                    ASSERT_TRUE(fromB) << x << "," << y;
                } else {
                    ++divider;
                }
            }
        EXPECT_EQ(divider, 2 * kSize);
        EXPECT_NE(aloneA.rgb, aloneB.rgb);
    }
}

TEST_F(EquationViews, TheLobeFileHasEveryDegreeAsTheCoreComputesIt) {
    TempDir dir;
    Material m;
    m.n = 12.0f, m.Os = {1.0f, 0.5f, 0.25f};
    savePreset(dir.path() / "p.json", m);
    for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
        const LobeOptions o{dir.path() / "p.json", shading, false, 35.0f, dir.path() / "lobe.csv", true};
        std::ostringstream out, err;
        ASSERT_EQ(runLobe(o, out, err), exit_code::kOk) << err.str();
        std::ifstream csv(o.outFile);
        std::string line;
        std::getline(csv, line);
        EXPECT_EQ(line, "theta_deg,r,g,b");
        const std::vector<LobeSample> expected = sampleLobe(m, shading, false, 35.0f);
        for (const LobeSample& s : expected) {
            ASSERT_TRUE(std::getline(csv, line));
            int theta = 0;
            float r = 0, g = 0, b = 0;
            ASSERT_EQ(std::sscanf(line.c_str(), "%d,%f,%f,%f", &theta, &r, &g, &b), 4) << line;
            EXPECT_EQ(theta, s.thetaDeg);
            EXPECT_FLOAT_EQ(g, s.intensity.g);
        }
        EXPECT_FALSE(std::getline(csv, line));
    }
    const LobeOptions png{dir.path() / "p.json", ShadingModel::Phong, true, 60.0f, dir.path() / "lobe.png", true};
    std::ostringstream out, err;
    ASSERT_EQ(runLobe(png, out, err), exit_code::kOk);
    EXPECT_GT(readPng(png.outFile).width, 0);
    const LobeOptions bad{dir.path() / "p.json", ShadingModel::Phong, false, 120.0f, dir.path() / "x.csv", true};
    EXPECT_EQ(runLobe(bad, out, err), exit_code::kBadInput);
    EXPECT_NE(err.str().find("--incidence"), std::string::npos);
}
