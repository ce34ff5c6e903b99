// Light rigs (light_rig.h): the built-in rigs, phong-lights files read and written, bad files
// refused with the file and the problem, and applying a rig as one undo step and one event.
#include "support/test_paths.h"

#include "phong/core/document.h"
#include "phong/core/light_rig.h"
#include "phong/core/scene_json.h"

#include <gtest/gtest.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

TEST(LightRigs, TheBuiltInRigsAreDistinctValidAndNamedInOrder) {
    EXPECT_EQ(builtinLightRigNames(), "default, three-point, studio, sun-and-sky, headlight, none");
    const auto& rigs = builtinLightRigs();
    for (std::size_t i = 0; i < rigs.size(); ++i) {
        EXPECT_EQ(rigs[i].lights.empty(), rigs[i].name == "none") << rigs[i].name;
        for (const Light& l : rigs[i].lights) EXPECT_TRUE(isValidLightId(l.id)) << rigs[i].name;
        for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(rigs[i] == rigs[j]) << rigs[i].name << " and " << rigs[j].name;
    }
    EXPECT_EQ(findBuiltinLightRig("default")->lights, starterScene().lights) << "the editor's new scene";
    EXPECT_EQ(findBuiltinLightRig("sun-and-sky")->lights[0].kind, LightKind::Directional);
    EXPECT_TRUE(findBuiltinLightRig("headlight")->lights[0].headlight);
    EXPECT_EQ(findBuiltinLightRig("none")->ambient, glm::vec3(0.0f)) << "the environment alone";
    EXPECT_EQ(findBuiltinLightRig("nowhere"), nullptr);
}

TEST(LightRigs, AFileRoundTripsAndABadOneNamesTheFileAndTheProblem) {
    TempDir dir;
    LightRig rig = *findBuiltinLightRig("studio");
    rig.name = "my studio";
    rig.ambient = {0.1f, 0.2f, 0.3f};
    saveLightRig(dir / "studio.json", rig);
    EXPECT_EQ(loadLightRig(dir / "studio.json"), rig);
    EXPECT_EQ(lightRigFromOption((dir / "studio.json").string()), rig) << "a path is a file";
    EXPECT_EQ(lightRigFromOption("three-point"), *findBuiltinLightRig("three-point")) << "a name is a built-in rig";
    const auto refused = [&](const std::string& text, const std::string& problem) {
        writeText(dir / "bad.json", text);
        try {
            loadLightRig(dir / "bad.json");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
            EXPECT_NE(what.find(problem), std::string::npos) << what;
        }
    };
    refused(R"({"format": "phong-session", "version": 1, "lights": []})", "phong-lights");
    refused(R"({"format": "phong-lights", "version": 9, "lights": []})", "newer");
    refused(R"({"format": "phong-lights", "version": 1})", "needs \"lights\"");
    refused(R"({"format": "phong-lights", "version": 1, "lights": [{"id": "a"}, {"id": "a"}]})", "\"a\"");
    refused(R"({"format": "phong-lights", "version": 1, "ambient": [-1, 0, 0], "lights": []})", "negative");
    refused("{ not json", "bad.json");
    EXPECT_THROW(lightRigFromOption("no-such-rig"), InputError);
}

TEST(LightRigs, ApplyingARigIsOneUndoStepAndOneRecordedEvent) {
    Document doc(starterScene());
    const Scene before = doc.scene();
    const LightRig& sun = *findBuiltinLightRig("sun-and-sky");
    doc.execute(makeApplyLightRig(sun));
    EXPECT_EQ(doc.scene().lights, sun.lights);
    EXPECT_EQ(doc.scene().ambient, sun.ambient);
    EXPECT_EQ(doc.scene().materials, before.materials) << "a rig changes the lights only";
    // Recorded as one event that replays to the same scene.
    const Json event = makeApplyLightRig(sun)->toJson({});
    EXPECT_EQ(event["op"], "group");
    Scene replayed = before;
    commandFromJson(event, Place(JsonContext{"session.json", {}, nullptr}, "/events/0"))->apply(replayed);
    EXPECT_EQ(replayed, doc.scene());
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene(), before);
}
