// The display transform (phong/core/display.h): each tone curve against its published formula,
// worked out by hand (or in double precision outside the program) at a few points, the exposure,
// the inverse the fit reads references with, and what files before version 4 mean.
#include "phong/core/display.h"

#include "phong/core/reference.h"
#include "phong/core/scene_json.h"

#include <gtest/gtest.h>

namespace phong {
namespace {

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << ", channel " << c;
}

TEST(ToneMap, NoneClampsAsTheSeedsEquationDoes) {
    expectNear(applyToneMap(ToneMap::None, {0.25f, 1.5f, -0.2f}), {0.25f, 1.0f, 0.0f}, 0.0f, "none");
}

TEST(ToneMap, PbrNeutralMatchesKhronossFormula) {
    // Grey 0.5: offset 0.04, below the compression start. Grey 0.05: offset 0.05 - 6.25 0.05^2.
    expectNear(applyToneMap(ToneMap::Neutral, glm::vec3(0.5f)), glm::vec3(0.46f), 1e-6f, "0.5 grey");
    expectNear(applyToneMap(ToneMap::Neutral, glm::vec3(0.05f)), glm::vec3(0.015625f), 1e-6f, "0.05 grey");
    // White: 0.96 after the offset, compressed to 1 - 0.24^2 / (0.96 + 0.24 - 0.76).
    expectNear(applyToneMap(ToneMap::Neutral, glm::vec3(1.0f)), glm::vec3(1.0f - 0.0576f / 0.44f), 1e-6f, "white");
    expectNear(applyToneMap(ToneMap::Neutral, glm::vec3(2.0f)), glm::vec3(0.96f), 1e-6f, "2 grey");
    // A saturated red over the start: its peak compressed, then desaturated toward it by g.
    const glm::vec3 red(3.0f, 0.5f, 0.1f);
    const float offset = 0.04f, peak = 3.0f - offset; // its least channel, 0.1, is past 0.08
    const float newPeak = 1.0f - 0.0576f / (peak + 0.24f - 0.76f);
    const float g = 1.0f - 1.0f / (0.15f * (peak - newPeak) + 1.0f);
    const glm::vec3 expected = (red - offset) * (newPeak / peak) * (1.0f - g) + glm::vec3(newPeak) * g;
    expectNear(applyToneMap(ToneMap::Neutral, red), expected, 1e-6f, "red");
}

TEST(ToneMap, AcesIsNarkowiczsFitWithoutThePreScale) {
    expectNear(applyToneMap(ToneMap::Aces, glm::vec3(1.0f)), glm::vec3(2.54f / 3.16f), 1e-6f, "1");
    expectNear(applyToneMap(ToneMap::Aces, glm::vec3(0.18f)), glm::vec3(0.086724f / 0.324932f), 1e-6f, "0.18");
    expectNear(applyToneMap(ToneMap::Aces, glm::vec3(100.0f)), glm::vec3(1.0f), 0.0f, "clamped at 1");
}

TEST(ToneMap, AgxMatchesWrenschsMinimalFit) {
    // In double precision from the published matrices and polynomial (the docs' formula).
    expectNear(applyToneMap(ToneMap::Agx, glm::vec3(0.18f)), {0.214467f, 0.214533f, 0.214537f}, 2e-5f, "0.18 grey");
    expectNear(applyToneMap(ToneMap::Agx, glm::vec3(1.0f)), {0.589977f, 0.590207f, 0.590221f}, 2e-5f, "white");
    expectNear(applyToneMap(ToneMap::Agx, {4.0f, 0.5f, 0.1f}), {0.949165f, 0.476594f, 0.275492f}, 2e-5f, "orange");
}

TEST(Display, ExposureScalesTheLightBeforeTheCurveAndTheEncodingAfter) {
    Scene scene;
    scene.toneMap = ToneMap::Aces;
    scene.output = OutputEncoding::Srgb;
    scene.exposure = 1.5f;
    const glm::vec3 light(0.3f, 0.6f, 0.05f);
    expectNear(displayLight(scene, light), encodeOutput(OutputEncoding::Srgb, applyToneMap(ToneMap::Aces, light * 2.828427f)),
               1e-6f, "+1.5 EV");
    EXPECT_FLOAT_EQ(exposureScale(-2.0f), 0.25f);
}

TEST(Display, TheInverseReadsEveryShownValueBackAsTheLightThatShowsIt) {
    for (const ToneMap toneMap : {ToneMap::None, ToneMap::Neutral, ToneMap::Aces, ToneMap::Agx})
        for (const OutputEncoding output : {OutputEncoding::Linear, OutputEncoding::Srgb})
            for (const float exposure : {0.0f, -1.0f, 2.0f}) {
                Scene scene;
                scene.toneMap = toneMap;
                scene.output = output;
                scene.exposure = exposure;
                // Dark, mid and past each curve's knee (Neutral compresses above 0.76, AgX and ACES roll off).
                for (const glm::vec3 light : {glm::vec3(0.01f, 0.2f, 0.05f), glm::vec3(0.3f, 0.12f, 0.2f), glm::vec3(0.2f, 0.2f, 0.2f),
                                              glm::vec3(1.5f, 0.4f, 0.1f), glm::vec3(3.0f, 2.5f, 2.0f), glm::vec3(0.9f, 0.9f, 0.02f)}) {
                    const glm::vec3 shown = displayLight(scene, light);
                    const glm::vec3 back = displayLight(scene, inverseDisplayLight(scene, shown));
                    expectNear(back, shown, 2e-4f, (std::string(toString(toneMap)) + " " + std::string(toString(output))).c_str());
                }
            }
}

TEST(Display, FilesBeforeVersionFourMeanNoExposureAndNoToneMap) {
    // A scene without the keys (every file before version 4) reads as the image it always made.
    Scene written = defaultScene();
    written.toneMap = ToneMap::Agx;
    written.exposure = 1.0f;
    const Json scene = toJson(written, {});
    Json old = scene;
    old.erase("exposure");
    old.erase("tone_map");
    const JsonContext context{"old.json", {}, nullptr, 3};
    const Scene read = sceneFromJson(old, Place(context, ""));
    EXPECT_EQ(read.toneMap, ToneMap::None);
    EXPECT_EQ(read.exposure, 0.0f);
    EXPECT_TRUE(scene.contains("tone_map")) << "a file written now says what it means";
    const Scene again = sceneFromJson(scene, Place(context, ""));
    EXPECT_EQ(again.toneMap, ToneMap::Agx);
    EXPECT_EQ(again.exposure, 1.0f);
}

} // namespace
} // namespace phong
