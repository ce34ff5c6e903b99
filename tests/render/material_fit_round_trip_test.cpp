// --fit end to end: a material rendered with --render, fitted back from that image starting from
// the default material, and rendered again must match the reference (RMSE at most 1/255) with n
// within 5 %, for dull, glossy, metal-like and coloured-highlight materials, n from 2 to 1000,
// Phong and Blinn-Phong, linear and sRGB output. And bad input is exit 2 with a message.
#include "exit_codes.h"
#include "gl_test.h"
#include "headless.h"
#include "support/test_paths.h"

#include "phong/core/preset.h"
#include "image.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

constexpr int kSize = 160;

class FitRoundTrip : public phong::test::GlTest {
protected:
    HeadlessCommon common() const {
        HeadlessCommon c;
        c.size = {kSize, kSize};
        c.quiet = true;
        return c;
    }
    Image render(const std::filesystem::path& session, const std::filesystem::path& preset, const std::string& name) {
        StillOptions o{common(), std::nullopt, "sphere", {preset.string()}, session, dir.path() / name};
        std::ostringstream out, err;
        EXPECT_EQ(runStill(o, out, err), exit_code::kOk) << err.str();
        return readPng(dir.path() / name);
    }
    int fit(const std::filesystem::path& reference, const std::filesystem::path& session, const std::filesystem::path& outFile,
            nlohmann::json& line, std::string& error, std::optional<std::filesystem::path> mask = std::nullopt,
            std::optional<std::filesystem::path> start = std::nullopt) {
        FitOptions o;
        o.common = common();
        o.reference = reference;
        o.mask = mask;
        o.scene.session = session;
        if (start) o.scene.presets = {start->string()};
        o.outFile = outFile;
        std::ostringstream out, err;
        const int code = runFit(o, out, err);
        error = err.str();
        if (code == exit_code::kOk) line = nlohmann::json::parse(out.str());
        return code;
    }
    TempDir dir;
};

double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::pow(double(a.rgb[i]) - double(b.rgb[i]), 2.0);
    return std::sqrt(sum / static_cast<double>(a.rgb.size()));
}

Material material(glm::vec3 Od, float kd, glm::vec3 Os, float ks, float n) {
    Material m;
    m.name = "Truth";
    m.Oa = Od, m.Od = Od, m.kd = kd, m.Os = Os, m.ks = ks, m.n = n;
    return m;
}

} // namespace

TEST_F(FitRoundTrip, FittedMaterialsRenderAsTheReferenceForVariedMaterialsModelsAndEncodings) {
    const Material materials[] = {
        material({0.6f, 0.55f, 0.5f}, 0.9f, {1, 1, 1}, 0.1f, 2.0f),          // dull
        material({0.1f, 0.3f, 0.8f}, 0.6f, {1, 1, 1}, 0.7f, 90.0f),          // glossy
        material({0.9f, 0.6f, 0.2f}, 0.25f, {1.0f, 0.75f, 0.3f}, 0.9f, 300.0f), // metal-like
        material({0.7f, 0.7f, 0.7f}, 0.5f, {0.2f, 1.0f, 0.3f}, 0.6f, 1000.0f), // a coloured, tight highlight
    };
    const std::pair<const char*, const char*> settings[] = {{"phong", "linear"}, {"blinn-phong", "srgb"}, {"phong", "srgb"}};
    for (const auto& [shading, output] : settings) {
        const std::filesystem::path session = dir.path() / "scene.json";
        writeText(session, std::string(R"({"format": "phong-session", "version": 2, "scene": {"shading": ")") + shading +
                               R"(", "output": ")" + output + R"("}, "events": []})");
        int index = 0;
        for (const Material& truth : materials) {
            const std::string what = std::string(shading) + "/" + output + " n=" + std::to_string(truth.n);
            const std::filesystem::path truthFile = dir.path() / ("truth" + std::to_string(index) + ".json");
            savePreset(truthFile, truth);
            const Image reference = render(session, truthFile, "reference.png");
            nlohmann::json line;
            std::string error;
            const std::filesystem::path fitted = dir.path() / ("fitted" + std::to_string(index++) + ".json");
            ASSERT_EQ(fit(dir.path() / "reference.png", session, fitted, line, error), exit_code::kOk) << error;
            for (const char* key : {"rmse", "p99_error", "n", "iterations", "ms"}) EXPECT_TRUE(line.contains(key)) << key;
            const Material back = loadPreset(fitted);
            EXPECT_NEAR(back.n, truth.n, truth.n * 0.05f) << what;
            EXPECT_NEAR(line["n"].get<double>(), back.n, 1e-3);
            EXPECT_LE(rmse(render(session, fitted, "back.png"), reference), 1.0) << what;
            EXPECT_LE(line["rmse"].get<double>(), 1.0) << what;
        }
    }
}

TEST_F(FitRoundTrip, ATexturedMaterialIsFittedWithItsMapsHeldFixed) {
    // The truth: colours and coefficients under map_Kd (a checker of colours), map_Ks and map_Ns
    // (greys), written as PNG files at test time. The fit starts from the default material with
    // the same maps (what a user has: the textures, not the scalars) and must find the rest.
    Image checker(8, 8), speckle(4, 4), gloss(2, 2);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = checker.pixel(x, y);
            p[0] = static_cast<std::uint8_t>((x + y) % 2 ? 230 : 90), p[1] = static_cast<std::uint8_t>(60 + 20 * x),
            p[2] = static_cast<std::uint8_t>(200 - 15 * y);
        }
    for (int i = 0; i < 16; ++i) speckle.pixel(i % 4, i / 4)[0] = speckle.pixel(i % 4, i / 4)[1] = speckle.pixel(i % 4, i / 4)[2] =
                                     static_cast<std::uint8_t>(120 + 8 * i);
    for (int i = 0; i < 4; ++i) gloss.pixel(i % 2, i / 2)[0] = gloss.pixel(i % 2, i / 2)[1] = gloss.pixel(i % 2, i / 2)[2] =
                                    static_cast<std::uint8_t>(150 + 30 * i);
    writePng(dir.path() / "checker.png", checker);
    writePng(dir.path() / "speckle.png", speckle);
    writePng(dir.path() / "gloss.png", gloss);
    const auto withMaps = [&](Material m) {
        for (const auto& [slot, file] : {std::pair{MapSlot::Diffuse, "checker.png"}, std::pair{MapSlot::Specular, "speckle.png"},
                                         std::pair{MapSlot::Shininess, "gloss.png"}}) {
            TextureMap map;
            map.path = (dir.path() / file).string();
            m.maps[slot] = map;
        }
        return m;
    };
    const std::filesystem::path session = dir.path() / "scene.json";
    writeText(session, R"({"format": "phong-session", "version": 2, "scene": {"output": "srgb"}, "events": []})");
    const Material truth = withMaps(material({0.8f, 0.7f, 0.9f}, 0.7f, {1.0f, 0.9f, 0.8f}, 0.6f, 60.0f));
    savePreset(dir.path() / "truth.json", truth);
    Material start = withMaps(Material{});
    start.name = "Start";
    savePreset(dir.path() / "start.json", start);
    const Image reference = render(session, dir.path() / "truth.json", "reference.png");
    nlohmann::json line;
    std::string error;
    ASSERT_EQ(fit(dir.path() / "reference.png", session, dir.path() / "fitted.json", line, error, std::nullopt, dir.path() / "start.json"),
              exit_code::kOk)
        << error;
    const Material back = loadPreset(dir.path() / "fitted.json");
    for (const MapSlot slot : {MapSlot::Diffuse, MapSlot::Specular, MapSlot::Shininess})
        EXPECT_TRUE(back.maps[slot].has_value()) << "the fitted preset keeps " << mapSlotInfo(slot).key;
    EXPECT_NEAR(back.n, truth.n, truth.n * 0.05f);
    EXPECT_NEAR(back.kd * back.Od.g, truth.kd * truth.Od.g, 0.02f);
    EXPECT_NEAR(back.ks * back.Os.r, truth.ks * truth.Os.r, 0.03f);
    EXPECT_LE(rmse(render(session, dir.path() / "fitted.json", "back.png"), reference), 1.0);
    EXPECT_LE(line["rmse"].get<double>(), 1.0);
}

TEST_F(FitRoundTrip, BadInputIsExit2WithAMessageNamingTheProblem) {
    const std::filesystem::path session = dir.path() / "scene.json";
    writeText(session, R"({"format": "phong-session", "version": 2, "events": []})");
    nlohmann::json line;
    std::string error;
    // Unreadable.
    writeText(dir.path() / "broken.png", "not a png");
    EXPECT_EQ(fit(dir.path() / "broken.png", session, dir.path() / "f.json", line, error), exit_code::kBadInput);
    EXPECT_NE(error.find("broken.png"), std::string::npos) << error;
    // Another size than --size.
    Image small(40, 30);
    writePng(dir.path() / "small.png", small);
    FitOptions o;
    o.common = common();
    o.reference = dir.path() / "small.png";
    o.scene.session = session;
    o.sizeGiven = ImageSize{kSize, kSize};
    o.outFile = dir.path() / "f.json";
    std::ostringstream out, err;
    EXPECT_EQ(runFit(o, out, err), exit_code::kBadInput);
    EXPECT_NE(err.str().find("the reference is 40x30, not the --size 160x160"), std::string::npos) << err.str();
    // No covered pixel: a black mask.
    const Image reference(kSize, kSize), black(kSize, kSize);
    writePng(dir.path() / "ref.png", reference);
    writePng(dir.path() / "mask.png", black);
    EXPECT_EQ(fit(dir.path() / "ref.png", session, dir.path() / "f.json", line, error, dir.path() / "mask.png"),
              exit_code::kBadInput);
    EXPECT_NE(error.find("inside the mask"), std::string::npos) << error;
    // A mask of another size.
    EXPECT_EQ(fit(dir.path() / "ref.png", session, dir.path() / "f.json", line, error, dir.path() / "small.png"),
              exit_code::kBadInput);
    EXPECT_NE(error.find("the mask is 40x30"), std::string::npos) << error;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "f.json"));
}

TEST_F(FitRoundTrip, AMaskLimitsThePixelsFitted) {
    const std::filesystem::path session = dir.path() / "scene.json";
    writeText(session, R"({"format": "phong-session", "version": 2, "events": []})");
    const std::filesystem::path truthFile = dir.path() / "truth.json";
    savePreset(truthFile, material({0.8f, 0.2f, 0.2f}, 0.7f, {1, 1, 1}, 0.5f, 40.0f));
    const Image reference = render(session, truthFile, "reference.png");
    // The left half only, and a reference whose right half is spoiled: the fit still finds the truth.
    Image spoiled = reference, mask(kSize, kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (x >= kSize / 2) std::fill_n(spoiled.pixel(x, y), 3, std::uint8_t{255});
            else std::fill_n(mask.pixel(x, y), 3, std::uint8_t{255});
        }
    writePng(dir.path() / "spoiled.png", spoiled);
    writePng(dir.path() / "mask.png", mask);
    nlohmann::json line, whole;
    std::string error;
    ASSERT_EQ(fit(dir.path() / "spoiled.png", session, dir.path() / "masked.json", line, error, dir.path() / "mask.png"),
              exit_code::kOk) << error;
    EXPECT_NEAR(loadPreset(dir.path() / "masked.json").n, 40.0f, 2.0f);
    EXPECT_LE(line["rmse"].get<double>(), 1.0);
    ASSERT_EQ(fit(dir.path() / "spoiled.png", session, dir.path() / "whole.json", whole, error), exit_code::kOk);
    EXPECT_GT(whole["rmse"].get<double>(), 5.0); // without the mask the spoiled half counts
}
