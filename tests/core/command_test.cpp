// Commands, history and the document: apply, undo, redo, merge, JSON, recording.
#include "phong/core/document.h"
#include "phong/core/preset.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

#include <gtest/gtest.h>

using namespace phong;

namespace {

std::unique_ptr<Command> set(const std::string& path, Json value) {
    return std::make_unique<SetPropertyCommand>(path, std::move(value));
}

// Round-trips a command through its session event.
std::unique_ptr<Command> throughJson(const Command& c) {
    const JsonContext context;
    return commandFromJson(c.toJson({}), Place(context, "event"));
}

} // namespace

TEST(SetProperty, AppliesAndUndoesEachKindOfPath) {
    const Scene original = defaultScene();
    const std::vector<std::pair<std::string, Json>> edits = {
        {"materials.default.kd", 0.3},
        {"materials.default.Od", Json::array({0.1, 0.2, 0.3})},
        {"materials.default.n", 100},
        {"materials.default", presetToJson(builtinMaterials()[0])},
        {"ambient", Json::array({0.5, 0.5, 0.5})},
        {"attenuation.mode", "distance"},
        {"attenuation.Fatt", 0.4},
        {"attenuation.c0", 1.0},
        {"lights.key.position", Json::array({1, 2, 3})},
        {"lights.key.enabled", false},
        {"lights.fill.ld", Json::array({0.1, 0.1, 0.1})},
        {"shading", "gouraud"},
        {"view", "specular"},
        {"output", "srgb"},
        {"background", Json::array({1, 1, 1})},
        {"transform.rotate_deg", Json::array({0, 45, 0})},
        {"camera.fov_y_deg", 30},
        {"model", Json{{"primitive", "torus"}}},
    };
    for (const auto& [path, value] : edits) {
        Scene scene = original;
        auto command = set(path, value);
        command->apply(scene);
        EXPECT_NE(scene, original) << path;
        command->undo(scene);
        EXPECT_EQ(scene, original) << path;
        // The same edit read back from its session event does the same.
        auto again = throughJson(*command);
        again->apply(scene);
        auto direct = original;
        set(path, value)->apply(direct);
        EXPECT_EQ(scene, direct) << path;
    }
}

TEST(SetProperty, RefusesBadPathsAndValuesAndLeavesTheSceneAsItWas) {
    const Scene original = defaultScene();
    for (const auto& [path, value] : std::vector<std::pair<std::string, Json>>{
             {"materials.default.glossiness", 1},
             {"materials.default.kd", "high"},
             {"materials.default.Od", Json::array({1, 2})},
             {"lights.nobody.position", Json::array({0, 0, 0})},
             {"lights.key.id", "other"},
             {"lights.key.color", 1},
             {"shading", "toon"},
             {"nothing", 1},
             {"camera.near", -1},
         }) {
        Scene scene = original;
        EXPECT_THROW(set(path, value)->apply(scene), InputError) << path;
        EXPECT_EQ(scene, original) << path;
    }
}

TEST(SetProperty, MergesADragIntoOneStep) {
    Document doc;
    const float before = doc.scene().material().kd;
    for (double v : {0.5, 0.55, 0.6, 0.65}) doc.execute(set("materials.default.kd", v), EditMode::Continue);
    doc.endEdit();
    EXPECT_EQ(doc.history().size(), 1u);
    EXPECT_FLOAT_EQ(doc.scene().material().kd, 0.65f);
    doc.undo();
    EXPECT_FLOAT_EQ(doc.scene().material().kd, before);
    doc.redo();
    EXPECT_FLOAT_EQ(doc.scene().material().kd, 0.65f);
    // After the drag ends, the next drag is a step of its own; so is another path.
    doc.execute(set("materials.default.kd", 0.1), EditMode::Continue);
    doc.execute(set("materials.default.ks", 0.1), EditMode::Continue);
    EXPECT_EQ(doc.history().size(), 3u);
}

TEST(Lights, AddAndRemoveUndoToTheSameOrder) {
    Scene scene = defaultScene();
    const Scene original = scene;
    AddLightCommand add(Light{"rim", {0, 5, 0}});
    add.apply(scene);
    ASSERT_NE(scene.findLight("rim"), nullptr);
    EXPECT_THROW(AddLightCommand(Light{"rim"}).apply(scene), InputError); // ids are unique
    add.undo(scene);
    EXPECT_EQ(scene, original);

    RemoveLightCommand remove("key");
    remove.apply(scene);
    EXPECT_EQ(scene.findLight("key"), nullptr);
    remove.undo(scene);
    EXPECT_EQ(scene, original); // back at index 0, not at the end
    EXPECT_THROW(RemoveLightCommand("nobody").apply(scene), InputError);
    EXPECT_EQ(scene, original);

    auto addAgain = throughJson(add);
    addAgain->apply(scene);
    EXPECT_NE(scene.findLight("rim"), nullptr);
    auto removeAgain = throughJson(RemoveLightCommand("rim"));
    removeAgain->apply(scene);
    EXPECT_EQ(scene, original);
}

TEST(Lights, TheMaximumIsEnforcedWithAClearMessage) {
    Scene scene;
    scene.lights.clear();
    for (int i = 0; i < kMaxLights; ++i) AddLightCommand(Light{"l" + std::to_string(i)}).apply(scene);
    try {
        AddLightCommand(Light{"one-too-many"}).apply(scene);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("maximum of 64"), std::string::npos);
    }
    EXPECT_EQ(scene.lights.size(), static_cast<std::size_t>(kMaxLights));
}

TEST(LoadPresetAndModel, ApplyUndoAndRoundTrip) {
    Scene scene = defaultScene();
    const Scene original = scene;
    LoadPresetCommand preset("default", builtinMaterials()[4]);
    preset.apply(scene);
    EXPECT_EQ(scene.material(), builtinMaterials()[4]);
    preset.undo(scene);
    EXPECT_EQ(scene, original);
    auto presetAgain = throughJson(preset);
    presetAgain->apply(scene);
    EXPECT_EQ(scene.material(), builtinMaterials()[4]);

    scene = original;
    LoadModelCommand model(ModelSource{Primitive::Cube, {}});
    model.apply(scene);
    EXPECT_EQ(scene.model.primitive, Primitive::Cube);
    model.undo(scene);
    EXPECT_EQ(scene, original);
    throughJson(model)->apply(scene);
    EXPECT_EQ(scene.model.primitive, Primitive::Cube);
}

TEST(History, ANewEditDropsTheRedoBranch) {
    Document doc;
    doc.execute(set("materials.default.kd", 0.1));
    doc.execute(set("materials.default.kd", 0.2));
    doc.undo();
    EXPECT_TRUE(doc.history().canRedo());
    doc.execute(set("materials.default.ks", 0.3));
    EXPECT_FALSE(doc.history().canRedo());
    EXPECT_EQ(doc.history().size(), 2u);
    EXPECT_FLOAT_EQ(doc.scene().material().kd, 0.1f);
    EXPECT_EQ(doc.history().at(1).label(), "ks 0.3 (default)");
    EXPECT_FALSE(Document().undo());
    EXPECT_FALSE(Document().redo());
}

TEST(History, AFailedEditIsNotRecordedAndChangesNothing) {
    Document doc;
    const Scene before = doc.scene();
    EXPECT_THROW(doc.execute(set("lights.ghost.enabled", false)), InputError);
    EXPECT_EQ(doc.scene(), before);
    EXPECT_EQ(doc.history().size(), 0u);
}

TEST(Document, RecordsEditsDragsUndoRedoAndSnapshotsAsSessionEvents) {
    double now = 100.0;
    Document doc(defaultScene(), [&] { return now; });
    doc.startRecording();
    now = 101.0;
    for (double v : {0.2, 0.3, 0.4}) doc.execute(set("materials.default.kd", v), EditMode::Continue);
    doc.endEdit();
    now = 102.5;
    doc.execute(std::make_unique<AddLightCommand>(Light{"rim"}));
    doc.undo();
    doc.redo();
    doc.addSnapshot("after-rim");
    EXPECT_THROW(doc.addSnapshot("after-rim"), InputError);
    EXPECT_THROW(doc.addSnapshot("../../escape"), InputError);
    doc.stopRecording();
    const Json j = sessionToJson(doc.recording(), {});
    ASSERT_EQ(j["events"].size(), 5u);
    EXPECT_EQ(j["events"][0]["op"], "set");
    EXPECT_EQ(j["events"][0]["value"], 0.4); // the drag is one event with its last value
    EXPECT_DOUBLE_EQ(j["events"][0]["t"].get<double>(), 1.0);
    EXPECT_EQ(j["events"][1]["op"], "add_light");
    EXPECT_DOUBLE_EQ(j["events"][1]["t"].get<double>(), 2.5);
    EXPECT_EQ(j["events"][2]["op"], "undo");
    EXPECT_EQ(j["events"][3]["op"], "redo");
    EXPECT_EQ(j["events"][4]["op"], "snapshot");
    EXPECT_EQ(j["events"][4]["name"], "after-rim");
    EXPECT_EQ(doc.recording().scene, defaultScene()); // the scene as recording began
}

TEST(Document, UndoingPastTheRecordingsStartIsRecordedAsTheEditsThatReplayIt) {
    Document doc;
    doc.execute(set("materials.default.kd", 0.1));   // before the recording
    doc.startRecording();
    doc.execute(set("materials.default.ks", 0.2));
    doc.undo();                              // a recorded step: recorded as "undo"
    doc.undo();                              // the step before the recording: recorded as a set
    doc.redo();                              // likewise, as a set
    doc.execute(set("shading", "gouraud"));
    doc.stopRecording();
    const Json events = sessionToJson(doc.recording(), {})["events"];
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(events[1]["op"], "undo");
    EXPECT_EQ(events[2]["op"], "set");
    EXPECT_EQ(events[2]["path"], "materials");
    EXPECT_EQ(events[3]["path"], "materials");
    // Replayed from the recording's scene, it reaches the live scene.
    Document replay(doc.recording().scene);
    SessionPlayer player(std::make_shared<const Session>(doc.recording()));
    player.rewind(replay);
    while (!player.done()) player.step(replay);
    EXPECT_EQ(replay.scene(), doc.scene());
}
