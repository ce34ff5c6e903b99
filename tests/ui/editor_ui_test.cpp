// The editor's panels driven as a user would, with synthetic mouse and keyboard input.
#include "exit_codes.h"
#include "file_actions.h"
#include "headless.h"
#include "render/gl_test.h"
#include "support/allocation_counter.h"
#include "ui_harness.h"
#include "frame_settling.h"
#include "interactive_resolution.h"
#include "workspace.h"
#include "workspace_file.h"
#include "support/input_error.h"

#include <imgui_internal.h>

#include "phong/core/field_schema.h"
#include "phong/core/glsl_export.h"
#include "phong/core/three_export.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

#include <chrono>
#include <glm/gtc/matrix_transform.hpp>
#include <set>
#include <sys/stat.h>
#include <sstream>
#include <thread>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;
using phong::test::UiHarness;

namespace {

class EditorUiTest : public phong::test::UiTest {};

// Where a world point shows in the viewport's rectangle, in UI pixels.
ImVec2 screenPosition(const Scene& scene, glm::vec3 world, const UiRect& r) {
    const glm::mat4 vp = scene.camera.projection(r.w / r.h) * scene.camera.view();
    const glm::vec4 clip = vp * glm::vec4(world, 1.0f);
    return ImVec2(r.x + (clip.x / clip.w * 0.5f + 0.5f) * r.w, r.y + (0.5f - clip.y / clip.w * 0.5f) * r.h);
}

} // namespace

TEST_F(EditorUiTest, DraggingTheKdSliderIsOneUndoStep) {
    const float before = h().scene().material().kd;
    h().dragAcross("materials.default.kd", 0.1f, 0.3f);
    const float after = h().scene().material().kd;
    EXPECT_GT(after, 0.2f);
    EXPECT_LT(after, 0.4f);
    ASSERT_EQ(h().context().document.history().size(), 1u);
    EXPECT_EQ(h().context().document.history().at(0).label().rfind("kd ", 0), 0u);
    h().context().document.undo();
    EXPECT_FLOAT_EQ(h().scene().material().kd, before);
}

TEST_F(EditorUiTest, CtrlClickTypesAShininess) {
    h().click("materials.default.n", /*ctrl=*/true);
    h().type("64");
    h().key(UiHarness::kEnter);
    EXPECT_FLOAT_EQ(h().scene().material().n, 64.0f);
    EXPECT_EQ(h().context().document.history().size(), 1u);
    // Enter ends the typing: the slider is a slider again, not a text box (issue 35).
    h().frame(2);
    EXPECT_FALSE(ImGui::GetIO().WantTextInput) << "the slider stayed a text box";
    EXPECT_EQ(ImGui::GetActiveID(), 0u);
}

TEST_F(EditorUiTest, AddingAndRemovingALight) {
    const std::size_t before = h().scene().lights.size();
    h().click("lights.add");
    ASSERT_EQ(h().scene().lights.size(), before + 1);
    const std::string id = h().scene().lights.back().id;
    h().frame(2); // its header opens as the new selection
    h().click("lights." + id + ".remove");
    EXPECT_EQ(h().scene().lights.size(), before);
    EXPECT_EQ(h().scene().findLight(id), nullptr);
    EXPECT_EQ(h().context().document.history().size(), 2u);
    EXPECT_EQ(h().rects().count("lights." + id + ".remove"), 0u) << "a removed light's button is still drawn";
}

TEST_F(EditorUiTest, AddingBeyondTheMaximumIsRefusedWithAMessage) {
    Scene full = h().scene();
    for (int i = static_cast<int>(full.lights.size()); i < kMaxLights; ++i) full.lights.push_back(Light{"x" + std::to_string(i)});
    h().context().document.reset(full);
    h().frame(2);
    const std::size_t messagesBefore = h().context().messages.size();
    h().click("lights.add"); // disabled: the click does nothing at all
    EXPECT_EQ(h().scene().lights.size(), static_cast<std::size_t>(kMaxLights));
    // An enabled button would have tried the command, which the core refuses with a message.
    EXPECT_EQ(h().context().messages.size(), messagesBefore) << h().context().messages.back().text;
    EXPECT_EQ(h().context().document.history().size(), 0u);
    EXPECT_FALSE(h().context().execute(std::make_unique<AddLightCommand>(Light{"extra"})));
    ASSERT_FALSE(h().context().messages.empty());
    EXPECT_NE(h().context().messages.back().text.find("maximum of 64"), std::string::npos);
}

TEST_F(EditorUiTest, SavingAPresetIntoTheLibraryAndLoadingItBack) {
    h().dragAcross("materials.default.ks", 0.5f, 0.9f);
    const Material saved = h().scene().material();
    h().replaceText("presets.name", "Test Mat");
    h().click("presets.save");
    const std::filesystem::path file = home / "data" / "presets" / "test-mat.json";
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_FLOAT_EQ(loadPreset(file).ks, saved.ks);

    h().click("builtin.Brass");
    EXPECT_EQ(h().scene().material().name, "Brass");
    h().frame(2);
    h().click("user.Test Mat");
    EXPECT_EQ(h().scene().material().name, "Test Mat");
    EXPECT_FLOAT_EQ(h().scene().material().ks, saved.ks);

    // Saving under the same name asks first; Replace writes the material as it is now.
    h().dragAcross("materials.default.ks", 0.9f, 0.2f);
    const Material changed = h().scene().material();
    ASSERT_NE(changed.ks, saved.ks);
    h().click("presets.save");
    h().frame();
    EXPECT_FLOAT_EQ(loadPreset(file).ks, saved.ks); // not yet: the question is open
    h().click("presets.overwrite.replace");
    EXPECT_FLOAT_EQ(loadPreset(file).ks, changed.ks);
    EXPECT_EQ(loadPreset(file).name, "Test Mat");
}

TEST_F(EditorUiTest, UndoAndRedoFromTheKeyboard) {
    const float before = h().scene().material().kd;
    h().dragAcross("materials.default.kd", 0.1f, 0.2f);
    const float edited = h().scene().material().kd;
    ASSERT_NE(edited, before);
    h().key(UiHarness::kZ, true);
    EXPECT_FLOAT_EQ(h().scene().material().kd, before);
    h().key(UiHarness::kZ, true, true); // Ctrl+Shift+Z
    EXPECT_FLOAT_EQ(h().scene().material().kd, edited);
    h().key(UiHarness::kZ, true);
    h().key(UiHarness::kY, true); // Ctrl+Y
    EXPECT_FLOAT_EQ(h().scene().material().kd, edited);
}

TEST_F(EditorUiTest, OrbitingTheViewportAndFramingTheModel) {
    const Camera before = h().scene().camera;
    h().context().document.startRecording();
    const ImVec2 open = h().openViewportPoint();
    h().drag(open, ImVec2(open.x + 80, open.y + 30));
    EXPECT_NE(h().scene().camera.eye, before.eye);
    EXPECT_EQ(h().scene().camera.target, before.target);
    EXPECT_NEAR(glm::length(h().scene().camera.eye - before.target), glm::length(before.eye - before.target), 1e-3f);
    // Looking around is not an edit: no undo step, but one recorded event for the whole drag.
    EXPECT_EQ(h().context().document.history().size(), 0u);
    EXPECT_EQ(h().context().document.recording().events.size(), 1u);

    ImGui::GetIO().MouseWheel = 2.0f;
    h().frame();
    EXPECT_LT(glm::length(h().scene().camera.eye - before.target), glm::length(before.eye - before.target));
    h().key(UiHarness::kF);
    // Framed: the sphere's bounding box (half-diagonal sqrt 3) fits the 45 degree field of view.
    EXPECT_NEAR(glm::length(h().scene().camera.eye - h().scene().camera.target),
                std::sqrt(3.0f) * 1.05f / std::sin(glm::radians(22.5f)), 1e-3f);
}

TEST_F(EditorUiTest, ShiftDragMovesTheModel) {
    const ImVec2 open = h().openViewportPoint();
    ImGui::GetIO().KeyShift = true;
    h().drag(open, ImVec2(open.x + 60, open.y));
    ImGui::GetIO().KeyShift = false;
    EXPECT_GT(h().scene().transform.translate.x, 0.1f);
    EXPECT_EQ(h().scene().camera, starterScene().camera);
}

// Alt+drag turns the environment (a new scene has the studio), not the camera: one undo step.
TEST_F(EditorUiTest, AltDragTurnsTheEnvironmentInOneUndoStep) {
    ASSERT_TRUE(h().scene().environment.on());
    const std::size_t steps = h().context().document.history().cursor();
    const ImVec2 open = h().openViewportPoint();
    ImGui::GetIO().KeyAlt = true;
    h().drag(open, ImVec2(open.x + 60, open.y));
    ImGui::GetIO().KeyAlt = false;
    EXPECT_NEAR(h().scene().environment.rotationDeg, 30.0f, 3.0f) << "half a degree a pixel";
    EXPECT_EQ(h().scene().camera, starterScene().camera);
    EXPECT_EQ(h().context().document.history().cursor(), steps + 1);
    h().context().document.undo();
    EXPECT_EQ(h().scene().environment.rotationDeg, 0.0f);
}

TEST_F(EditorUiTest, ALightMarkerCanBePickedAndDragged) {
    h().click("lights.add");
    const Light added = h().scene().lights.back();
    const ImVec2 marker = screenPosition(h().scene(), added.position, h().context().viewportRect);
    h().drag(marker, ImVec2(marker.x - 100, marker.y + 40));
    const Light* moved = h().scene().findLight(added.id);
    ASSERT_NE(moved, nullptr);
    EXPECT_LT(moved->position.x, added.position.x - 0.1f);
    EXPECT_EQ(h().scene().camera, starterScene().camera); // the light moved, not the camera
}

TEST_F(EditorUiTest, DraggingADirectionalLightsMarkerTurnsItInOneUndoStep) {
    Light sun("sun", {0, 0, 0}, {1, 1, 1}, {1, 1, 1});
    sun.kind = LightKind::Directional;
    sun.direction = {0.3f, -0.5f, -0.6f}; // its marker up and to the left of the target, in view
    h().context().execute(std::make_unique<AddLightCommand>(sun));
    h().frame();
    const std::size_t steps = h().context().document.history().cursor();
    const Scene& scene = h().scene();
    const ImVec2 head = screenPosition(scene, lightMarkerPosition(*scene.findLight("sun"), scene.camera), h().context().viewportRect);
    const Image before = h().drawViewportAsWindow();
    h().drag(head, ImVec2(head.x - 120, head.y + 60));
    const Light* turned = h().scene().findLight("sun");
    ASSERT_NE(turned, nullptr);
    EXPECT_GT(turned->direction.x, glm::normalize(sun.direction).x + 0.1f) << "dragged further left of the target: it travels more toward +x";
    EXPECT_EQ(turned->position, sun.position) << "a directional light has no position to move";
    EXPECT_EQ(h().context().document.history().cursor(), steps + 1) << "the drag is one undo step";
    EXPECT_NE(h().drawViewportAsWindow().rgb, before.rgb);
    EXPECT_EQ(h().scene().camera, starterScene().camera);
    h().key(UiHarness::kZ, true);
    h().frame();
    EXPECT_EQ(h().scene().findLight("sun")->direction, sun.direction);
}

TEST_F(EditorUiTest, DraggingASpotsAimHandleTurnsItInOneUndoStepAndItsMarkerStillMovesIt) {
    Light spot("spot", {0.8f, 1.2f, 1.5f}, {1, 1, 1}, {1, 1, 1});
    spot.kind = LightKind::Spot;
    spot.direction = {-0.4f, -0.6f, -0.5f};
    h().context().execute(std::make_unique<AddLightCommand>(spot));
    h().frame();
    const std::size_t steps = h().context().document.history().cursor();
    const Scene& scene = h().scene();
    const UiRect& r = h().context().viewportRect;
    const ImVec2 aim = screenPosition(scene, spotAimPosition(*scene.findLight("spot"), scene.camera), r);
    const Image before = h().drawViewportAsWindow();
    h().drag(aim, ImVec2(aim.x + 90, aim.y));
    const Light* turned = h().scene().findLight("spot");
    ASSERT_NE(turned, nullptr);
    EXPECT_EQ(turned->position, spot.position) << "the aim turns the spot, it does not move it";
    EXPECT_GT(turned->direction.x, glm::normalize(spot.direction).x + 0.1f) << "aimed further right";
    EXPECT_NEAR(glm::length(turned->direction), 1.0f, 1e-4f);
    EXPECT_EQ(h().context().document.history().cursor(), steps + 1) << "the drag is one undo step";
    EXPECT_NE(h().drawViewportAsWindow().rgb, before.rgb);
    EXPECT_EQ(h().scene().camera, starterScene().camera);
    // Its position's marker still moves it, keeping where it points.
    const glm::vec3 direction = turned->direction;
    const ImVec2 body = screenPosition(h().scene(), turned->position, r);
    h().drag(body, ImVec2(body.x - 60, body.y + 20));
    EXPECT_NE(h().scene().findLight("spot")->position, spot.position);
    EXPECT_EQ(h().scene().findLight("spot")->direction, direction);
    h().key(UiHarness::kZ, true);
    h().key(UiHarness::kZ, true);
    h().frame();
    EXPECT_EQ(h().scene().findLight("spot")->direction, spot.direction);
    EXPECT_EQ(h().scene().findLight("spot")->position, spot.position);
}

TEST_F(EditorUiTest, ANearLightIsPickedAnywhereOnItsDiscAndHighlightedUnderTheMouse) {
    // A light just in front of the camera: its marker is drawn as a large disc.
    const Camera& cam = h().scene().camera;
    Light near{"near", cam.eye + glm::normalize(cam.target - cam.eye) * 0.5f, {1, 1, 1}, {1, 1, 1}, true};
    h().context().execute(std::make_unique<AddLightCommand>(near));
    h().frame();
    const UiRect& r = h().context().viewportRect;
    const ImVec2 centre = screenPosition(h().scene(), near.position, r);
    const float disc = kLightMarkerEmphasisedRadius / (0.5f * std::tan(glm::radians(cam.fovYDeg) * 0.5f)) * 0.5f * r.h;
    ASSERT_GT(disc, 40.0f) << "the light is not near enough for the check below";
    const ImVec2 onTheDisc(centre.x + disc * 0.7f, centre.y);
    h().moveTo(onTheDisc);
    EXPECT_EQ(h().context().viewport.hoveredLight, 2);
    EXPECT_EQ(GpuServices::drawOptionsFor(h().context()).hoveredLight, 2);
    h().drag(onTheDisc, ImVec2(onTheDisc.x + 30, onTheDisc.y));
    EXPECT_NE(h().scene().findLight("near")->position, near.position); // the light moved
    EXPECT_EQ(h().scene().camera, cam);                                 // not the camera
    h().moveTo(ImVec2(r.x + 5, r.y + r.h - 5));
    EXPECT_EQ(h().context().viewport.hoveredLight, -1);
}

TEST_F(EditorUiTest, ABrokenModelGivesAMessageAndTheSceneStays) {
    const Scene before = h().scene();
    phong::test::writeText(home / "broken.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    openFile(h().context(), home / "broken.obj");
    h().frame();
    EXPECT_EQ(h().scene(), before);
    ASSERT_FALSE(h().context().messages.empty());
    EXPECT_EQ(h().context().messages.back().level, Message::Level::Error);
    EXPECT_NE(h().context().messages.back().text.find("broken.obj:2"), std::string::npos);
}

TEST_F(EditorUiTest, ARecordedSessionReplaysHeadlessToTheLiveViewport) {
    h().show(PanelId::Session);
    h().click("session.record");
    ASSERT_TRUE(h().context().document.isRecording());
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    h().click("lights.add");
    const ImVec2 open = h().openViewportPoint();
    h().drag(open, ImVec2(open.x - 50, open.y + 20));
    h().show(PanelId::Presets);
    h().click("builtin.Jade");
    h().show(PanelId::Session);
    h().click("session.add_snapshot");
    h().click("session.record"); // stop
    ASSERT_FALSE(h().context().document.isRecording());
    const std::filesystem::path sessionFile = home / "recorded.json";
    h().replaceText("session.path", sessionFile.string());
    h().click("session.save");
    ASSERT_TRUE(std::filesystem::exists(sessionFile));
    EXPECT_EQ(h().context().document.recording().events.size(), 5u);

    ReplayOptions replay;
    replay.common.size = {320, 200};
    replay.common.quiet = true;
    replay.session = sessionFile;
    replay.outDir = home / "replayed";
    std::ostringstream out, err;
    ASSERT_EQ(runReplay(replay, out, err), exit_code::kOk) << err.str();
    const Image replayed = readPng(home / "replayed" / "snapshot-1.png");
    const Image live = h().viewport(320, 200);
    const ImageComparison c = compareImages(replayed, live, ImageTolerance{});
    EXPECT_TRUE(c.matches) << c.summary();
    EXPECT_EQ(c.maxDifference, 0);
}

TEST_F(EditorUiTest, PlayingASessionBackInTheWindow) {
    TempDir dir;
    phong::test::writeText(dir / "s.json", R"({"format":"phong-session","version":1,"events":[
        {"op":"set","path":"material.kd","value":0.25},{"op":"set","path":"shading","value":"gouraud"}]})");
    h().show(PanelId::Session);
    h().replaceText("session.playback_path", (dir / "s.json").string());
    h().click("session.open");
    ASSERT_NE(h().context().playback.player, nullptr);
    h().context().playback.player->step(h().context().document);
    EXPECT_FLOAT_EQ(h().scene().material().kd, 0.25f);
    h().context().playback.playing = true;
    for (int i = 0; i < 60 && !h().context().playback.player->done(); ++i) h().frame();
    EXPECT_EQ(h().scene().shading, ShadingModel::Gouraud);
}

TEST_F(EditorUiTest, TheSceneIsKeptOnDiskAsTheUserWorks) {
    h().dragAcross("materials.default.kd", 0.1f, 0.6f);
    h().frame();
    const std::filesystem::path last = home / "state" / "last-scene.json";
    ASSERT_TRUE(std::filesystem::exists(last));
    EXPECT_FLOAT_EQ(loadSession(last).scene.material().kd, h().scene().material().kd);
    // A new editor over the same folders starts where this one stopped.
    EditorUi second(h().context().services[0], AppPaths{home / "config", home / "data", home / "state"});
    ASSERT_TRUE(restoreLastScene(second.context()));
    EXPECT_EQ(second.scene(), h().scene());
}

TEST_F(EditorUiTest, ANameThatIsNotUtf8IsShownAutosavedAndRestored) {
    // Legal on Linux (an old MTL's Latin-1 name, a file name): it aborted the window's autosave.
    const std::string name = "Caf\xe9 \xff";
    ASSERT_TRUE(h().context().execute(std::make_unique<SetPropertyCommand>("materials.default.name", Json(name))));
    h().context().document.endEdit();
    h().frame(2); // drawn by the Material panel and the History list, then autosaved
    const std::filesystem::path last = home / "state" / "last-scene.json";
    ASSERT_TRUE(std::filesystem::exists(last));
    EXPECT_EQ(loadSession(last).scene.material().name, name);
    EditorUi second(h().context().services[0], AppPaths{home / "config", home / "data", home / "state"});
    ASSERT_TRUE(restoreLastScene(second.context()));
    EXPECT_EQ(second.scene().material().name, name);
    // Saved as a preset and as a session, it opens again too.
    savePreset(home / "p.json", h().scene().material());
    EXPECT_EQ(loadPreset(home / "p.json").name, name);
}

TEST_F(EditorUiTest, TheCreaseAngleSliderRegeneratesNormalsOnRelease) {
    openModel(h().context(), phong::test::fixtures() / "obj" / "cube_no_normals.obj");
    h().frame(2);
    EXPECT_FLOAT_EQ(h().scene().model.creaseDeg, kDefaultCreaseDeg);
    EXPECT_EQ(h().context().meshes.get(h().scene().model)->vertices.size(), 24u); // hard edges
    const std::size_t steps = h().context().document.history().size();
    h().dragAcross("model.crease_deg", 0.33f, 0.98f); // 60 -> about 180 degrees
    EXPECT_GT(h().scene().model.creaseDeg, 170.0f);
    EXPECT_EQ(h().context().document.history().size(), steps + 1); // one step, applied on release
    EXPECT_EQ(h().context().meshes.get(h().scene().model)->vertices.size(), 8u); // smooth across the 90 degree edges
    h().context().document.undo();
    EXPECT_FLOAT_EQ(h().scene().model.creaseDeg, kDefaultCreaseDeg);
}

TEST_F(EditorUiTest, F12SavesTheViewportAloneUnderANewNumberedNameAndSaysWhere) {
    const std::filesystem::path folder = home / "data" / "screenshots";
    h().context().screenshotSize[0] = 200;
    h().context().screenshotSize[1] = 100;
    h().click("lights.add");                    // a light in view (the default ones are not)
    h().context().viewport.lightMarkers = true; // on screen, markers; in the screenshot, none
    h().context().viewport.highlightedLight = 0;
    h().key(UiHarness::kF12);
    const Image shot = readPng(folder / "phong-screenshot-0001.png");
    EXPECT_NE(h().context().messages.back().text.find((folder / "phong-screenshot-0001.png").string()), std::string::npos);
    h().key(UiHarness::kF12); // a second one is a new file: nothing is overwritten
    EXPECT_TRUE(std::filesystem::exists(folder / "phong-screenshot-0002.png"));
    EXPECT_TRUE(readPng(folder / "phong-screenshot-0001.png").rgb == shot.rgb);
    EXPECT_EQ(shot.width, 200);
    EXPECT_EQ(shot.height, 100);
    // Alone: exactly the scene as rendered with no panel and no marker (the window's 4x MSAA).
    Image alone, withMarkers;
    h().renderScene(200, 100, 4, DrawOptions{}, alone);
    DrawOptions markers;
    markers.lightMarkers = true;
    h().renderScene(200, 100, 4, markers, withMarkers);
    ASSERT_TRUE(withMarkers.rgb != alone.rgb) << "no marker in view: the check below could not fail";
    EXPECT_TRUE(shot.rgb == alone.rgb) << "the screenshot is not the viewport alone";
}

TEST_F(EditorUiTest, ALightMarkerInFrontOfTheModelLetsTheModelShowThrough) {
    // A blue light with no specular halfway between the eye and the sphere: its marker is drawn
    // over the model's centre, where the default red sphere has little blue.
    Scene scene = h().scene();
    Light light;
    light.id = "front";
    light.position = glm::mix(scene.camera.eye, scene.camera.target, 0.5f);
    light.ld = glm::vec3(0.0f, 0.0f, 1.0f);
    light.ls = glm::vec3(0.0f);
    scene.lights.push_back(light);
    h().context().document.reset(scene);
    Image plain, marked;
    h().renderScene(64, 64, 1, DrawOptions{}, plain);
    DrawOptions markers;
    markers.lightMarkers = true;
    h().renderScene(64, 64, 1, markers, marked);
    const std::size_t centre = (32u * 64u + 32u) * 3u + 2u; // the blue channel
    const int under = plain.rgb[centre], over = marked.rgb[centre];
    EXPECT_GT(over, under + 40) << "no marker drawn over the model: the check below could not fail";
    EXPECT_LT(over, 235) << "the marker is opaque: the model does not show through it";
}

TEST_F(EditorUiTest, AModalDimsWhatItStopsEvenAWhiteLightMarker) {
    // ImGui draws the dim colour over the whole window behind a modal: a white marker (or a white
    // highlight) behind it must come out at most half as bright, whatever the UI scale.
    for (const float scale : {1.0f, 1.5f}) {
        c().workspace.uiScale = scale;
        h().frame(2);
        const ImVec4 dim = ImGui::GetStyle().Colors[ImGuiCol_ModalWindowDimBg];
        for (const float channel : {dim.x, dim.y, dim.z})
            EXPECT_LE((1.0f - dim.w) + dim.w * channel, 0.5f) << "at scale " << scale;
        EXPECT_EQ(ImGui::GetStyle().Colors[ImGuiCol_PopupBg].w, 1.0f) << "the dialog itself lets the scene through";
    }
}

TEST_F(EditorUiTest, EveryPathAPanelEditsResolves) {
    // A typo in a panel ("material.0s") would make its widget edit nothing, silently.
    std::set<std::string> paths;
    h().context().editedPaths = &paths;
    Scene scene = h().scene();
    for (const AttenuationMode mode : {AttenuationMode::Constant, AttenuationMode::Distance, AttenuationMode::None}) {
        scene.attenuation.mode = mode; // each mode shows its own fields
        h().context().document.reset(scene);
        for (std::size_t i = 0; i < scene.lights.size(); ++i) { // each light's header opens when selected
            h().context().selectedLight = static_cast<int>(i);
            h().frame(2);
        }
    }
    h().context().editedPaths = nullptr;
    for (const char* expected : {"materials.default.Oa", "materials.default.Od", "materials.default.Os", "materials.default.ka", "materials.default.kd", "materials.default.ks",
                                 "materials.default.n", "ambient", "attenuation.mode", "attenuation.Fatt", "attenuation.c0",
                                 "attenuation.c1", "attenuation.c2", "lights.key.enabled", "lights.key.position",
                                 "lights.key.ld", "lights.key.ls", "lights.fill.position", "shading", "view", "output",
                                 "background", "transform.translate", "transform.rotate_deg", "transform.scale",
                                 "camera.fov_y_deg", "camera.eye", "camera.target"})
        EXPECT_TRUE(paths.count(expected)) << expected << " is edited by no panel";
    // Every number and colour a material file carries has a control (d was missing: files carry
    // it). Maps have their rows, the measured BRDF its section and the name the Rename popup
    // (MaterialsAreCreatedDuplicatedRenamedAndDeletedWithAReplacement), which bind no single path.
    for (const Field<Material>& f : materialFields()) {
        const std::string key(f.spec.key);
        const bool isMap = mapSlotForStatement(key).has_value();
        if (isMap || key == "measured" || key == "name") continue;
        EXPECT_TRUE(paths.count("materials.default." + key)) << "the material's " << key << " has no control";
    }
    const JsonContext context;
    for (const std::string& path : paths) {
        Scene copy = h().scene();
        const Place place(context, path);
        try {
            const Json value = getProperty(copy, path, place);
            setProperty(copy, path, value, place); // writes back what it read: the path is a real field
            EXPECT_EQ(copy, h().scene()) << path;
        } catch (const InputError& e) {
            ADD_FAILURE() << "a panel edits " << path << ", which does not resolve: " << e.what();
        }
    }
}

TEST_F(EditorUiTest, IdleFramesAllocateNothing) {
    if (!phong::test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
    h().moveTo(h().openViewportPoint());
    h().context().widgetRects = nullptr; // the tests' own widget notes allocate; the editor has none
    h().frame(5);                        // thumbnails, labels and ImGui's own buffers settle
    phong::test::AllocationCount count;
    h().frame(10);
    EXPECT_EQ(count.count(), 0u);
}

TEST_F(EditorUiTest, FramesWithTheAnalysisPanelsOpenAllocateNothing) {
    if (!phong::test::allocationCountingAvailable()) GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
    h().show(PanelId::View);
    h().click("compare.hold"); // A is synced into its own storage every frame
    const UiRect& v = h().context().viewportRect;
    h().moveTo(ImVec2(v.x + v.w * 0.5f + 20.0f, v.y + v.h * 0.5f - 15.0f)); // on the sphere
    h().context().widgetRects = nullptr;
    for (const PanelId panel : {PanelId::Inspector, PanelId::Lobe, PanelId::Fit}) {
        h().show(panel);
        h().frame(5);
        phong::test::AllocationCount count;
        h().frame(10);
        EXPECT_EQ(count.count(), 0u) << "panel " << static_cast<int>(panel);
    }
    EXPECT_TRUE(h().context().inspector.surface.hit);
}

// --- parts and materials ---

namespace {

// Where each part of the open model shows on screen (its bounding box's centre), skipping the
// ones a panel covers.
std::vector<std::pair<std::string, ImVec2>> visibleParts(UiHarness& h) {
    const Scene& scene = h.scene();
    const MeshData* mesh = h.context().meshes.find(scene.model);
    std::vector<std::pair<std::string, ImVec2>> out;
    if (!mesh) return out;
    const glm::mat4 model = scene.transform.matrix() * modelNormalization(scene.model, mesh->bounds);
    for (const MeshPart& part : mesh->parts) {
        if (part.name == "Floor") continue; // its centre is behind the middle cube
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (std::uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount; ++i) {
            lo = glm::min(lo, mesh->vertices[mesh->indices[i]].position);
            hi = glm::max(hi, mesh->vertices[mesh->indices[i]].position);
        }
        const ImVec2 at = screenPosition(scene, glm::vec3(model * glm::vec4((lo + hi) * 0.5f, 1.0f)), h.context().viewportRect);
        if (!h.coveredByAPanel(at)) out.emplace_back(part.name, at);
    }
    return out;
}

const std::filesystem::path kThreeMaterials = std::filesystem::path(PHONG_TEST_FIXTURES_DIR) / "obj" / "three_materials.obj";

} // namespace

TEST_F(EditorUiTest, OpeningAModelWithAnMtlShowsItsPartsAndMaterialsInOneUndoStep) {
    const Scene before = h().scene();
    const Image beforeImage = h().viewport(160, 100);
    openModel(h().context(), kThreeMaterials);
    h().frame(2);
    for (const char* part : {"Left", "Middle", "Right", "Floor"}) h().rect(std::string("parts.") + part);
    for (const char* id : {"red_paint", "green_paint", "blue_paint", "concrete", "default"}) h().rect(std::string("materials.") + id);
    EXPECT_EQ(h().context().document.history().cursor(), 1u);
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(h().scene(), before);
    EXPECT_EQ(h().viewport(160, 100).rgb, beforeImage.rgb);
}

TEST_F(EditorUiTest, AClickOnAPartSelectsItAndItsMaterialIsTheOneEdited) {
    openModel(h().context(), kThreeMaterials);
    h().frame(2);
    const Scene opened = h().scene();
    const Image openedImage = h().viewport(160, 100);
    const auto parts = visibleParts(h());
    ASSERT_GE(parts.size(), 2u) << "no part of the model is clear of the panels";
    // Each part's own material (from its usemtl) comes with it.
    const std::map<std::string, std::string> byPart = {{"Left", "red_paint"}, {"Middle", "green_paint"}, {"Right", "blue_paint"}};
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) { // the last first: the opened model selected the first's material
        h().clickAt(it->second);
        EXPECT_EQ(h().context().selectedPart, it->first) << "clicked at " << it->second.x << "," << it->second.y;
        EXPECT_EQ(h().context().selectedMaterial, byPart.at(it->first));
    }
    const auto& [name, at] = parts.front();
    const std::string selected = h().context().selectedMaterial;
    // A click beside the model keeps the selection.
    h().clickAt(ImVec2(UiHarness::kWidth - 330.0f, 20.0f + UiHarness::kHeight * 0.95f));
    EXPECT_EQ(h().context().selectedPart, name);
    // The Material panel edits the selected part's material, and only it.
    h().dragAcross(materialPath(selected, "kd"), 0.9f, 0.2f);
    EXPECT_NE(h().scene().material(selected).kd, opened.material(selected).kd);
    for (const auto& [other, m] : opened.materials) {
        if (other != selected) {
            EXPECT_EQ(h().scene().material(other), m) << other;
        }
    }
    // The selection is outlined in the window's viewport.
    DrawOptions options = GpuServices::drawOptionsFor(h().context());
    EXPECT_GE(options.outlinedPart, 0);
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(h().scene(), opened);
    EXPECT_EQ(h().viewport(160, 100).rgb, openedImage.rgb);
}

TEST_F(EditorUiTest, APartIsReassignedFromItsRowAndByDraggingAMaterialAndUndoneStepByStep) {
    openModel(h().context(), kThreeMaterials);
    h().frame(2);
    const Scene opened = h().scene();
    const Image openedImage = h().viewport(160, 100);
    // From the drop-down.
    h().click("parts.Left.material");
    h().click("parts.Left.material.blue_paint");
    EXPECT_EQ(h().scene().materialIdForPart("Left", "red_paint"), "blue_paint");
    EXPECT_EQ(h().context().document.history().at(h().context().document.history().cursor() - 1).label(),
              "Assign blue_paint to Left");
    EXPECT_NE(h().viewport(160, 100).rgb, openedImage.rgb);
    // By dragging a material onto a part.
    const WidgetRect from = h().rect("materials.green_paint"), to = h().rect("parts.Floor");
    h().drag(from.centre(), to.centre(), 12);
    h().frame(2);
    EXPECT_EQ(h().scene().materialIdForPart("Floor", "concrete"), "green_paint");
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(h().scene().materialIdForPart("Floor", "concrete"), "concrete");
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(h().scene(), opened);
    EXPECT_EQ(h().viewport(160, 100).rgb, openedImage.rgb);
}

TEST_F(EditorUiTest, MaterialsAreCreatedDuplicatedRenamedAndDeletedWithAReplacement) {
    openModel(h().context(), kThreeMaterials);
    h().frame(2);
    const Scene opened = h().scene();
    h().click("materials.red_paint");
    h().click("materials.duplicate");
    EXPECT_EQ(h().context().selectedMaterial, "red_paint copy");
    EXPECT_EQ(h().scene().material("red_paint copy").kd, opened.material("red_paint").kd);
    h().click("materials.rename");
    h().frame();
    h().replaceText("materials.rename.name", "Lacquer");
    EXPECT_EQ(h().scene().material("red_paint copy").name, "Lacquer");
    // Deleting red_paint gives its part (Left, by its MTL name) the replacement.
    h().click("materials.red_paint");
    h().click("materials.delete");
    h().frame();
    h().click("materials.delete.confirm");
    EXPECT_FALSE(h().scene().findMaterial("red_paint"));
    const std::string replacement = h().context().selectedMaterial;
    EXPECT_EQ(h().scene().materialIdForPart("Left", "red_paint"), replacement);
    for (int i = 0; i < 3; ++i) h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(h().scene(), opened);
}

TEST_F(EditorUiTest, APresetAppliesToTheSelectedMaterialOnly) {
    openModel(h().context(), kThreeMaterials);
    h().frame(2);
    const Scene opened = h().scene();
    h().click("materials.green_paint");
    h().click("builtin.Brass");
    EXPECT_EQ(h().scene().material("green_paint").name, "Brass");
    for (const auto& [id, m] : opened.materials) {
        if (id != "green_paint") {
            EXPECT_EQ(h().scene().material(id), m) << id;
        }
    }
}

// --- the workspace ---

namespace {

// The windows that overlap `r`, by name (the menu bar and tooltips aside).
std::string windowsOver(const UiRect& r) {
    std::string names;
    const ImRect rect(r.x, r.y, r.x + r.w, r.y + r.h);
    for (const ImGuiWindow* window : GImGui->Windows) {
        if (!window->WasActive || window->Hidden || window->ParentWindow) continue;
        const std::string name = window->Name;
        if (name.starts_with("##MainMenuBar") || name.starts_with("##Tooltip")) continue;
        ImRect w = window->Rect();
        w.Expand(-1.0f); // a shared edge is not an overlap
        if (w.Overlaps(rect)) names += name + " ";
    }
    return names;
}

} // namespace

// The message bar covered the bottom of the scene until closed.
TEST_F(EditorUiTest, AMessageHasAPlaceOfItsOwnAndCoversNeitherTheSceneNorAPanel) {
    for (const ImVec2 size : {ImVec2(1024.0f, 700.0f), ImVec2(1920.0f, 1080.0f)}) {
        h().resize(size);
        h().context().post(Message::Level::Error, std::string(400, 'x') + " the end of a long error");
        h().frame(2);
        EXPECT_EQ(windowsOver(h().context().viewportRect), "");
        const WidgetRect text = h().rect("messages.text");
        EXPECT_GE(text.min.y, h().context().viewportRect.y + h().context().viewportRect.h - 0.5f);
        EXPECT_LE(h().rect("messages.dismiss").max.x, size.x) << "the dismiss button is off-screen";
        h().click("messages.dismiss");
        EXPECT_TRUE(h().context().messages.empty());
    }
}

namespace {

// The model's bounding sphere, projected: its screen rectangle (UI pixels).
UiRect projectedModel(UiHarness& h) {
    const Scene& scene = h.scene();
    const MeshData* mesh = h.context().meshes.find(scene.model);
    const glm::mat4 model = scene.transform.matrix() * modelNormalization(scene.model, mesh->bounds);
    const UiRect& r = h.context().viewportRect;
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const Vertex& v : mesh->vertices) { // every vertex: the model's real extent on screen
        const ImVec2 p = screenPosition(scene, glm::vec3(model * glm::vec4(v.position, 1.0f)), r);
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    return UiRect{x0, y0, x1 - x0, y1 - y0};
}

} // namespace

TEST_F(EditorUiTest, AtEverySizeTheModelAndTheLightsAreInViewAndNoPanelCoversTheViewport) {
    for (const ImVec2 size : {ImVec2(800, 600), ImVec2(1320, 820), ImVec2(1920, 1080)}) {
        h().resize(size);
        const UiRect& r = h().context().viewportRect;
        SCOPED_TRACE(std::to_string(int(size.x)) + "x" + std::to_string(int(size.y)));
        EXPECT_GT(r.w, size.x * 0.35f);
        EXPECT_GT(r.h, size.y * 0.35f);
        EXPECT_EQ(windowsOver(r), "");
        // Every panel is drawn inside the display: none is cut off.
        for (const ImGuiWindow* window : GImGui->Windows) {
            if (!window->WasActive || window->Hidden || window->ParentWindow) continue;
            EXPECT_LE(window->Rect().Max.x, size.x + 0.5f) << window->Name;
            EXPECT_LE(window->Rect().Max.y, size.y + 0.5f) << window->Name;
        }
        // The starting lights are on screen, to be seen and dragged.
        for (const Light& light : h().scene().lights) {
            const ImVec2 marker = screenPosition(h().scene(), light.position, r);
            EXPECT_TRUE(r.contains(marker)) << light.id << " at " << marker.x << "," << marker.y << " in " << r.x << "," << r.y << " " << r.w << "x" << r.h;
        }
        for (const bool framed : {false, true}) {
            if (framed) h().key(UiHarness::kF);
            const UiRect m = projectedModel(h());
            EXPECT_GE(m.x, r.x) << (framed ? "framed" : "default view");
            EXPECT_GE(m.y, r.y) << (framed ? "framed" : "default view");
            EXPECT_LE(m.x + m.w, r.x + r.w) << (framed ? "framed" : "default view");
            EXPECT_LE(m.y + m.h, r.y + r.h) << (framed ? "framed" : "default view");
            if (framed) {
                EXPECT_GT(m.h, r.h * 0.5f); // framing fills the viewport, not the window
            }
        }
        // Back to the starting view (framing is a view change, not an undo step).
        h().context().execute(std::make_unique<SetPropertyCommand>("camera", phong::toJson(starterScene().camera)));
    }
}

TEST_F(EditorUiTest, PanelsAreToggledFromTheTableAndTheViewportTakesTheirPlace) {
    const UiRect before = h().context().viewportRect;
    for (const PanelInfo& panel : panelTable())
        if (panel.column == PanelColumn::Left) h().context().workspace.shown[static_cast<std::size_t>(panel.id)] = false;
    h().frame(2);
    EXPECT_EQ(h().context().viewportRect.x, 0.0f);
    EXPECT_GT(h().context().viewportRect.w, before.w);
    h().context().workspace = WorkspaceState{}; // View > Reset layout
    h().frame(2);
    EXPECT_EQ(h().context().viewportRect.x, before.x);
    EXPECT_EQ(h().context().viewportRect.w, before.w);
}

// --- never lose work ---

TEST_F(EditorUiTest, PlaybackOverAnEditedSceneAsksFirstAndCancelKeepsEverything) {
    TempDir dir;
    saveSession(dir / "s.json", Session{defaultScene(), {}});
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    const Scene edited = h().scene();
    openSession(h().context(), dir / "s.json");
    h().frame(2);
    EXPECT_EQ(h().scene(), edited); // nothing replaced yet
    h().click("confirm.cancel");
    EXPECT_EQ(h().scene(), edited);
    EXPECT_EQ(h().context().document.history().size(), 1u);
    EXPECT_EQ(h().context().playback.player, nullptr);
    openSession(h().context(), dir / "s.json");
    h().frame(2);
    h().click("confirm.yes");
    EXPECT_NE(h().context().playback.player, nullptr);
    EXPECT_EQ(h().scene(), defaultScene());
}

TEST_F(EditorUiTest, QuittingWithAnUnsavedRecordingAsksToSaveDiscardOrCancel) {
    h().context().requestQuit(); // nothing to lose: at once
    EXPECT_TRUE(h().context().quitConfirmed);
    h().context().quitConfirmed = false;
    h().context().document.startRecording();
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    h().context().requestQuit();
    h().frame(2);
    EXPECT_FALSE(h().context().quitConfirmed);
    h().click("confirm.cancel");
    EXPECT_FALSE(h().context().quitConfirmed);
    EXPECT_TRUE(h().context().document.isRecording());
    h().context().sessionPath = (home / "kept.json").string();
    h().context().requestQuit();
    h().frame(2);
    h().click("confirm.save");
    EXPECT_TRUE(h().context().quitConfirmed);
    EXPECT_EQ(loadSession(home / "kept.json").events.size(), 1u);

    // Saved and not changed since: nothing to ask. A later edit is unsaved again.
    h().context().quitConfirmed = false;
    h().context().requestQuit();
    EXPECT_TRUE(h().context().quitConfirmed);
    h().context().quitConfirmed = false;
    h().dragAcross("materials.default.ks", 0.2f, 0.45f);
    h().context().requestQuit();
    EXPECT_FALSE(h().context().quitConfirmed);
    EXPECT_EQ(h().context().unsavedWork().recordingEvents, 2u);
}

TEST_F(EditorUiTest, QuittingAfterEditingAnAppliedUserPresetAsksToSaveIt) {
    Material m;
    m.name = "Draft";
    h().context().userPresets.save(m);
    h().context().userPresetsStale = true;
    h().show(PanelId::Presets);
    h().scrollIntoView("user.Draft");
    h().click("user.Draft");
    h().context().requestQuit(); // applied, not edited: nothing to lose
    EXPECT_TRUE(h().context().quitConfirmed);
    h().context().quitConfirmed = false;

    h().show(PanelId::Material);
    h().dragAcross("materials.default.kd", 0.1f, 0.3f);
    const float edited = h().scene().material().kd;
    h().context().requestQuit();
    h().frame(2);
    EXPECT_FALSE(h().context().quitConfirmed);
    ASSERT_EQ(h().context().unsavedWork().presets.size(), 1u);
    EXPECT_EQ(h().context().unsavedWork().presets[0].preset, "Draft");
    h().click("confirm.cancel");
    EXPECT_FALSE(h().context().quitConfirmed);
    EXPECT_FLOAT_EQ(loadPreset(h().context().userPresets.pathFor("Draft")).kd, m.kd); // untouched
    h().context().requestQuit();
    h().frame(2);
    h().click("confirm.save");
    EXPECT_TRUE(h().context().quitConfirmed);
    EXPECT_FLOAT_EQ(loadPreset(h().context().userPresets.pathFor("Draft")).kd, edited);
}

TEST_F(EditorUiTest, DeletingAPresetAsksFirst) {
    Material m;
    m.name = "Keep me";
    h().context().userPresets.save(m);
    h().context().userPresetsStale = true;
    h().show(PanelId::Presets);
    const auto deleteFromItsMenu = [&] {
        h().rightClick("user.Keep me"); // opens the tile's menu
        h().click("user.Keep me.delete");
        h().frame(2);
    };
    deleteFromItsMenu();
    EXPECT_TRUE(h().context().userPresets.contains("Keep me")); // asked, not deleted
    h().click("confirm.cancel");
    EXPECT_TRUE(h().context().userPresets.contains("Keep me"));
    deleteFromItsMenu();
    h().click("confirm.yes");
    EXPECT_FALSE(h().context().userPresets.contains("Keep me"));
}

TEST_F(EditorUiTest, APresetEditedAfterItWasAppliedIsMarkedModified) {
    h().show(PanelId::Presets);
    h().scrollIntoView("builtin.Brass");
    h().click("builtin.Brass");
    h().frame();
    EXPECT_EQ(h().scene().material().name, "Brass");
    EXPECT_EQ(h().rects().count("presets.modified.builtin.Brass"), 0u); // applied as it is
    h().show(PanelId::Material);
    h().dragAcross("materials.default.kd", 0.1f, 0.3f);
    h().show(PanelId::Presets);
    h().scrollIntoView("builtin.Brass");
    EXPECT_EQ(h().rects().count("presets.modified.builtin.Brass"), 1u);
    EXPECT_EQ(h().rects().count("presets.modified.builtin.Bronze"), 0u);
    h().context().document.undo(); // back to the preset's values: the mark goes
    h().frame();
    EXPECT_EQ(h().rects().count("presets.modified.builtin.Brass"), 0u);
}

TEST_F(EditorUiTest, AUserPresetIsRenamedAndDuplicatedFromItsMenu) {
    Material m;
    m.name = "Draft";
    m.kd = 0.55f;
    h().context().userPresets.save(m);
    h().context().userPresetsStale = true;
    h().show(PanelId::Presets);
    const auto fromItsMenu = [&](const std::string& preset, const std::string& item) {
        h().rightClick("user." + preset);
        h().click("user." + preset + "." + item);
        h().frame(2);
    };
    h().scrollIntoView("user.Draft");
    h().click("user.Draft"); // applied: the default material now carries its name
    ASSERT_EQ(h().scene().material().name, "Draft");

    fromItsMenu("Draft", "duplicate");
    EXPECT_TRUE(h().context().userPresets.contains("Draft copy"));
    EXPECT_FLOAT_EQ(loadPreset(h().context().userPresets.pathFor("Draft copy")).kd, 0.55f);

    fromItsMenu("Draft", "rename");
    h().click("presets.rename.name");
    h().key(UiHarness::kA, /*ctrl=*/true);
    h().type("Final");
    h().click("presets.rename.ok");
    h().frame(2);
    EXPECT_FALSE(h().context().userPresets.contains("Draft"));
    ASSERT_TRUE(h().context().userPresets.contains("Final"));
    EXPECT_FLOAT_EQ(loadPreset(h().context().userPresets.pathFor("Final")).kd, 0.55f);
    EXPECT_EQ(h().scene().material().name, "Final"); // the applied material follows, one undo step

    // Onto an existing name: refused with a message, the popup stays for another try.
    fromItsMenu("Final", "rename");
    h().click("presets.rename.name");
    h().key(UiHarness::kA, /*ctrl=*/true);
    h().type("Draft copy");
    h().click("presets.rename.ok");
    h().frame();
    EXPECT_TRUE(h().context().userPresets.contains("Final"));
    EXPECT_EQ(h().context().messages.back().level, Message::Level::Error);
    EXPECT_EQ(h().rects().count("presets.rename.ok"), 1u);
    h().click("presets.rename.cancel");
    h().frame();
    EXPECT_EQ(h().rects().count("presets.rename.ok"), 0u);
}

TEST_F(EditorUiTest, TheFrameTimeGraphIsAsWideAsItsPanel) {
    for (int i = 0; i < 20; ++i) h().ui().recordFrameTime(2.0f + static_cast<float>(i % 5));
    h().frame();
    const WidgetRect graph = h().rect("view.frame_times");
    EXPECT_GT(graph.max.x - graph.min.x, 150.0f);
    EXPECT_GE(graph.max.y - graph.min.y, 40.0f);
}

TEST_F(EditorUiTest, APrimitiveChosenFromTheMenuIsFramedInOneUndoStep) {
    const Scene before = h().scene();
    openPrimitive(h().context(), Primitive::Plane);
    h().frame();
    EXPECT_EQ(h().scene().model.primitive, Primitive::Plane);
    EXPECT_NE(h().scene().camera, before.camera); // framed for the plane
    const UiRect m = projectedModel(h()), &r = h().context().viewportRect;
    EXPECT_GE(m.x, r.x);
    EXPECT_LE(m.x + m.w, r.x + r.w);
    EXPECT_GT(m.w, r.w * 0.3f);
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(h().scene(), before);
}

TEST_F(EditorUiTest, PickingALightBringsTheLightingPanelForward) {
    h().resize(ImVec2(800, 600)); // the left column shows its panels as tabs here
    h().show(PanelId::Lighting);
    h().click("lights.add");
    h().context().selectedLight = -1;
    h().show(PanelId::Material);
    EXPECT_FALSE(h().rects().count("lights.light1.enabled"));
    const ImVec2 marker = screenPosition(h().scene(), h().scene().lights.back().position, h().context().viewportRect);
    h().clickAt(marker);
    h().frame(2);
    EXPECT_EQ(h().context().selectedLight, 2);
    EXPECT_TRUE(h().rects().count("lights.light1.enabled")) << "the Lighting tab was not brought forward";
}

// --- frames: nothing lost, nothing stale ---

TEST_F(EditorUiTest, APressAndReleaseBetweenTwoFramesStillClick) {
    h().show(PanelId::Lighting);
    const ImVec2 at = h().rect("lights.add").centre();
    h().moveTo(at);
    MouseButtonQueue queue;
    queue.push(0, true, at); // both before the next frame, as on a busy machine
    queue.push(0, false, at);
    while (queue.pending()) {
        queue.apply(ImGui::GetIO());
        h().frame();
    }
    EXPECT_EQ(h().scene().lights.size(), 3u);
    // Without the queue, ImGui 1.86 sees the button up in both frames: no click.
    ImGui::GetIO().MouseDown[0] = false;
    h().frame(2);
    EXPECT_EQ(h().scene().lights.size(), 3u);
}

// While a slider or the viewport is dragged, the window may draw the viewport at half size, but
// only when a full frame missed 1/30 s and the user allows it; the frame after is full again.
TEST_F(EditorUiTest, ADragOfASliderOrTheViewportIsAnInteractionAndASlowOneIsDrawnReduced) {
    h().show(PanelId::Material);
    EXPECT_FALSE(h().ui().interacting());
    const WidgetRect kd = h().rect(materialPath("default", "kd"));
    h().moveTo(ImVec2(kd.min.x + 5.0f, (kd.min.y + kd.max.y) * 0.5f));
    h().press();
    h().moveTo(ImVec2(kd.min.x + 40.0f, (kd.min.y + kd.max.y) * 0.5f));
    EXPECT_TRUE(h().ui().interacting());
    h().release();
    h().frame();
    EXPECT_FALSE(h().ui().interacting());
    const UiRect& v = h().context().viewportRect;
    h().moveTo(ImVec2(v.x + v.w * 0.5f, v.y + v.h * 0.5f));
    h().press();
    h().moveTo(ImVec2(v.x + v.w * 0.6f, v.y + v.h * 0.5f)); // orbit
    EXPECT_TRUE(h().ui().interacting());
    h().release();
    h().frame();
    EXPECT_FALSE(h().ui().interacting());

    InteractiveResolution resolution;
    EXPECT_EQ(resolution.scaleFor(true, true), 1.0f); // no frame measured yet
    resolution.recordFrame(1.0f, 20.0f);
    EXPECT_EQ(resolution.scaleFor(true, true), 1.0f); // fast enough at full size
    resolution.recordFrame(1.0f, 45.0f);
    EXPECT_EQ(resolution.scaleFor(true, true), InteractiveResolution::kReducedScale);
    EXPECT_EQ(resolution.scaleFor(false, true), 1.0f); // the still frame after the drag
    EXPECT_EQ(resolution.scaleFor(true, false), 1.0f); // the View panel's option off
    resolution.recordFrame(InteractiveResolution::kReducedScale, 10.0f); // a fast reduced frame
    EXPECT_EQ(resolution.scaleFor(true, true), InteractiveResolution::kReducedScale);
}

TEST_F(EditorUiTest, TheDrawSignatureTellsASettledFrameFromAChangedOne) {
    h().frame(2);
    const std::uint64_t idle = drawDataSignature(*ImGui::GetDrawData());
    h().frame();
    EXPECT_EQ(drawDataSignature(*ImGui::GetDrawData()), idle); // nothing changed: the window may block
    h().context().execute(std::make_unique<SetPropertyCommand>(materialPath("default", "kd"), 0.25));
    h().frame();
    EXPECT_NE(drawDataSignature(*ImGui::GetDrawData()), idle); // the Material panel shows the new value
}

TEST_F(EditorUiTest, TheWorkspaceIsSavedAndReadBackAndABrokenFileIsNamed) {
    SavedWorkspace w;
    w.state.leftShare = 0.3f;
    w.state.bottomOpen = false;
    w.state.uiScale = 1.5f;
    w.state.shown[static_cast<std::size_t>(PanelId::History)] = false;
    w.window = WindowPlacement{12, 34, 1000, 700, true};
    saveWorkspace(home / "ws.json", w);
    const std::optional<SavedWorkspace> back = loadWorkspace(home / "ws.json");
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->state.leftShare, 0.3f);
    EXPECT_FALSE(back->state.bottomOpen);
    EXPECT_EQ(back->state.uiScale, 1.5f);
    EXPECT_FALSE(back->state.shown[static_cast<std::size_t>(PanelId::History)]);
    EXPECT_TRUE(back->state.shown[static_cast<std::size_t>(PanelId::Material)]);
    EXPECT_EQ(back->window.x, 12);
    EXPECT_EQ(back->window.height, 700);
    EXPECT_FALSE(loadWorkspace(home / "absent.json").has_value());
    // Version 1 kept pixels: read as the share of the window they were saved with.
    phong::test::writeText(home / "v1.json", R"({"format": "phong-workspace", "version": 1, "window": {"width": 1000, "height": 800},
        "left_width": 250, "right_width": 300, "bottom_height": 200})");
    const std::optional<SavedWorkspace> v1 = loadWorkspace(home / "v1.json");
    ASSERT_TRUE(v1.has_value());
    EXPECT_FLOAT_EQ(v1->state.leftShare, 0.25f);
    EXPECT_FLOAT_EQ(v1->state.rightShare, 0.3f);
    EXPECT_FLOAT_EQ(v1->state.bottomShare, 0.25f);
    phong::test::writeText(home / "bad.json", "{\"format\": \"phong-workspace\", \"version\": 7}");
    EXPECT_NE(phong::test::inputErrorOf([&] { loadWorkspace(home / "bad.json"); }).find("bad.json: version: version 7 is newer"),
              std::string::npos);
}

TEST_F(EditorUiTest, WithSrgbOutputColoursArePickedAsDisplayedAndKeptLinear) {
    const auto typeIntoGreen = [&](const std::string& text) {
        // The widget is three fields (R, G, B), a swatch and its label: green is the second field,
        // about a third of the way across.
        const WidgetRect r = h().rect(materialPath("default", "Od"));
        h().clickAt(ImVec2(r.min.x + (r.max.x - r.min.x) * 0.32f, (r.min.y + r.max.y) * 0.5f), /*ctrl=*/true);
        h().key(UiHarness::kA, /*ctrl=*/true);
        h().type(text);
        h().key(UiHarness::kEnter);
        h().frame(2);
    };
    h().context().execute(std::make_unique<SetPropertyCommand>("output", "linear")); // a new scene's is srgb
    h().frame();
    typeIntoGreen("0.5");
    EXPECT_NEAR(h().scene().material().Od.g, 0.5f, 1e-4f); // linear output: the number is the value
    h().context().execute(std::make_unique<SetPropertyCommand>("output", "srgb"));
    h().frame();
    typeIntoGreen("0.5");
    EXPECT_NEAR(h().scene().material().Od.g, 0.2140f, 1e-3f); // sRGB 0.5 is linear 0.214
    EXPECT_NEAR(h().scene().material().Od.r, starterScene().material().Od.r, 1e-4f); // the channels not typed in stay exactly
}

TEST_F(EditorUiTest, DraggingAColumnsInnerEdgeResizesItAndTheViewportFollows) {
    const UiRect before = h().context().viewportRect;
    const float edge = before.x; // the left column's right edge
    const float y = before.y + before.h * 0.5f;
    h().drag(ImVec2(edge - 1.0f, y), ImVec2(edge + 60.0f, y), 10);
    h().frame(2);
    EXPECT_NEAR(h().context().viewportRect.x, edge + 60.0f, 4.0f);
    EXPECT_NEAR(h().context().viewportRect.w, before.w - 60.0f, 4.0f);
    EXPECT_EQ(h().scene().camera, starterScene().camera); // the drag was the column's, not an orbit
    // The right column's edge, dragged left, widens it.
    const UiRect middle = h().context().viewportRect;
    h().drag(ImVec2(middle.x + middle.w + 1.0f, y), ImVec2(middle.x + middle.w - 40.0f, y), 10);
    h().frame(2);
    EXPECT_NEAR(h().context().viewportRect.x + h().context().viewportRect.w, middle.x + middle.w - 40.0f, 4.0f);
}

// The strip's top edge resized nothing and a drag from it orbited the camera.
TEST_F(EditorUiTest, DraggingTheStripsTopEdgeResizesItAndTheViewportFollows) {
    const UiRect before = h().context().viewportRect;
    const float edge = before.y + before.h; // the strip's top edge
    const float x = before.x + before.w * 0.5f;
    h().drag(ImVec2(x, edge + 1.0f), ImVec2(x, edge - 80.0f), 10);
    h().frame(2);
    EXPECT_NEAR(h().context().viewportRect.h, before.h - 80.0f, 4.0f);
    EXPECT_EQ(h().scene().camera, starterScene().camera) << "the drag orbited the camera";
}

// Sizes saved at 1024x700 made narrow, tabbed columns at 1920x1080: they are shares of the window.
TEST_F(EditorUiTest, TheColumnsKeepTheirShareOfTheWindowAtAnotherSize) {
    h().resize(ImVec2(1024.0f, 700.0f));
    const float small = h().context().viewportRect.x;
    h().resize(ImVec2(1920.0f, 1080.0f));
    const float large = h().context().viewportRect.x;
    EXPECT_NEAR(large / 1920.0f, small / 1024.0f, 0.01f);
    EXPECT_GT(large, small * 1.5f);
    // A window too small for the saved widths narrows them on screen but keeps what was saved.
    const float saved = h().context().workspace.leftShare;
    h().resize(ImVec2(420.0f, 700.0f));
    h().resize(ImVec2(1920.0f, 1080.0f));
    EXPECT_EQ(h().context().workspace.leftShare, saved);
}

TEST_F(EditorUiTest, AClickThatChangesNothingMakesNoStep) {
    h().show(PanelId::Presets);
    h().click("builtin.Brass");
    const std::size_t steps = h().context().document.history().size();
    h().click("builtin.Brass"); // the same preset again
    EXPECT_EQ(h().context().document.history().size(), steps);
    h().click("builtin.Gold");
    EXPECT_EQ(h().context().document.history().size(), steps + 1);
}

TEST_F(EditorUiTest, CtrlOOpensTheFileBrowserWithTheNameSelectedAndEscapeCloses) {
    h().context().openPath = "/no/such/file.obj"; // a failed open's path
    h().key('O', /*ctrl=*/true);
    h().frame(2);
    EXPECT_EQ(h().context().fileBrowser.text, "file.obj");
    h().type("x.obj"); // replaces the selected name, not appended to it
    EXPECT_EQ(h().context().fileBrowser.text, "x.obj");
    h().key(UiHarness::kEscape);
    h().frame(2);
    EXPECT_FALSE(h().rects().count("browser.path"));
}

namespace {

// A folder as people have them: a model, a preset, a note, a sub-folder, a hidden file and a FIFO
// (which must never be listed or opened: opening one blocks).
std::filesystem::path makeBrowsedFolder(const std::filesystem::path& home) {
    const std::filesystem::path dir = home / "work";
    std::filesystem::create_directories(dir / "sub");
    writeText(dir / "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeText(dir / "B.JSON", presetToJson(Material{}).dump());
    writeText(dir / "notes.txt", "not a model");
    writeText(dir / ".hidden.obj", "v 0 0 0\n");
    writeText(dir / "sub" / "deep.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(::mkfifo((dir / "pipe.obj").c_str(), 0600), 0);
    return dir;
}

std::vector<std::string> listed(const FileBrowser& b) {
    std::vector<std::string> labels;
    for (const FolderEntry& e : b.listing.entries) labels.push_back(e.label);
    return labels;
}

} // namespace

TEST_F(EditorUiTest, TheFileBrowserListsFoldersAndFilesOfTheTypeAndOpensOne) {
    const std::filesystem::path dir = makeBrowsedFolder(home.path());
    FileBrowser& b = h().context().fileBrowser;
    h().key('O', /*ctrl=*/true);
    h().frame(2);
    h().type(dir.string() + "/"); // a typed folder is entered
    h().key(UiHarness::kEnter);
    h().frame(2);
    EXPECT_EQ(b.folder, dir);
    EXPECT_EQ(listed(b), (std::vector<std::string>{"sub/", "B.JSON", "a.obj"})); // no note, FIFO or hidden file
    EXPECT_EQ(b.text, "");

    h().click("browser.type");
    h().click("browser.type.1"); // OBJ models
    EXPECT_EQ(listed(b), (std::vector<std::string>{"sub/", "a.obj"}));

    h().doubleClick("browser.entry.sub");
    EXPECT_EQ(b.folder, dir / "sub");
    EXPECT_EQ(listed(b), (std::vector<std::string>{"deep.obj"}));
    h().click("browser.up");
    EXPECT_EQ(b.folder, dir);

    h().click("browser.path");
    h().type("nope.obj");
    h().key(UiHarness::kEnter);
    EXPECT_NE(b.problem.find("nope.obj: no such file"), std::string::npos) << b.problem;
    EXPECT_TRUE(h().rects().count("browser.ok")); // still open, saying why
    h().click("browser.path");
    h().key(UiHarness::kA, /*ctrl=*/true);
    h().type("pipe.obj"); // typed, since it is not listed: refused without opening it
    h().key(UiHarness::kEnter);
    EXPECT_NE(b.problem.find("FIFO"), std::string::npos) << b.problem;

    h().click("browser.entry.a.obj"); // a click puts the name in the field, Open takes it
    EXPECT_EQ(b.text, "a.obj");
    h().click("browser.ok");
    h().frame(2);
    EXPECT_FALSE(h().rects().count("browser.ok"));
    ASSERT_TRUE(h().scene().model.isFile());
    EXPECT_EQ(std::filesystem::path(h().scene().model.filePath).filename(), "a.obj");

    // Remembered: the next browser starts in that folder and offers the file as recent.
    h().context().openPath.clear();
    h().key('O', /*ctrl=*/true);
    h().frame(2);
    EXPECT_EQ(b.folder, dir);
    ASSERT_TRUE(h().rects().count("browser.recent.a.obj"));
    EXPECT_EQ(loadRecentFiles(h().context().paths.recentFiles()).files.at(0), dir / "a.obj");
    h().key(UiHarness::kEscape);
}

TEST_F(EditorUiTest, TheSaveBrowserAddsTheExtensionAndSaysWhenItReplacesAFile) {
    const std::filesystem::path dir = makeBrowsedFolder(home.path());
    h().context().document.startRecording();
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    h().context().sessionPath = (dir / "take").string();
    FileBrowser& b = h().context().fileBrowser;
    const auto saveRecordingAs = [&] {
        h().clickFileMenu("menu.file.save_recording_as");
        h().frame(2);
    };
    saveRecordingAs();
    EXPECT_EQ(b.folder, dir);
    EXPECT_EQ(b.text, "take");
    EXPECT_EQ(b.replaceNote, "");
    h().click("browser.ok");
    h().frame(2);
    EXPECT_EQ(loadSession(dir / "take.json").events.size(), 1u); // .json added to a bare name

    saveRecordingAs();
    EXPECT_EQ(b.text, "take.json");
    EXPECT_NE(b.replaceNote.find("replaces it"), std::string::npos);
    h().key(UiHarness::kEscape);
}

TEST(FileBrowserState, ARecentFolderIsLabelledWithItsParentSoFoldersOfOneNameDiffer) {
    EXPECT_EQ(recentFolderLabel("/models/Avocado/glTF"), "Avocado/glTF/");
    EXPECT_EQ(recentFolderLabel("/models/Duck/glTF"), "Duck/glTF/");
    EXPECT_EQ(recentFolderLabel("/models"), "/models/");
    EXPECT_EQ(recentFolderLabel("/"), "/");
}

TEST(FileBrowserState, ChoosingAnExportTypeChangesTheNamesExtensionToIt) {
    TempDir dir;
    writeText(dir / "scene.obj", "");
    FileBrowser b;
    b.open(BrowseFor::ExportScene, dir / "scene.glb", dir / "recent.json");
    EXPECT_EQ(b.text, "scene.glb");
    b.setType(2); // OBJ
    EXPECT_EQ(b.text, "scene.obj");
    EXPECT_NE(b.replaceNote.find("scene.obj exists"), std::string::npos) << b.replaceNote;
    b.setType(1); // glTF with a .bin
    EXPECT_EQ(b.text, "scene.gltf");
    EXPECT_EQ(b.replaceNote, "");
    EXPECT_EQ(b.submit(), dir / "scene.gltf");
    // A name of the chosen type already, or with an extension of no type here, stays as typed.
    b.text = "my.scene.v2";
    b.setType(0);
    EXPECT_EQ(b.text, "my.scene.v2");
    b.text = "plain";
    b.setType(2);
    EXPECT_EQ(b.submit(), dir / "plain.obj");
}

TEST(FileBrowserState, ABrokenRecentFileStartsOverAndAnUnreadableFolderKeepsTheOldOne) {
    TempDir dir;
    writeText(dir / "recent.json", "{\"format\": \"phong-recent\", \"version\": 1, \"files\": 3}");
    FileBrowser b;
    b.open(BrowseFor::Open, dir / "x.obj", dir / "recent.json");
    EXPECT_NE(b.problem.find("recent.json"), std::string::npos) << b.problem;
    EXPECT_TRUE(b.recent.files.empty());
    EXPECT_EQ(b.folder, dir.path());
    b.enter(dir / "no-such-folder");
    EXPECT_EQ(b.folder, dir.path());
    EXPECT_NE(b.problem.find("no-such-folder"), std::string::npos) << b.problem;

    RecentFiles recent;
    for (int i = 0; i < 14; ++i) recent.add(dir / ("f" + std::to_string(i) + ".obj"));
    recent.add(dir / "f3.obj"); // again: moves to the front, once
    EXPECT_EQ(recent.files.size(), RecentFiles::kLimit);
    EXPECT_EQ(recent.files.front(), dir / "f3.obj");
    EXPECT_EQ(recent.folders, std::vector<std::filesystem::path>{dir.path()});
    saveRecentFiles(dir / "again.json", recent);
    const RecentFiles read = loadRecentFiles(dir / "again.json");
    EXPECT_EQ(read.files, recent.files);
    EXPECT_EQ(read.folders, recent.folders);
}

// Ctrl+S saves the scene (File > Save): untitled, it asks where first; then it saves there.
// Ctrl+Shift+S asks again. The recording is not what Ctrl+S writes (File > Save recording is).
TEST_F(EditorUiTest, CtrlSSavesTheSceneAndCtrlShiftSAsksWhere) {
    h().context().document.startRecording();
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    h().key('S', /*ctrl=*/true);
    h().frame(2);
    EXPECT_EQ(h().context().fileBrowser.purpose.id, BrowseFor::SaveScene);
    h().type((home / "ctrl-s.json").string());
    h().key(UiHarness::kEnter);
    h().frame(2);
    ASSERT_TRUE(std::filesystem::exists(home / "ctrl-s.json"));
    const Session saved = loadSession(home / "ctrl-s.json");
    EXPECT_TRUE(saved.events.empty()) << "a scene file holds no events";
    EXPECT_EQ(saved.scene, h().scene());

    h().dragAcross("materials.default.ks", 0.2f, 0.45f);
    h().key('S', /*ctrl=*/true); // titled now: saved in place, no question
    h().frame(2);
    EXPECT_EQ(loadSession(home / "ctrl-s.json").scene, h().scene());
    h().key('S', /*ctrl=*/true, /*shift=*/true);
    h().frame(2);
    h().type((home / "as.json").string());
    h().key(UiHarness::kEnter);
    h().frame(2);
    EXPECT_TRUE(std::filesystem::exists(home / "as.json"));
    EXPECT_EQ(h().context().sceneFile.path, home / "as.json");
}

TEST_F(EditorUiTest, TheUiScaleSizesTheTextThePaddingAndTheColumnsWithIt) {
    const float before = ImGui::GetFontSize();
    const ImVec2 padding = ImGui::GetStyle().FramePadding, spacing = ImGui::GetStyle().ItemSpacing;
    const float buttonBefore = h().rect("lights.add").max.y - h().rect("lights.add").min.y;
    const float leftBefore = h().context().viewportRect.x;
    h().context().workspace.uiScale = 2.0f;
    h().frame(3);
    EXPECT_FLOAT_EQ(ImGui::GetFontSize(), before * 2.0f);
    EXPECT_FLOAT_EQ(ImGui::GetStyle().FramePadding.y, padding.y * 2.0f); // not the text alone
    EXPECT_FLOAT_EQ(ImGui::GetStyle().ItemSpacing.x, spacing.x * 2.0f);
    h().show(PanelId::Lighting); // the taller panels may share the column as tabs now
    EXPECT_NEAR(h().rect("lights.add").max.y - h().rect("lights.add").min.y, buttonBefore * 2.0f, 1.0f);
    EXPECT_GT(h().context().viewportRect.x, leftBefore); // the left column grew with the text
    EXPECT_EQ(windowsOver(h().context().viewportRect), "");
    h().context().workspace.uiScale = 1.0f; // and back, without drift
    h().frame(3);
    EXPECT_EQ(ImGui::GetStyle().FramePadding.y, padding.y);
    EXPECT_EQ(ImGui::GetStyle().ItemSpacing.x, spacing.x);
}

// --- seeing the equation: inspector, lobe, A/B compare, energy, solo ---

TEST_F(EditorUiTest, TheInspectorReadsTheHoveredPixelAndAgreesWithTheDrawnOneThenPinsAClick) {
    h().show(PanelId::Inspector);
    const UiRect& v = h().context().viewportRect;
    const ImVec2 onSphere(v.x + v.w * 0.5f + 20.0f, v.y + v.h * 0.5f - 15.0f); // the starter sphere, off its centre
    h().moveTo(onSphere);
    h().drawViewportAsWindow(); // as the window draws after the frame: the drawn pixel exists
    h().frame(2);
    EXPECT_TRUE(h().rects().count("inspector.pixel"));
    EXPECT_TRUE(h().rects().count("inspector.reference"));
    EXPECT_TRUE(h().rects().count("inspector.agrees")) << "the drawn pixel and the reference differ";
    EXPECT_FALSE(h().rects().count("inspector.differs"));
    EXPECT_TRUE(h().context().inspector.surface.hit);
    // Right of and above the centre, seen from +z: the point is at x > 0, y > 0 on the front.
    const glm::vec3 P = h().context().inspector.surface.position;
    EXPECT_GT(P.x, 0.05f);
    EXPECT_GT(P.y, 0.05f);
    EXPECT_GT(P.z, 0.5f);
    // A click pins the pixel: it stays shown with the mouse over a panel.
    h().clickAt(onSphere);
    h().moveTo(ImVec2(10.0f, v.y + 100.0f)); // over the left column
    h().frame();
    EXPECT_TRUE(h().context().inspector.pinned);
    EXPECT_TRUE(h().rects().count("inspector.reference"));
    // Pinned, it stays in the panel with the pointer over the viewport too; the hovered pixel is read beside it.
    h().moveTo(ImVec2(v.x + 8.0f, v.y + 8.0f));
    h().frame();
    EXPECT_TRUE(h().context().inspector.surface.hit);
    EXPECT_TRUE(h().rects().count("inspector.reference"));
    EXPECT_TRUE(h().rects().count("inspector.hovered"));
    // Unpinned, the hovered pixel is shown: off the model, background, no terms.
    h().context().inspector.pinned = false;
    h().frame(2);
    EXPECT_FALSE(h().context().inspector.surface.hit);
    EXPECT_FALSE(h().rects().count("inspector.reference"));
}

// The legend ran off the panel's right edge and the angles were written over the curves.
TEST_F(EditorUiTest, TheLobeTabsLegendIsNeverCutAndItsAnglesStayOffTheCurves) {
    for (const float scale : {1.0f, 1.5f})
        for (const ImVec2 size : {ImVec2(UiHarness::kWidth, UiHarness::kHeight), ImVec2(800.0f, 600.0f)}) {
            SCOPED_TRACE(testing::Message() << size.x << "x" << size.y << " at " << scale);
            c().workspace.uiScale = scale;
            h().resize(size);
            h().show(PanelId::Lobe);
            h().frame(3);
            const WidgetRect polar = h().rect("lobe.polar"), cartesian = h().rect("lobe.cartesian"), lobe3d = h().rect("lobe.3d");
            for (const char* entry : {"lobe.legend.phong", "lobe.legend.blinn", "lobe.legend.help"}) {
                const WidgetRect r = h().rect(entry);
                EXPECT_LE(r.max.x, lobe3d.max.x + 1.0f) << entry << " is cut at the panel's edge";
                EXPECT_LE(r.max.y, polar.min.y) << entry << " is over a plot";
            }
            EXPECT_GE(h().rect("lobe.cartesian.ticks").min.y, cartesian.max.y) << "the angles are over the curves";
        }
}

TEST_F(EditorUiTest, TheLobePanelFollowsTheIncidenceSetByDraggingTheLight) {
    h().show(PanelId::Lobe);
    h().frame();
    ASSERT_EQ(h().context().lobe.phong.size(), 181u);
    EXPECT_TRUE(h().rects().count("lobe.3d"));
    ASSERT_EQ(h().context().lobe.phong3d.size(), static_cast<std::size_t>(kLobe3dRings * kLobe3dSegments));
    const WidgetRect polar = h().rect("lobe.polar");
    const ImVec2 origin((polar.min.x + polar.max.x) * 0.5f, polar.max.y - 4.0f);
    // Drag the light to 30 degrees from the normal, on the left.
    const float r = (polar.max.y - polar.min.y) * 0.6f;
    h().drag(ImVec2(origin.x - 5.0f, origin.y - 50.0f), ImVec2(origin.x - r * 0.5f, origin.y - r * 0.8660254f));
    EXPECT_NEAR(h().context().lobe.incidenceDeg, 30.0f, 1.0f);
    h().frame();
    // Phong's peak is now at the mirror angle, +30.
    const auto& phong = h().context().lobe.phong;
    const auto peak = std::max_element(phong.begin(), phong.end(),
                                       [](const LobeSample& a, const LobeSample& b) { return a.intensity.r < b.intensity.r; });
    EXPECT_NEAR(peak->thetaDeg, 30, 1);
    // In 3D, the longest direction is the mirror direction too: at 30 degrees, on the +x side.
    const auto& lobe3d = h().context().lobe.phong3d;
    const glm::vec3 longest = *std::max_element(lobe3d.begin(), lobe3d.end(),
                                                [](glm::vec3 a, glm::vec3 b) { return glm::length(a) < glm::length(b); });
    EXPECT_NEAR(glm::degrees(std::atan2(longest.x, longest.z)), 30.0f, 5.0f);
    EXPECT_EQ(h().context().document.history().cursor(), 0u);
}

TEST_F(EditorUiTest, HoldingAsAShowsASplitThatSwapsAsOneStepAndADifferenceView) {
    h().show(PanelId::View);
    h().click("compare.hold");
    ASSERT_TRUE(h().context().compare.holding);
    h().context().execute(std::make_unique<SetPropertyCommand>(materialPath("default", "Od"), toJson(glm::vec3(0.1f, 0.2f, 0.9f))));
    h().frame();
    const Image split = h().drawViewportAsWindow();
    const int column = static_cast<int>(std::lround(0.5f * static_cast<float>(split.width)));
    // The sphere's left half is A's red, its right half the current blue.
    const std::uint8_t* left = split.pixel(column - 25, split.height / 2);
    const std::uint8_t* right = split.pixel(column + 25, split.height / 2);
    EXPECT_GT(left[0], left[2]);
    EXPECT_GT(right[2], right[0]);
    const std::uint8_t* divider = split.pixel(column, 5);
    EXPECT_EQ(divider[0], 255);
    // Dragging the line in the viewport moves the split, with no undo step.
    const UiRect& v = h().context().viewportRect;
    const std::size_t steps = h().context().document.history().cursor();
    h().drag(ImVec2(v.x + v.w * 0.5f, v.y + 20.0f), ImVec2(v.x + v.w * 0.25f, v.y + 20.0f));
    EXPECT_NEAR(h().context().compare.split, 0.25f, 0.02f);
    EXPECT_EQ(h().context().document.history().cursor(), steps);
    // Swap: the scene takes A's material in one step, and A the current one.
    h().click("compare.swap");
    EXPECT_EQ(h().scene().material().Od, starterScene().material().Od);
    EXPECT_EQ(h().context().compare.held.material().Od, glm::vec3(0.1f, 0.2f, 0.9f));
    EXPECT_EQ(h().context().document.history().cursor(), steps + 1);
    // The difference view: black where A and B agree (the background), bright on the sphere.
    h().click("compare.difference");
    h().frame();
    const Image difference = h().drawViewportAsWindow();
    const std::uint8_t* corner = difference.pixel(3, 3);
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 0);
    const std::uint8_t* centre = difference.pixel(difference.width / 2, difference.height / 2);
    EXPECT_GT(centre[0], 200);
    // A is seen and lit as the current state is: the camera and the lights follow it.
    Camera moved = h().scene().camera;
    moved.eye = glm::vec3(1.0f, 2.0f, 4.0f);
    h().context().execute(std::make_unique<SetPropertyCommand>("camera", toJson(moved)));
    h().context().execute(std::make_unique<SetPropertyCommand>("lights.key.position", toJson(glm::vec3(-2.0f, 1.0f, 3.0f))));
    h().frame();
    EXPECT_EQ(h().context().compare.held.camera, h().scene().camera);
    EXPECT_EQ(h().context().compare.held.lights, h().scene().lights);
    // Shading models compare the same way: A keeps Phong while the current state turns Gouraud,
    // and the two halves of the split differ.
    h().click("compare.difference"); // back to the split
    h().click("compare.hold");
    h().context().execute(std::make_unique<SetPropertyCommand>("shading", "gouraud"));
    h().frame();
    EXPECT_EQ(h().context().compare.held.shading, ShadingModel::Phong);
    h().context().compare.split = 1.0f; // all A
    const Image allA = h().drawViewportAsWindow();
    h().context().compare.split = 0.0f; // all current
    const Image allB = h().drawViewportAsWindow();
    EXPECT_NE(allA.rgb, allB.rgb);
    h().click("compare.swap");
    EXPECT_EQ(h().scene().shading, ShadingModel::Phong);
    EXPECT_EQ(h().context().compare.held.shading, ShadingModel::Gouraud);
    h().click("compare.stop");
    EXPECT_FALSE(h().context().compare.holding);
}

// The first start warned "reflects more light than it receives" on its own material, and showed
// it on a linear display: a new scene is plausible and displayed as modern viewers display.
TEST_F(EditorUiTest, TheFirstStartsMaterialIsPlausibleAndShownInSrgbWithAToneMap) {
    const Scene& scene = h().scene();
    EXPECT_EQ(scene.output, OutputEncoding::Srgb);
    EXPECT_EQ(scene.toneMap, ToneMap::Neutral);
    EXPECT_TRUE(scene.normalizeEnergy);
    h().show(PanelId::Material);
    h().frame(2);
    EXPECT_TRUE(h().rects().count("material.albedo"));
    EXPECT_FALSE(h().rects().count("material.energy_warning")) << "reflects " << h().context().energy.atNormal.r;
    EXPECT_LE(h().context().energy.atNormal.r, 1.0f);
    // The red looks as red as it did on a linear display: the sRGB colour it was shown as.
    const glm::vec3 shown = encodeOutput(OutputEncoding::Srgb, scene.material().Od);
    EXPECT_NEAR(shown.r, Material{}.Od.r, 1e-3f);
    EXPECT_NEAR(shown.g, Material{}.Od.g, 1e-3f);
    // File > New gives the same scene.
    c().execute(std::make_unique<SetPropertyCommand>("tone_map", "agx"));
    h().clickFileMenu("menu.file.new");
    EXPECT_EQ(h().scene(), starterScene());
}

TEST_F(EditorUiTest, TheMaterialPanelShowsTheAlbedoAndNormalisingIsAnUndoableSceneEdit) {
    startFromTheSeedsEquation();
    h().show(PanelId::Material);
    h().frame();
    EXPECT_TRUE(h().rects().count("material.albedo"));
    EXPECT_TRUE(h().rects().count("material.energy_warning")); // the seed's equation: pi kd Od
    const Material& m = h().scene().material();
    EXPECT_NEAR(h().context().energy.atNormal.r, directionalAlbedo(m, ShadingModel::Phong, false, 0.0f).r, 1e-6f);
    h().show(PanelId::Lighting); // a scene setting: it sits with the lights
    h().click("normalize_energy");
    EXPECT_TRUE(h().scene().normalizeEnergy);
    h().show(PanelId::Material);
    h().frame();
    // Normalised, the lobes return kd Od + ks Os at normal incidence: the new scene's 0.8 * 0.604
    // + 0.5 is under 1 (a default must be plausible), a ks of 0.6 is over it.
    EXPECT_NEAR(h().context().energy.atNormal.r, m.kd * m.Od.r + m.ks * m.Os.r, 1e-3f);
    EXPECT_FALSE(h().rects().count("material.energy_warning"));
    h().context().execute(std::make_unique<SetPropertyCommand>(materialPath("default", "ks"), 0.6));
    h().frame();
    EXPECT_TRUE(h().rects().count("material.energy_warning"));
    h().context().execute(std::make_unique<SetPropertyCommand>(materialPath("default", "ks"), 0.2));
    h().frame();
    EXPECT_LT(h().context().energy.atNormal.r, 1.0f);
    EXPECT_FALSE(h().rects().count("material.energy_warning"));
    for (int step = 0; step < 3; ++step) h().context().document.undo(); // ks twice, then the normalisation
    EXPECT_FALSE(h().scene().normalizeEnergy);
}

TEST_F(EditorUiTest, ALightsSoloShowsItAloneInTheViewport) {
    h().show(PanelId::Lighting);
    h().click("lights.add"); // selected and open: its fields are drawn
    h().frame();
    const std::string id = h().scene().lights.back().id;
    const Image all = h().drawViewportAsWindow();
    h().click("lights." + id + ".solo");
    EXPECT_EQ(h().context().viewport.soloLight, static_cast<int>(h().scene().lights.size()) - 1);
    EXPECT_EQ(h().context().document.history().cursor(), 1u); // the add; solo is a view setting
    const Image solo = h().drawViewportAsWindow();
    EXPECT_NE(all.rgb, solo.rgb);
    h().click("lights." + id + ".solo");
    EXPECT_EQ(h().context().viewport.soloLight, -1);
}

TEST_F(EditorUiTest, ALightRigIsAppliedFromThePanelOrWithLAndUndoneInOneStep) {
    h().show(PanelId::Lighting);
    h().frame();
    const Scene before = h().scene();
    const std::size_t steps = h().context().document.history().cursor();
    h().scrollIntoView("rigs.three-point");
    h().click("rigs.three-point");
    EXPECT_EQ(h().scene().lights, findBuiltinLightRig("three-point")->lights);
    EXPECT_EQ(h().context().document.history().cursor(), steps + 1) << "one undo step";
    const Image threePoint = h().drawViewportAsWindow();
    // L: the next built-in rig, studio.
    h().key('L');
    h().frame();
    EXPECT_EQ(h().scene().lights, findBuiltinLightRig("studio")->lights);
    EXPECT_NE(h().drawViewportAsWindow().rgb, threePoint.rgb);
    h().key(UiHarness::kZ, true);
    h().frame();
    EXPECT_EQ(h().scene().lights, findBuiltinLightRig("three-point")->lights);
    h().key(UiHarness::kZ, true);
    h().frame();
    EXPECT_EQ(h().scene().lights, before.lights);
    EXPECT_EQ(h().scene().ambient, before.ambient);
    // Save as rig writes a phong-lights file the panel then offers.
    h().click("rigs.save");
    h().frame();
    EXPECT_TRUE(std::filesystem::exists(h().context().paths.lightRigs() / "my_lights.json"));
    ASSERT_EQ(h().context().userLightRigs.size(), 1u);
    EXPECT_EQ(h().context().userLightRigs[0].lights, before.lights);
}

// --- matching a reference ---

TEST_F(EditorUiTest, TheFitPanelFitsTheSelectedMaterialToAReferenceAsOneUndoableEdit) {
    // A reference of this very view with another material, as another tool might have rendered it.
    Material truth;
    truth.Od = {0.2f, 0.5f, 0.9f}, truth.Os = {1.0f, 0.9f, 0.6f}, truth.kd = 0.7f, truth.ks = 0.6f, truth.n = 120.0f;
    const Material before = h().scene().material();
    h().context().execute(std::make_unique<SetPropertyCommand>(materialPath("default"), toJson(truth)));
    Image reference;
    h().renderScene(240, 180, 0, DrawOptions{}, reference);
    writePng(home.path() / "reference.png", reference);
    h().context().document.undo();
    ASSERT_EQ(h().scene().material(), before);

    h().show(PanelId::Fit);
    h().context().fit.referencePath = (home.path() / "missing.png").string();
    h().frame();
    h().click("fit.start");
    EXPECT_NE(h().context().fit.problem.find("missing.png"), std::string::npos) << h().context().fit.problem;

    h().context().fit.referencePath = (home.path() / "reference.png").string();
    h().frame();
    const std::size_t steps = h().context().document.history().cursor();
    h().click("fit.start");
    EXPECT_TRUE(h().context().fit.problem.empty()) << h().context().fit.problem;
    // A bound against a hang, not a speed check (ASan on a loaded machine is slow).
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while ((h().context().fit.running || h().context().fit.appliedFit == 0) && std::chrono::steady_clock::now() < giveUp) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        h().frame();
    }
    ASSERT_EQ(h().context().fit.appliedFit, 1u) << "the fit did not finish";
    const Material& fitted = h().scene().material();
    EXPECT_NEAR(fitted.n, truth.n, truth.n * 0.05f);
    EXPECT_NEAR(fitted.kd * fitted.Od.b, truth.kd * truth.Od.b, 0.02f);
    EXPECT_NEAR(fitted.ks * fitted.Os.b, truth.ks * truth.Os.b, 0.03f);
    EXPECT_EQ(h().context().document.history().cursor(), steps + 1);
    h().frame();
    EXPECT_TRUE(h().rects().count("fit.result"));
    EXPECT_LE(h().context().services->fitStatus().result.rmse, 1.0);
    h().context().document.undo();
    EXPECT_EQ(h().scene().material(), before);
}

TEST_F(EditorUiTest, TheMaterialMenuCopiesTheEditedMaterialAsGlslAndMtl) {
    h().context().execute(std::make_unique<SetPropertyCommand>("materials.default.n", 77.0));
    h().frame();
    h().click("menu.material");
    h().frame();
    h().click("menu.material.copy_glsl");
    const std::string glsl = ImGui::GetClipboardText() ? ImGui::GetClipboardText() : "";
    EXPECT_EQ(glsl, materialToGlsl(h().scene().material(), h().scene()));
    EXPECT_NE(glsl.find("const float n = 77.0;"), std::string::npos) << glsl;
    ASSERT_FALSE(h().context().messages.empty());
    EXPECT_EQ(h().context().messages.back().text, "Copied material \"" + h().scene().material().name + "\" as GLSL to the clipboard");
    h().click("menu.material");
    h().frame();
    h().click("menu.material.copy_mtl");
    const std::string mtl = ImGui::GetClipboardText() ? ImGui::GetClipboardText() : "";
    EXPECT_NE(mtl.find("Ns 77"), std::string::npos) << mtl;
    EXPECT_EQ(h().context().document.history().size(), 1u) << "copying is no edit";
}

// File > Export through the browser, and what it wrote opened again with File > Open: the
// glTF round trip a user makes, with each step's message, one undo step for the open.
TEST_F(EditorUiTest, FileExportWritesAGlbAndOpeningItBringsTheSameModelBackInOneUndoStep) {
    h().context().execute(std::make_unique<SetPropertyCommand>("materials.default.n", 77.0));
    h().context().execute(std::make_unique<SetPropertyCommand>("lights.key.kind", "spot"));
    const Scene exported = h().scene();
    h().context().exportPath = (home / "scene").string();
    h().clickFileMenu("menu.file.export");
    h().frame(2);
    FileBrowser& b = h().context().fileBrowser;
    EXPECT_EQ(b.text, "scene");
    h().click("browser.ok");
    h().frame(2);
    const std::filesystem::path glb = home / "scene.glb"; // the first type's extension on a bare name
    ASSERT_TRUE(std::filesystem::exists(glb));
    ASSERT_FALSE(h().context().messages.empty());
    EXPECT_EQ(h().context().messages.front().text.rfind("Exported " + glb.string() + " (1 part, ", 0), 0u)
        << h().context().messages.front().text;

    // A primitive scene in between, then the export opened as a model.
    openPrimitive(h().context(), Primitive::Torus);
    h().frame();
    const std::size_t undoSteps = h().context().document.history().size();
    openFile(h().context(), glb);
    h().frame(2);
    const Scene& opened = h().scene();
    ASSERT_TRUE(opened.model.isFile());
    EXPECT_EQ(opened.model.filePath, glb.string());
    EXPECT_EQ(h().context().document.history().size(), undoSteps + 1) << "opening is one undo step";
    const MeshData* mesh = h().context().meshes.find(opened.model);
    ASSERT_TRUE(mesh);
    ASSERT_EQ(mesh->parts.size(), 1u);
    EXPECT_EQ(mesh->parts[0].name, "sphere");
    const Material& back = opened.material(opened.materialIdForPart(mesh->parts[0].name, mesh->parts[0].material));
    EXPECT_NEAR(back.n, 77.0f, 0.01f);
    const Material& original = exported.material();
    EXPECT_NEAR(back.kd * back.Od.r, original.kd * original.Od.r, 1e-5f);
    // The file's lights came with it, where the file put them relative to the model (a file's
    // model is fitted into the unit sphere, its lights with it), not moved by the framing.
    ASSERT_EQ(opened.lights.size(), exported.lights.size());
    EXPECT_EQ(opened.lights[0].kind, LightKind::Spot);
    const glm::mat4 fitted = modelNormalization(opened.model, mesh->bounds);
    EXPECT_NEAR(glm::distance(opened.lights[0].position, glm::vec3(fitted * glm::vec4(exported.lights[0].position, 1.0f))), 0.0f,
                1e-4f);
    EXPECT_NE(h().context().messages.back().text.find(std::to_string(exported.lights.size()) + " lights"), std::string::npos)
        << h().context().messages.back().text;
    h().context().document.undo();
    EXPECT_EQ(h().scene().model.primitive, Primitive::Torus);
    EXPECT_FALSE(h().scene().model.isFile());
}

TEST_F(EditorUiTest, TheMaterialMenuCopiesTheMaterialAsThreeJsJson) {
    h().context().execute(std::make_unique<SetPropertyCommand>("materials.default.n", 64.0));
    h().frame();
    h().click("menu.material");
    h().frame();
    h().click("menu.material.copy_three");
    const std::string text = ImGui::GetClipboardText() ? ImGui::GetClipboardText() : "";
    EXPECT_EQ(text, materialToThreeJson(h().scene().material()).json.dump(2));
    EXPECT_NE(text.find("\"type\": \"MeshPhongMaterial\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"shininess\": 64.0"), std::string::npos) << text;
    bool said = false;
    for (const Message& m : h().context().messages)
        said = said || m.text == "Copied material \"" + h().scene().material().name + "\" as three.js JSON to the clipboard";
    EXPECT_TRUE(said);
}

// --- measured materials ---

TEST_F(EditorUiTest, AMeasuredPresetTurnsOnWhatItWasFittedWithInOneUndoStepOrSaysWhatDiffers) {
    startFromTheSeedsEquation();
    h().show(PanelId::Presets);
    h().click("presets.measured"); // the group's header: closed at first
    h().frame(2);
    const std::string tile = "measured.blue-metallic-paint (Blinn-Phong fit)";
    h().click(tile);
    h().frame(2);
    EXPECT_EQ(h().scene().material().name, "Default") << "applied before the question was answered";
    h().click("presets.fitted.turn_on");
    h().frame();
    EXPECT_EQ(h().scene().material().name, "blue-metallic-paint (Blinn-Phong fit)");
    EXPECT_TRUE(h().scene().normalizeEnergy);
    EXPECT_EQ(h().scene().shading, ShadingModel::BlinnPhong);
    h().key(UiHarness::kZ, true); // one step undoes all three
    h().frame();
    EXPECT_EQ(h().scene().material().name, "Default");
    EXPECT_FALSE(h().scene().normalizeEnergy);
    EXPECT_EQ(h().scene().shading, ShadingModel::Phong);

    // Or lit as the tiles are (pi times brighter), in the same one step.
    const Scene before = h().scene();
    h().click(tile);
    h().frame(2);
    h().click("presets.fitted.light_as_tiles");
    h().frame();
    EXPECT_TRUE(h().scene().normalizeEnergy);
    EXPECT_NEAR(h().scene().lights[0].ld.r, before.lights[0].ld.r * 3.14159265f, 1e-4f);
    h().key(UiHarness::kZ, true);
    h().frame();
    EXPECT_EQ(h().scene(), before);

    // Applied alone, it says what will look different.
    h().click(tile);
    h().frame(2);
    h().click("presets.fitted.apply_only");
    h().frame();
    EXPECT_EQ(h().scene().material().name, "blue-metallic-paint (Blinn-Phong fit)");
    EXPECT_FALSE(h().scene().normalizeEnergy);
    ASSERT_FALSE(h().context().messages.empty());
    EXPECT_NE(h().context().messages.back().text.find("without energy normalisation its diffuse term shows 3.14 times"), std::string::npos)
        << h().context().messages.back().text;

    // With its look already on, a click applies it at once.
    h().context().execute(std::make_unique<SetPropertyCommand>("normalize_energy", Json(true)));
    h().context().execute(std::make_unique<SetPropertyCommand>("shading", Json("blinn-phong")));
    h().click("presets.measured.phong");
    h().frame();
    h().click("presets.measured.blinn_phong");
    h().frame();
    h().click("measured.gold-metallic-paint (Blinn-Phong fit)");
    h().frame();
    EXPECT_EQ(h().scene().material().name, "gold-metallic-paint (Blinn-Phong fit)");
}

TEST_F(EditorUiTest, AMaterialDrawnFromAMeasurementIsComparedWithItsFitSideBySide) {
    startFromTheSeedsEquation();
    h().show(PanelId::Material);
    h().frame(2);
    const Image before = h().drawViewportAsWindow();
    h().click("material.measured");
    h().frame();
    h().click("material.measured.alum-bronze"); // near the top of the list: in the combo's view
    h().frame(2);
    const Material& m = h().scene().material();
    EXPECT_EQ(m.measured, "alum-bronze");
    EXPECT_LT(m.ka, 0.5f); // the bronze's albedo along the normal
    EXPECT_GT(m.Oa.r, m.Oa.b); // and its colour
    const Image measured = h().drawViewportAsWindow();
    EXPECT_NE(measured.rgb, before.rgb);

    h().click("material.measured.compare");
    h().frame(2);
    EXPECT_TRUE(h().context().compare.holding);
    EXPECT_EQ(h().context().compare.held.material().measured, "alum-bronze");
    EXPECT_TRUE(h().scene().material().measured.empty());
    EXPECT_EQ(h().scene().material().name, "alum-bronze (Phong fit)"); // the scene's shading was Phong
    EXPECT_TRUE(h().scene().normalizeEnergy);
    const Image split = h().drawViewportAsWindow();
    EXPECT_NE(split.rgb, measured.rgb);
    // The directional albedo of both: the fit's, and A's measurement's beside it.
    h().show(PanelId::Material);
    h().frame(2);
    EXPECT_EQ(h().context().energy.heldMeasured, "alum-bronze");
    EXPECT_GT(h().context().energy.heldAtNormal.r, 0.01f);
    EXPECT_GT(h().rect("material.albedo.held").max.x, 0.0f);
    // The Lobe panel draws A's measurement over the fit's lobes, and their image slices.
    h().show(PanelId::Lobe);
    h().frame(2);
    EXPECT_EQ(h().context().lobe.measuredSource, "alum-bronze");
    ASSERT_EQ(h().context().lobe.measured.size(), 181u);
    EXPECT_GT(h().context().lobe.measured[90 + 45].intensity.r, h().context().lobe.measured[90 - 45].intensity.r); // the mirror side
    EXPECT_GT(h().rect("lobe.slices").max.x - h().rect("lobe.slices").min.x, 30.0f);
    EXPECT_GT(h().rect("lobe.slices.axes").min.y, h().rect("lobe.slices").min.y + 30.0f) << "the slices' axes are named under them";
    EXPECT_EQ(h().context().lobe.slice.size, 45);
    h().key(UiHarness::kZ, true); // the fit and its look, one step
    h().frame();
    EXPECT_EQ(h().scene().material().measured, "alum-bronze");
    EXPECT_FALSE(h().scene().normalizeEnergy);
}
