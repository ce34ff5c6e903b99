// The headless replay: every event kind against the committed goldens, the real models framed in
// view, and bad sessions refused with exit code 2 and nothing written.
#include "exit_codes.h"
#include "gl_test.h"
#include "headless.h"
#include "support/test_paths.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

const std::filesystem::path kTests = PHONG_TESTS_DIR;

struct ReplayRun {
    int code;
    std::string out, err;
};

ReplayRun replay(const std::filesystem::path& session, const std::filesystem::path& outDir,
           std::optional<std::filesystem::path> expect = std::nullopt, ImageSize size = {128, 128}) {
    ReplayOptions o;
    o.common.size = size;
    o.common.quiet = true;
    o.session = session;
    o.outDir = outDir;
    o.expectDir = std::move(expect);
    std::ostringstream out, err;
    const int code = runReplay(o, out, err);
    return {code, out.str(), err.str()};
}

std::size_t filesIn(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) return 0;
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

class Replay : public phong::test::GlTest {};

class ReplayGolden : public phong::test::GlTest, public ::testing::WithParamInterface<const char*> {};

} // namespace

TEST_P(ReplayGolden, MatchesItsGoldens) {
    TempDir out;
    const std::string name = GetParam();
    const ReplayRun r = replay(kTests / "sessions" / (name + ".json"), out.path(), kTests / "goldens" / name);
    EXPECT_EQ(r.code, exit_code::kOk) << r.out << r.err;
    const std::size_t goldens = filesIn(kTests / "goldens" / name);
    ASSERT_GT(goldens, 0u);
    std::size_t passes = 0;
    for (std::size_t p = r.out.find("PASS "); p != std::string::npos; p = r.out.find("PASS ", p + 1)) ++passes;
    EXPECT_EQ(passes, goldens) << r.out; // one summary line per image, each a pass
}

INSTANTIATE_TEST_SUITE_P(EveryEventKind, ReplayGolden,
                         ::testing::Values("lights", "material", "attenuation", "presets_undo", "shading_views", "models",
                                           "materials_v2", "mtl_round_trip", "light_kinds"));

TEST_F(Replay, AChangedRenderIsAMismatchWithADiffImage) {
    TempDir out, goldens;
    const std::filesystem::path session = out / "s.json";
    writeText(session, R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"a"}]})");
    ASSERT_EQ(replay(session, goldens.path()).code, exit_code::kOk);
    writeText(session, R"({"format":"phong-session","version":1,"events":[
        {"op":"set","path":"material.kd","value":0.2},{"op":"snapshot","name":"a"}]})");
    const ReplayRun r = replay(session, out / "images", goldens.path());
    EXPECT_EQ(r.code, exit_code::kMismatch);
    EXPECT_NE(r.out.find("FAIL a: "), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(out / "images" / "a.diff.png"));
}

TEST_F(Replay, ASessionWithoutSnapshotsWritesFinal) {
    TempDir out;
    writeText(out / "s.json", R"({"format":"phong-session","version":1,"events":[{"op":"set","path":"shading","value":"gouraud"}]})");
    const ReplayRun r = replay(out / "s.json", out / "images");
    EXPECT_EQ(r.code, exit_code::kOk) << r.err;
    const Image image = readPng(out / "images" / "final.png");
    EXPECT_EQ(image.width, 128);
}

TEST_F(Replay, BadSessionsExitWith2AMessageAndNothingWritten) {
    TempDir dir;
    writeText(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeText(dir / "broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"not json at all", "not valid JSON"},
        {R"({"format":"phong-session","version":1,"events":[{"op":"set","path":"material.kd","value":"x"}]})", "expected a number"},
        {R"({"format":"phong-session","version":1,"events":[{"op":"set","path":"material.kd","value":0.5},{"op":"dance"}]})", "unknown op \"dance\""},
        {R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"ok"},{"op":"load_model","model":{"obj":"missing.obj"}}]})", "missing.obj"},
        {R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"ok"},{"op":"load_model","model":{"obj":"broken.obj"}}]})", "broken.obj:3: index 7 is out of range"},
        {R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"ok"},{"op":"remove_light","id":"nobody"}]})", "no light with id \"nobody\""},
        {R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"../../x"}]})", "not a safe snapshot name"},
        {R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"/etc/x"}]})", "not a safe snapshot name"},
    };
    for (const auto& [text, expected] : cases) {
        writeText(dir / "bad.json", text);
        const ReplayRun r = replay(dir / "bad.json", dir / "out");
        EXPECT_EQ(r.code, exit_code::kBadInput) << text;
        EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(expected), std::string::npos) << "expected '" << expected << "' in: " << r.err;
        EXPECT_EQ(filesIn(dir / "out"), 0u) << text;
    }
    const ReplayRun missing = replay(dir / "absent.json", dir / "out");
    EXPECT_EQ(missing.code, exit_code::kBadInput);
    EXPECT_NE(missing.err.find("absent.json: no such file"), std::string::npos);
}

TEST_F(Replay, TheSharedModelsReplayFramedInView) {
    if (!phong::test::haveSharedModels()) GTEST_SKIP() << phong::test::sharedModels() << " is not here";
    TempDir dir;
    std::string events;
    for (const char* model : {"cornell_box.obj", "teapot.obj", "teapot-normals.obj", "stanford-bunny.obj"}) {
        events += std::string(events.empty() ? "" : ",") + R"({"op":"load_model","model":{"obj":")" +
                  (phong::test::sharedModels() / model).string() + R"("}},{"op":"snapshot","name":")" + model + "\"}";
    }
    writeText(dir / "s.json", R"({"format":"phong-session","version":1,"events":[)" + events + "]}");
    const ReplayRun r = replay(dir / "s.json", dir / "out", std::nullopt, {160, 160});
    ASSERT_EQ(r.code, exit_code::kOk) << r.err;
    for (const char* model : {"cornell_box.obj", "teapot.obj", "teapot-normals.obj", "stanford-bunny.obj"}) {
        const Image image = readPng(dir / "out" / (std::string(model) + ".png"));
        // The model covers a fair part of the image and stays clear of its border.
        const std::uint8_t* background = image.pixel(0, 0);
        int covered = 0, minX = image.width, maxX = -1, minY = image.height, maxY = -1;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.pixel(x, y);
                if (std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) < 6) continue;
                ++covered;
                minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
            }
        EXPECT_GT(covered, image.width * image.height / 20) << model;
        EXPECT_GT(minX, 0) << model;
        EXPECT_GT(minY, 0) << model;
        EXPECT_LT(maxX, image.width - 1) << model;
        EXPECT_LT(maxY, image.height - 1) << model;
    }
}

// --lights-rig none: a model's own lights go too (a glTF lamp), and the ambient is 0, so without an
// environment the model is black and with one it is lit by the environment alone.
TEST_F(Replay, TheRigNoneLeavesOnlyTheEnvironment) {
    TempDir dir;
    writeText(dir / "lamp.gltf", R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "color": [1, 1, 1], "intensity": 50}]}},
        "scenes": [{"nodes": [0, 1]}], "scene": 0,
        "nodes": [{"mesh": 0}, {"translation": [0, 0, 3], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA"}]})");
    const auto modelPixels = [&](const std::optional<std::string>& rig, const std::optional<std::string>& environment) {
        StillOptions still;
        still.common.size = {48, 48};
        still.model = dir / "lamp.gltf";
        still.outFile = dir / "s.png";
        still.lightsRig = rig;
        still.display.environment = environment;
        std::ostringstream out, err;
        EXPECT_EQ(runStill(still, out, err), exit_code::kOk) << err.str();
        const auto image = readPng(still.outFile);
        const auto centre = static_cast<std::size_t>(3 * (24 * 48 + 24));
        return glm::ivec3(image.rgb[centre], image.rgb[centre + 1], image.rgb[centre + 2]);
    };
    EXPECT_NE(modelPixels(std::nullopt, std::nullopt), glm::ivec3(0)) << "the glTF's lamp lights it";
    EXPECT_EQ(modelPixels("none", "none"), glm::ivec3(0)) << "no lamp, no ambient, no environment";
    EXPECT_NE(modelPixels("none", "studio"), glm::ivec3(0)) << "the environment alone";
}

TEST_F(Replay, StillsAndTheBenchReportWhatTheyDid) {
    TempDir dir;
    StillOptions still;
    still.common.size = {64, 48};
    still.primitive = "torus";
    still.outFile = dir / "torus.png";
    std::ostringstream out, err;
    EXPECT_EQ(runStill(still, out, err), exit_code::kOk) << err.str();
    EXPECT_EQ(readPng(dir / "torus.png").height, 48);
    still.primitive = "teacup";
    EXPECT_EQ(runStill(still, out, err), exit_code::kBadInput);
    EXPECT_NE(err.str().find("\"teacup\" is not one of"), std::string::npos);

    writeText(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    BenchOptions bench;
    bench.common.size = {64, 64};
    bench.model = dir / "tri.obj";
    bench.lights = 8;
    bench.frames = 3;
    std::ostringstream json;
    ASSERT_EQ(runBench(bench, json, err), exit_code::kOk) << err.str();
    const nlohmann::json result = nlohmann::json::parse(json.str());
    for (const char* key : {"median_ms", "min_ms", "frames", "triangles", "lights", "width", "height"})
        EXPECT_TRUE(result.contains(key)) << key;
    EXPECT_EQ(result["triangles"], 1);
    EXPECT_EQ(result["lights"], 8);
    EXPECT_EQ(result["frames"], 3);
}

TEST_F(Replay, AGlErrorAfterTheFirstSnapshotIsExit3AndKeepsTheImagesWritten) {
    // A deferred lighting shader that samples unit 0 both as 2D (the G-buffer's normals) and as
    // 3D: it compiles, and every deferred draw raises GL_INVALID_OPERATION. The first snapshot is
    // Gouraud (forward, not this shader), the second Phong (deferred).
    TempDir shaders, out;
    for (const auto& entry : std::filesystem::directory_iterator(PHONG_SHADER_SOURCE_DIR))
        std::filesystem::copy_file(entry.path(), shaders / entry.path().filename().string());
    std::string deferred = phong::test::readText(shaders / "deferred.frag");
    deferred.replace(deferred.find("out vec4 fragColour;"), 20, "out vec4 fragColour;\nuniform sampler3D uClash;");
    deferred.replace(deferred.rfind('}'), 1, "    fragColour.a += texture(uClash, vec3(0.5)).a * 1e-6;\n}");
    writeText(shaders / "deferred.frag", deferred);
    writeText(out / "s.json", R"({"format":"phong-session","version":1,"scene":{"shading":"gouraud"},"events":[
      {"op":"snapshot","name":"first"},{"op":"set","path":"shading","value":"phong"},{"op":"snapshot","name":"second"}]})");
    ReplayOptions o;
    o.common.size = {32, 32};
    o.common.shaderDir = shaders.path();
    o.session = out / "s.json";
    o.outDir = out / "images";
    std::ostringstream stdoutText, stderrText;
    EXPECT_EQ(runReplay(o, stdoutText, stderrText), exit_code::kNoContext) << stderrText.str();
    EXPECT_NE(stderrText.str().find("cannot render event 3: GL error during drawing: GL_INVALID_OPERATION"), std::string::npos)
        << stderrText.str();
    EXPECT_TRUE(std::filesystem::exists(out / "images" / "first.png"));
    EXPECT_FALSE(std::filesystem::exists(out / "images" / "second.png"));
    EXPECT_NE(stdoutText.str().find("wrote"), std::string::npos) << "the images written are listed";
}

TEST_F(Replay, TheCreaseAngleShowsInTheRenderedNormals) {
    // The box without normals, straight on, normals view: at the default 60 degrees its front face
    // is flat (one colour), at 180 every edge is smoothed and the face is a gradient.
    TempDir out;
    const std::string box = (phong::test::fixtures() / "obj" / "cube_no_normals.obj").string();
    writeText(out / "s.json", R"({"format":"phong-session","version":1,"scene":{"view":"normals",
      "camera":{"eye":[0,0,3.2],"target":[0,0,0]},"model":{"obj":")" + box + R"(","crease_deg":60}},"events":[
      {"op":"snapshot","name":"hard"},
      {"op":"set","path":"model.crease_deg","value":180},{"op":"snapshot","name":"smooth"}]})");
    const ReplayRun r = replay(out / "s.json", out / "images", std::nullopt, {64, 64});
    ASSERT_EQ(r.code, exit_code::kOk) << r.err;
    const auto spread = [&](const char* name) { // channel range over the middle of the front face
        const Image image = readPng(out / "images" / (std::string(name) + ".png"));
        int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
        for (int y = 24; y < 40; ++y)
            for (int x = 24; x < 40; ++x)
                for (int c = 0; c < 3; ++c)
                    lo[c] = std::min<int>(lo[c], image.pixel(x, y)[c]), hi[c] = std::max<int>(hi[c], image.pixel(x, y)[c]);
        return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    };
    EXPECT_LE(spread("hard"), 1);
    EXPECT_GT(spread("smooth"), 20);
}


TEST_F(Replay, AStillOfAModelDrawsEachPartInItsMtlMaterialAndPresetsReplaceOneOrAll) {
    TempDir dir;
    StillOptions still;
    still.common.size = {160, 100};
    still.model = kTests / "fixtures" / "obj" / "three_materials.obj";
    still.camera = "front";
    // Linear and clipped: sRGB lifts each cube's weaker channels, and the blue cube's side,
    // seen in the middle third, then outweighs the green one's green.
    still.display.toneMap = "none";
    still.display.output = "linear";
    std::ostringstream out, err;
    // The share of red, green and blue in the left, middle and right thirds of the image.
    const auto dominant = [&](const std::filesystem::path& png) {
        const Image image = readPng(png);
        std::string channels;
        for (int third = 0; third < 3; ++third) {
            double sum[3] = {0, 0, 0};
            const std::uint8_t* background = image.pixel(0, 0);
            for (int y = 0; y < image.height / 2; ++y) // above the floor
                for (int x = third * image.width / 3; x < (third + 1) * image.width / 3; ++x) {
                    const std::uint8_t* p = image.pixel(x, y);
                    if (std::equal(p, p + 3, background)) continue;
                    for (int c = 0; c < 3; ++c) sum[c] += p[c];
                }
            channels += "rgb"[std::max_element(sum, sum + 3) - sum];
        }
        return channels;
    };
    still.outFile = dir / "mtl.png";
    ASSERT_EQ(runStill(still, out, err), exit_code::kOk) << err.str();
    EXPECT_EQ(dominant(still.outFile), "rgb");
    // ID=FILE replaces one material: the right cube takes the gold preset (red over blue).
    still.presets = {"blue_paint=" + (kTests / "sessions" / "gold.json").string()};
    still.outFile = dir / "one.png";
    ASSERT_EQ(runStill(still, out, err), exit_code::kOk) << err.str();
    EXPECT_EQ(dominant(still.outFile), "rgr");
    // FILE alone gives every part that material.
    still.presets = {(kTests / "sessions" / "gold.json").string()};
    still.outFile = dir / "all.png";
    ASSERT_EQ(runStill(still, out, err), exit_code::kOk) << err.str();
    EXPECT_EQ(dominant(still.outFile), "rrr");
    // An id the scene lacks is bad input that names the ids it has.
    still.presets = {"nope=" + (kTests / "sessions" / "gold.json").string()};
    EXPECT_EQ(runStill(still, out, err), exit_code::kBadInput);
    EXPECT_NE(err.str().find("the scene has no material \"nope\" (it has blue_paint, concrete, default, green_paint, red_paint)"),
              std::string::npos)
        << err.str();
}

// The four textured models of ../shared, each opened fresh as the window opens it, against the
// goldens in tests/goldens/textured (made with PHONG_WRITE_TEXTURED_GOLDENS=1 and looked at: the
// cow's face and patches, the teapot's checker without smeared seams, the boxes' maps and the
// alpha box's cut-out).
TEST_F(Replay, TheSharedTexturedModelsMatchTheirGoldens) {
    if (!phong::test::haveSharedModels()) GTEST_SKIP() << phong::test::sharedModels() << " is not here";
    struct Model {
        const char *name, *file, *eye; // seen close up, from where the lights show the maps
    };
    const Model models[] = {
        {"cow", "textured/pytorch3d-cow/cow.obj", "[1.2, 0.4, -1.2]"},
        {"teapot", "textured/ogldev-mcguire-teapot/teapot.obj", "[1.0, 0.9, 1.3]"},
        {"box-texture-options", "textured/obj2gltf-box-texture-options/box-texture-options.obj", "[1.3, 1.0, 1.6]"},
        {"box-complex-material-alpha", "textured/obj2gltf-box-complex-material-alpha/box-complex-material-alpha.obj",
         "[1.3, 1.0, 1.6]"}};
    TempDir dir;
    std::string events;
    for (const Model& m : models)
        events += std::string(events.empty() ? "" : ",") + R"({"op":"load_model","fresh":true,"model":{"obj":")" +
                  (phong::test::sharedModels() / m.file).string() + R"("}},{"op":"set","path":"camera.eye","value":)" + m.eye +
                  R"(},{"op":"snapshot","name":")" + m.name + "\"}";
    writeText(dir / "s.json", R"({"format":"phong-session","version":3,"events":[)" + events + "]}");
    const std::filesystem::path goldens = kTests / "goldens" / "textured";
    if (std::getenv("PHONG_WRITE_TEXTURED_GOLDENS")) {
        ASSERT_EQ(replay(dir / "s.json", goldens, std::nullopt, {192, 192}).code, exit_code::kOk);
        GTEST_SKIP() << "wrote " << goldens;
    }
    const ReplayRun r = replay(dir / "s.json", dir / "out", goldens, {192, 192});
    EXPECT_EQ(r.code, exit_code::kOk) << r.out << r.err;
    for (const Model& m : models) EXPECT_NE(r.out.find(std::string("PASS ") + m.name), std::string::npos) << r.out;
}

// A session names a map by a path relative to itself; replayed, the map is drawn; a `set` to null
// removes it again. The image is made at test time.
TEST_F(Replay, ASessionSetsAMapRelativeToItselfAndNullRemovesIt) {
    TempDir dir;
    Image halves(2, 1); // left texel red, right texel blue
    halves.pixel(0, 0)[0] = 255;
    halves.pixel(1, 0)[2] = 255;
    std::filesystem::create_directories(dir / "textures");
    writePng(dir / "textures" / "halves.png", halves);
    writeText(dir / "s.json", R"({"format":"phong-session","version":3,"scene":{"model":{"primitive":"plane"},
        "camera":{"eye":[0,0,2.2]},"materials":{"default":{"Od":[1,1,1],"kd":1,"ks":0,"ka":0}}},
        "events":[{"op":"set","path":"materials.default.map_Kd","value":{"file":"textures/halves.png","clamp":true}},
                  {"op":"snapshot","name":"mapped"},
                  {"op":"set","path":"materials.default.map_Kd","value":null},
                  {"op":"snapshot","name":"plain"}]})");
    const ReplayRun r = replay(dir / "s.json", dir / "out", std::nullopt, {64, 64});
    ASSERT_EQ(r.code, exit_code::kOk) << r.err;
    const Image mapped = readPng(dir / "out" / "mapped.png"), plain = readPng(dir / "out" / "plain.png");
    const std::uint8_t* left = mapped.pixel(20, 32);
    const std::uint8_t* right = mapped.pixel(44, 32);
    EXPECT_GT(left[0], 3 * left[2]) << "the left half is red";
    EXPECT_GT(right[2], 3 * right[0]) << "the right half is blue";
    const std::uint8_t* plainLeft = plain.pixel(20, 32);
    EXPECT_LT(plainLeft[0], 2 * plainLeft[2]) << "without the map the left half is not red";
}
