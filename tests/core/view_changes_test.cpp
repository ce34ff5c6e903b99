// Camera, debug-view and output edits are recorded but are not undo steps (as in Blender): in the
// editor and in version-2 sessions undo skips them; version-1 sessions keep their old meaning.
#include "phong/core/document.h"
#include "phong/core/property_path.h"
#include "phong/core/session.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

std::unique_ptr<Command> set(const std::string& path, Json value) {
    return std::make_unique<SetPropertyCommand>(path, std::move(value));
}

Document documentAtZero() { return Document(defaultScene(), [] { return 0.0; }); }

// The scene after each event of a session, replayed as the headless mode does.
std::vector<Scene> scenesAfterEachEvent(const Session& session) {
    Document doc(session.scene, [] { return 0.0; });
    SessionPlayer player(std::make_shared<const Session>(session));
    player.rewind(doc);
    std::vector<Scene> scenes;
    while (!player.done()) {
        player.step(doc);
        scenes.push_back(doc.scene());
    }
    return scenes;
}

// kd, then the camera, the debug view and the output, then `undos` undos, a snapshot and a redo.
std::string sessionText(int version, const std::string& materialPath, int undos) {
    std::string undoEvents;
    for (int i = 0; i < undos; ++i) undoEvents += R"({"op": "undo"},)";
    return R"({"format": "phong-session", "version": )" + std::to_string(version) + R"(,
  "scene": {"model": {"primitive": "sphere"}},
  "events": [
    {"op": "set", "path": ")" + materialPath + R"(", "value": 0.25},
    {"op": "set", "path": "camera.eye", "value": [0, 0, 9]},
    {"op": "set", "path": "view", "value": "normals"},
    {"op": "set", "path": "output", "value": "srgb"},
    )" + undoEvents + R"(
    {"op": "snapshot", "name": "after-undos"},
    {"op": "redo"}
  ]})";
}

} // namespace

TEST(ViewChanges, OnlyTheCameraTheDebugViewAndTheOutputAreViewPaths) {
    for (const char* path : {"camera", "camera.eye", "camera.fov_y_deg", "view", "output"})
        EXPECT_TRUE(isViewPath(path)) << path;
    for (const char* path : {"ambient", "background", "shading", "transform.scale", "materials.default.kd", "lights.key",
                             "model", "viewer", "outputs", "cameras.eye"})
        EXPECT_FALSE(isViewPath(path)) << path;
}

TEST(ViewChanges, AreNotUndoStepsAndUndoSkipsThem) {
    Document doc = documentAtZero();
    doc.execute(set("materials.default.kd", 0.25));
    doc.execute(set("camera.eye", Json::array({0, 0, 9})));
    doc.execute(set("view", "normals"));
    EXPECT_EQ(doc.history().size(), 1u);
    ASSERT_TRUE(doc.undo());
    EXPECT_FLOAT_EQ(doc.scene().material(kDefaultMaterialId).kd, defaultScene().material(kDefaultMaterialId).kd);
    EXPECT_EQ(doc.scene().camera.eye, glm::vec3(0, 0, 9)); // what the user looks at stays
    EXPECT_EQ(doc.scene().view, DebugView::Normals);
    EXPECT_FALSE(doc.undo());
}

TEST(ViewChanges, LeaveWhatCanBeRedone) {
    Document doc = documentAtZero();
    doc.execute(set("materials.default.kd", 0.25));
    ASSERT_TRUE(doc.undo());
    doc.execute(set("camera.eye", Json::array({0, 0, 9}))); // orbiting to look does not lose the redo
    ASSERT_TRUE(doc.redo());
    EXPECT_FLOAT_EQ(doc.scene().material(kDefaultMaterialId).kd, 0.25f);
}

TEST(ViewChanges, ACameraDragIsOneRecordedEventAndClosesAnOpenSliderDrag) {
    Document doc = documentAtZero();
    doc.startRecording();
    doc.execute(set("materials.default.kd", 0.3), EditMode::Continue);
    for (float z : {7.0f, 8.0f, 9.0f}) doc.execute(set("camera.eye", Json::array({0, 0, z})), EditMode::Continue);
    doc.execute(set("materials.default.kd", 0.4), EditMode::Continue); // a new slider drag, not the old one
    doc.endEdit();
    for (float z : {5.0f, 4.0f}) doc.execute(set("camera.eye", Json::array({0, 0, z})), EditMode::Continue);
    doc.endEdit();
    doc.execute(set("camera.eye", Json::array({0, 0, 3})), EditMode::Continue); // the next drag: its own event
    const std::vector<SessionEvent>& events = doc.recording().events;
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(events[1].command->toJson({})["value"], Json::array({0, 0, 9}));
    EXPECT_EQ(events[3].command->toJson({})["value"], Json::array({0, 0, 4}));
    EXPECT_EQ(doc.history().size(), 2u);
}

TEST(ViewChanges, AreStepsInADocumentThatKeepsVersionOneMeaning) {
    Document doc(defaultScene(), [] { return 0.0; }, ViewChanges::AreUndoSteps);
    doc.execute(set("materials.default.kd", 0.25));
    doc.execute(set("view", "normals"));
    EXPECT_EQ(doc.history().size(), 2u);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.scene().view, defaultScene().view);
}

TEST(ViewChanges, AVersionTwoSessionsUndoSkipsThem) {
    TempDir dir;
    writeText(dir / "v2.json", sessionText(2, "materials.default.kd", 1));
    const std::vector<Scene> scenes = scenesAfterEachEvent(loadSession(dir / "v2.json"));
    ASSERT_EQ(scenes.size(), 7u);
    const Scene& afterUndo = scenes[4]; // kd back; the camera, view and output as the user left them
    EXPECT_FLOAT_EQ(afterUndo.material(kDefaultMaterialId).kd, defaultScene().material(kDefaultMaterialId).kd);
    EXPECT_EQ(afterUndo.camera.eye, glm::vec3(0, 0, 9));
    EXPECT_EQ(afterUndo.view, DebugView::Normals);
    EXPECT_EQ(afterUndo.output, OutputEncoding::Srgb);
    EXPECT_FLOAT_EQ(scenes[6].material(kDefaultMaterialId).kd, 0.25f); // the redo

    // A second undo has nothing left to take back.
    writeText(dir / "two_undos.json", sessionText(2, "materials.default.kd", 2));
    try {
        loadSession(dir / "two_undos.json");
        ADD_FAILURE() << "a second undo was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("events[5]: undo with nothing to undo"), std::string::npos) << e.what();
    }
}

TEST(ViewChanges, AVersionOneSessionKeepsItsMeaning) {
    // In version 1 the two undos took the output and the view back, not kd.
    TempDir dir;
    writeText(dir / "v1.json", sessionText(1, "material.kd", 2));
    const Session session = loadSession(dir / "v1.json");
    const std::vector<Scene> scenes = scenesAfterEachEvent(session);
    ASSERT_EQ(scenes.size(), 8u);
    const Scene& afterUndos = scenes[5];
    EXPECT_EQ(afterUndos.output, defaultScene().output);
    EXPECT_EQ(afterUndos.view, defaultScene().view);
    EXPECT_EQ(afterUndos.camera.eye, glm::vec3(0, 0, 9));
    EXPECT_FLOAT_EQ(afterUndos.material(kDefaultMaterialId).kd, 0.25f);
    // The redo brought the view back.
    EXPECT_EQ(scenes[7].view, DebugView::Normals);
    EXPECT_EQ(scenes[7].output, defaultScene().output);
    // Written again (as the current version) and read back, it still means the same.
    saveSession(dir / "again.json", session);
    EXPECT_EQ(scenesAfterEachEvent(loadSession(dir / "again.json")), scenes);
}
