// The flows of daily use that once lost work (issue 35), driven end to end as a user takes them:
// record, save, play back, record again, quit; a scene saved as a document, changed, closed and
// opened again; File > New and opening one model after another.
#include "file_actions.h"
#include "render/gl_test.h"
#include "scene_file.h"
#include "ui_harness.h"

#include <imgui_internal.h>

#include "phong/core/json_place.h"
#include "phong/core/light_rig.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"
#include "phong/core/session.h"

using namespace phong;
using phong::test::TempDir;
using phong::test::UiHarness;
using phong::test::writeText;

namespace {

class DocumentUiTest : public phong::test::UiTest {
protected:

    void quitAndAnswer(const std::string& answer) {
        h().key('Q', /*ctrl=*/true);
        h().frame(2);
        ASSERT_EQ(c().pending.kind, Confirmation::Kind::QuitWithUnsavedWork);
        h().click(answer);
        h().frame();
    }
    bool warned(std::string_view text) const {
        for (const Message& m : harness->context().messages)
            if (m.level != Message::Level::Info && m.text.find(text) != std::string::npos) return true;
        return false;
    }
};

std::size_t snapshots(const Session& s) {
    std::size_t n = 0;
    for (const SessionEvent& e : s.events) n += e.kind == SessionEvent::Kind::Snapshot ? 1 : 0;
    return n;
}

// A textured model as the McGuire teapot is: its MTL names the material "default" and maps it.
std::filesystem::path writeTexturedTeapot(const TempDir& dir) {
    writeText(dir / "default.mtl", "newmtl default\nKa 1 1 1\nKd 1 1 1\nKs 0.2 0.2 0.2\nmap_Kd default.ppm\n");
    writeText(dir / "default.ppm", "P3\n2 2\n255\n255 0 0 0 255 0 0 0 255 255 255 255\n");
    writeText(dir / "teapot.obj", "mtllib default.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                  "vn 0 0 1\nusemtl default\nf 1/1/1 2/2/1 3/3/1\n");
    return dir / "teapot.obj";
}

} // namespace

// The report: record 5 events and 2 snapshots, save to s.json, open s.json for playback, Record,
// L once, Ctrl+Q > Save and quit. s.json was left holding 1 event.
TEST_F(DocumentUiTest, ARecordingSavedThenPlayedBackIsNeverOverwrittenByTheNextRecording) {
    const std::filesystem::path s = home / "s.json";
    h().show(PanelId::Session);
    h().frame();
    h().click("session.record");
    for (int i = 0; i < 5; ++i) {
        c().execute(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.1 + 0.1 * i));
        if (i == 1 || i == 3) {
            h().replaceText("session.snapshot_name", "snap-" + std::to_string(i));
            h().click("session.add_snapshot");
        }
    }
    h().click("session.record"); // Stop
    h().replaceText("session.path", s.string());
    h().click("session.save");
    h().frame(2);
    ASSERT_EQ(loadSession(s).events.size(), 7u);

    h().replaceText("session.playback_path", s.string());
    h().click("session.open");
    h().frame(2);
    if (c().pending.kind == Confirmation::Kind::ReplaceSceneWithPlayback) h().click("confirm.yes");
    ASSERT_NE(c().playback.player, nullptr);
    h().click("session.record");
    h().frame();
    EXPECT_NE(c().sessionPath, s.string()) << "a new recording's save target is the file just played back";
    // L applies the next built-in rig; the first may be the lights there are already (no step).
    for (int i = 0; i < 3 && c().document.recording().events.empty(); ++i) {
        h().key('L');
        h().frame();
    }
    ASSERT_EQ(c().document.recording().events.size(), 1u);
    quitAndAnswer("confirm.save");
    EXPECT_TRUE(c().quitConfirmed);

    const Session kept = loadSession(s);
    EXPECT_EQ(kept.events.size(), 7u) << "the played-back session was overwritten";
    EXPECT_EQ(snapshots(kept), 2u);
    const Session next = loadSession(c().sessionPath);
    EXPECT_EQ(next.events.size(), 1u);
    // The file holds exactly the recording: nothing is unsaved now.
    EXPECT_EQ(c().unsavedWork().recordingEvents, 0u);
}

TEST_F(DocumentUiTest, SavingANewRecordingOverTheSessionPlayedBackAsksNamingIt) {
    const std::filesystem::path s = home / "s.json";
    c().document.startRecording();
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.3));
    saveRecording(c(), s);
    ASSERT_EQ(loadSession(s).events.size(), 1u);
    openSession(c(), s, /*confirmed=*/true);
    ASSERT_NE(c().playback.player, nullptr);

    // The same recording saved again to the file it was saved to, while that file is the one
    // played back: still a question, since the file is open for playback.
    saveRecording(c(), s);
    EXPECT_EQ(c().pending.kind, Confirmation::Kind::OverwriteSession);
    c().pending = Confirmation{};

    c().document.startRecording(); // a new recording over the same name, typed by the user
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.ks", 0.7));
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.ks", 0.8));
    h().show(PanelId::Session);
    h().replaceText("session.path", s.string());
    h().click("session.save");
    h().frame(2);
    ASSERT_EQ(c().pending.kind, Confirmation::Kind::OverwriteSession);
    EXPECT_EQ(c().pending.file, s);
    h().click("confirm.cancel");
    EXPECT_EQ(loadSession(s).events.size(), 1u);
}

// After Save, a view change (not recorded: the recording is stopped) made the quit dialog call the
// saved recording "not saved".
TEST_F(DocumentUiTest, ASavedRecordingStaysSavedWhateverHappensOutsideIt) {
    c().document.startRecording();
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.3));
    c().document.stopRecording();
    saveRecording(c(), home / "take.json");
    ASSERT_EQ(c().unsavedWork().recordingEvents, 0u);
    const ImVec2 at = h().openViewportPoint();
    h().drag(at, ImVec2(at.x + 40.0f, at.y)); // orbit
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.ks", 0.1));
    EXPECT_NE(c().document.revision(), 0u);
    EXPECT_EQ(c().unsavedWork().recordingEvents, 0u);
    c().requestQuit();
    EXPECT_TRUE(c().quitConfirmed);

    // A new recording is not what that file holds: saving it there asks.
    c().quitConfirmed = false;
    c().document.startRecording();
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.6));
    saveRecording(c(), home / "take.json");
    EXPECT_EQ(c().pending.kind, Confirmation::Kind::OverwriteSession);
    EXPECT_EQ(loadSession(home / "take.json").events.size(), 1u);
}

// A document: Save as, the title and its mark, undo back to unmodified, a question before New
// throws changes away, and File > Open (what a drop on the window and the command line call)
// bringing exactly the saved scene back, with its own entry in Open recent.
TEST_F(DocumentUiTest, ASceneIsSavedAsOneFileAndOpensAgainExactly) {
    const std::filesystem::path model = writeTexturedTeapot(home);
    openFile(c(), model);
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.n", 77.0));
    c().execute(std::make_unique<SetPropertyCommand>("transform.scale", 1.5));
    c().execute(std::make_unique<SetPropertyCommand>("shading", "blinn-phong"));
    EXPECT_EQ(windowTitle(c()), "untitled* - Phong material editor");

    const std::filesystem::path file = home / "work" / "my scene.json";
    std::filesystem::create_directories(file.parent_path());
    h().key('S', /*ctrl=*/true);
    h().frame(2);
    EXPECT_EQ(c().fileBrowser.folder, home.path()) << "Save as starts beside the model";
    EXPECT_EQ(c().fileBrowser.text, "scene.json");
    h().type(file.string());
    h().key(UiHarness::kEnter);
    h().frame(2);
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_EQ(windowTitle(c()), "my scene.json - Phong material editor");
    const Scene saved = h().scene();
    EXPECT_EQ(loadSession(file).scene, saved);
    // Its model and map are named relative to the file, so the folder can move as a whole.
    const Json json = readJsonFile(file);
    EXPECT_EQ(json["scene"]["model"]["obj"], "../teapot.obj");

    c().execute(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.2));
    EXPECT_EQ(windowTitle(c()), "my scene.json* - Phong material editor");
    c().document.undo();
    EXPECT_EQ(windowTitle(c()), "my scene.json - Phong material editor") << "undone to what the file holds";
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.2));

    // New with changes the file lacks: asked; Cancel keeps everything.
    h().key('N', /*ctrl=*/true);
    h().frame(2);
    ASSERT_EQ(c().pending.kind, Confirmation::Kind::CloseUnsavedScene);
    h().click("confirm.cancel");
    EXPECT_FLOAT_EQ(h().scene().material().kd, 0.2f);
    EXPECT_EQ(c().sceneFile.path, file);
    // Quitting asks too, naming the file.
    c().requestQuit();
    EXPECT_FALSE(c().quitConfirmed);
    EXPECT_EQ(c().unsavedWork().sceneFile, file);
    c().pending = Confirmation{};
    // Discard: the starter scene, untitled.
    h().key('N', /*ctrl=*/true);
    h().frame(2);
    h().click("confirm.yes");
    EXPECT_EQ(h().scene(), starterScene());
    EXPECT_EQ(windowTitle(c()), "untitled - Phong material editor");

    openFile(c(), file);
    EXPECT_EQ(h().scene(), saved);
    EXPECT_EQ(c().sceneFile.path, file);
    EXPECT_EQ(c().document.history().size(), 0u);
    EXPECT_EQ(c().playback.player, nullptr) << "a scene file opened as a playback";
    const RecentFiles recent = loadRecentFiles(c().paths.recentFiles());
    ASSERT_FALSE(recent.files.empty());
    EXPECT_EQ(recent.files.front(), file);
    h().clickFileMenu("menu.file.recent");
    h().frame();
    h().rect("menu.file.recent.my scene.json"); // listed
}

TEST_F(DocumentUiTest, OpeningASceneFileWhoseModelIsGoneKeepsTheSceneAndSaysWhichFile) {
    const std::filesystem::path model = writeTexturedTeapot(home);
    openFile(c(), model);
    saveSceneAs(c(), home / "s.json");
    std::filesystem::remove(model);
    newScene(c());
    const Scene before = h().scene();
    openFile(c(), home / "s.json");
    EXPECT_EQ(h().scene(), before);
    EXPECT_TRUE(c().sceneFile.path.empty());
    bool named = false;
    for (const Message& m : c().messages) named = named || (m.level == Message::Level::Error && m.text.find("teapot.obj") != std::string::npos);
    EXPECT_TRUE(named);
}

// After the McGuire teapot, File > New showed a sphere whose default material kept the teapot's
// map_Kd, and it followed every later model with a warning about missing texture coordinates.
TEST_F(DocumentUiTest, FileNewIsNewAndTheNextModelGetsNothingOfThePrevious) {
    const std::filesystem::path teapot = writeTexturedTeapot(home);
    openFile(c(), teapot);
    ASSERT_TRUE(h().scene().material().maps[MapSlot::Diffuse]);
    h().clickFileMenu("menu.file.new");
    h().frame(2);
    EXPECT_EQ(h().scene(), starterScene());
    EXPECT_FALSE(h().scene().material().maps[MapSlot::Diffuse]);
    c().document.undo(); // New is one step
    EXPECT_TRUE(h().scene().material().maps[MapSlot::Diffuse]);

    writeText(home / "plain.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
    c().messages.clear();
    openFile(c(), home / "plain.obj");
    h().frame(3);
    EXPECT_FALSE(h().scene().material().maps[MapSlot::Diffuse]) << "the teapot's map followed the next model";
    EXPECT_FALSE(warned("texture coordinates"));
    openPrimitive(c(), Primitive::Cube);
    EXPECT_FALSE(h().scene().material().maps[MapSlot::Diffuse]);
}

// The headlight rig drew its marker at the eye, so the viewport turned white; a click there
// picked it. A headlight has no marker in the view; its row in the Lighting panel says so.
TEST_F(DocumentUiTest, AHeadlightHasNoMarkerInTheViewAndTickingItKeepsALightInPlace) {
    ASSERT_TRUE(c().viewport.lightMarkers);
    const LightRig* rig = findBuiltinLightRig("headlight");
    ASSERT_NE(rig, nullptr);
    c().execute(makeApplyLightRig(*rig));
    h().frame(2);
    const Image drawn = h().drawViewportAsWindow();
    std::size_t white = 0;
    for (std::size_t i = 0; i + 2 < drawn.rgb.size(); i += 3)
        white += drawn.rgb[i] > 250 && drawn.rgb[i + 1] > 250 && drawn.rgb[i + 2] > 250 ? 1 : 0;
    EXPECT_LT(white, drawn.rgb.size() / 3 / 100) << "the headlight's marker covers the view";
    c().selectedLight = -1;
    h().clickAt(h().openViewportPoint());
    EXPECT_EQ(c().selectedLight, -1) << "a click picked the headlight";

    // A placed light made a headlight from its row keeps its place in the world, in one step.
    newScene(c(), /*confirmed=*/true);
    h().show(PanelId::Lighting);
    c().selectedLight = 0;
    h().frame(2);
    const Light key = h().scene().lights[0];
    const std::size_t steps = c().document.history().size();
    h().click("lights.key.headlight");
    const Light& head = h().scene().lights[0];
    ASSERT_TRUE(head.headlight);
    EXPECT_LT(glm::length(lightWorldPosition(head, h().scene().camera) - key.position), 1e-4f) << "the light jumped";
    EXPECT_EQ(c().document.history().size(), steps + 1);
}

// Click the studio rig, then where sun-and-sky was: the left column had jumped when the light
// list got shorter, and the second click landed on another control.
TEST_F(DocumentUiTest, WhatIsUnderTheMouseStaysThereWhenTheLightListChanges) {
    h().resize(ImVec2(1024.0f, 520.0f)); // the Lighting panel scrolls
    h().show(PanelId::Lighting);
    h().scrollIntoView("rigs.studio");
    h().click("rigs.studio"); // two lights, the first one's header open
    c().selectedLight = 0;
    h().frame(3);
    // Scrolled to the bottom, then a rig with one light: the list below shortens. The scrolling
    // window is the column, or its Lighting tab when the column shows tabs.
    const WidgetRect at = h().rect("rigs.sun-and-sky");
    ImGuiWindow* scroller = nullptr;
    for (ImGuiWindow* window : GImGui->Windows)
        if (window->WasActive && window->ScrollMax.y > 0.0f && window->InnerClipRect.Contains(ImRect(at.min, at.max)) &&
            (!scroller || window->InnerClipRect.GetArea() < scroller->InnerClipRect.GetArea()))
            scroller = window;
    ASSERT_NE(scroller, nullptr);
    ImGui::SetScrollY(scroller, scroller->ScrollMax.y);
    h().frame(2);
    h().moveTo(h().rect("rigs.sun-and-sky").centre()); // the hand over the button
    h().frame(2);
    const WidgetRect before = h().rect("rigs.sun-and-sky");
    h().click("rigs.sun-and-sky");
    h().frame(2);
    ASSERT_EQ(h().scene().lights.size(), 1u);
    const WidgetRect after = h().rect("rigs.sun-and-sky");
    EXPECT_NEAR(after.min.y, before.min.y, 0.5f) << "the rig buttons moved under the mouse";
}

// The export's default name landed in the working folder.
TEST_F(DocumentUiTest, ExportStartsBesideTheModelThenWhereTheLastExportWent) {
    TempDir models;
    const std::filesystem::path teapot = writeTexturedTeapot(models);
    openFile(c(), teapot);
    const auto openExport = [&] {
        h().clickFileMenu("menu.file.export");
        h().frame(2);
    };
    openExport();
    FileBrowser& b = c().fileBrowser;
    EXPECT_EQ(b.folder, models.path());
    EXPECT_EQ(b.text, "teapot-export.glb");
    h().key(UiHarness::kEscape);
    h().frame();
    std::filesystem::create_directories(home / "out");
    c().exportPath = (home / "out" / "done.glb").string(); // as the browser's accept sets it
    openExport();
    EXPECT_EQ(b.folder, home / "out");
    h().key(UiHarness::kEscape);
}

// Long lists had no filter (the 100 measured names were a combo of 8 rows).
TEST_F(DocumentUiTest, TheLongListsHaveAFilterField) {
    openModel(c(), std::filesystem::path(PHONG_TEST_FIXTURES_DIR) / "obj" / "three_materials.obj");
    h().show(PanelId::Parts);
    h().frame(2);
    h().rect("parts.Left");
    h().click("parts.filter");
    h().type("ddl");
    h().key(UiHarness::kEnter);
    h().frame(2);
    EXPECT_FALSE(h().rects().count("parts.Left")) << "a part the filter leaves out is listed";
    EXPECT_TRUE(h().rects().count("parts.Middle"));
    h().click("materials.filter");
    h().type("concrete");
    h().key(UiHarness::kEnter);
    h().frame(2);
    EXPECT_TRUE(h().rects().count("materials.concrete"));
    EXPECT_FALSE(h().rects().count("materials.red_paint"));

    h().show(PanelId::Material);
    h().click("material.measured");
    h().frame(2);
    h().type("gold");
    h().frame(2);
    std::size_t listed = 0;
    for (const auto& [name, rect] : h().rects())
        if (name.starts_with("material.measured.") && name != "material.measured.none" && name != "material.measured.filter") {
            EXPECT_NE(name.find("gold"), std::string::npos) << name;
            ++listed;
        }
    EXPECT_GE(listed, 2u); // gold-metallic-paint, gold-paint, ...
    h().key(UiHarness::kEscape);
}

// A light could be dragged only in the screen plane: Alt+drag moves it along the view, keeping
// its place on screen, in one undo step.
TEST_F(DocumentUiTest, AltDragMovesALightAlongTheView) {
    h().frame(2);
    const Scene& scene = h().scene();
    const Light key = scene.lights[0];
    const UiRect& r = c().viewportRect;
    const glm::mat4 vp = scene.camera.projection(r.w / r.h) * scene.camera.view();
    const glm::vec4 clip = vp * glm::vec4(key.position, 1.0f);
    const ImVec2 marker(r.x + (clip.x / clip.w * 0.5f + 0.5f) * r.w, r.y + (0.5f - clip.y / clip.w * 0.5f) * r.h);
    const float depthBefore = glm::length(key.position - scene.camera.eye);
    const std::size_t steps = c().document.history().size();
    ImGui::GetIO().KeyAlt = true;
    h().drag(marker, ImVec2(marker.x, marker.y - 60.0f)); // up: farther
    ImGui::GetIO().KeyAlt = false;
    h().frame();
    const Light moved = h().scene().lights[0];
    EXPECT_GT(glm::length(moved.position - scene.camera.eye), depthBefore + 0.2f) << "the light did not move away";
    const glm::vec4 after = vp * glm::vec4(moved.position, 1.0f);
    EXPECT_NEAR(after.x / after.w, clip.x / clip.w, 0.01f) << "it moved across the screen";
    EXPECT_NEAR(after.y / after.w, clip.y / clip.w, 0.01f);
    EXPECT_EQ(c().document.history().size(), steps + 1);
}

// The file browser could not make a folder.
TEST_F(DocumentUiTest, TheFileBrowserMakesAFolderAndGoesIntoIt) {
    std::filesystem::create_directories(home / "work");
    h().key('S', /*ctrl=*/true, /*shift=*/true); // Save as
    h().frame(2);
    FileBrowser& b = c().fileBrowser;
    b.enter(home / "work");
    h().frame();
    h().click("browser.new_folder");
    h().frame(2);
    h().key(UiHarness::kA, /*ctrl=*/true);
    h().type("renders");
    h().key(UiHarness::kEnter);
    h().frame(2);
    EXPECT_TRUE(std::filesystem::is_directory(home / "work" / "renders"));
    EXPECT_EQ(b.folder, home / "work" / "renders");
    EXPECT_FALSE(b.makeFolder("a/b"));
    EXPECT_FALSE(b.makeFolder(".."));
    std::filesystem::create_directory(home / "work" / "renders" / "taken");
    EXPECT_FALSE(b.makeFolder("taken"));
    EXPECT_NE(b.problem.find("is there already"), std::string::npos);
    h().key(UiHarness::kEscape);
}
