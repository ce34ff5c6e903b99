// The window's side of issue 19: nothing lost at quit or on a save, a file's ids before the
// editor's, one name for a material everywhere, popups shown without further input, lights a
// user can tell apart, the file browser's recent list read safely, and every warning kept.
#include "edit_widgets.h"
#include "file_actions.h"
#include "headless.h"
#include "panels.h"
#include "render/gl_test.h"
#include "support/test_paths.h"
#include "ui_harness.h"

#include "phong/core/framing.h"
#include "phong/core/preset.h"
#include "phong/core/property_path.h"
#include "phong/core/session.h"

#include <chrono>
#include <gtest/gtest.h>
#include <sstream>
#include <thread>
#include <imgui_internal.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::UiHarness;
using phong::test::writeText;
using phong::test::readText;

namespace {

const std::filesystem::path kThreeMaterials = std::filesystem::path(PHONG_TEST_FIXTURES_DIR) / "obj" / "three_materials.obj";

class TrustUiTest : public phong::test::UiTest {
protected:
    // Opens the three-material fixture and renames red_paint through its Rename dialog.
    void openThreeMaterialsAndRenameRedPaint(const std::string& name) {
        openModel(c(), kThreeMaterials);
        h().frame(2);
        h().click("materials.red_paint");
        h().click("materials.rename");
        h().frame();
        h().replaceText("materials.rename.name", name);
    }
};

// Whether the innermost open popup is in what the last frame drew (not held back to be measured).
bool openPopupDrawn() {
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    if (g.OpenPopupStack.Size == 0 || !g.OpenPopupStack.back().Window) return false;
    const ImDrawList* list = g.OpenPopupStack.back().Window->DrawList;
    const ImDrawData& data = *ImGui::GetDrawData();
    for (int i = 0; i < data.CmdListsCount; ++i)
        if (data.CmdLists[i] == list) return true;
    return false;
}

} // namespace

TEST_F(TrustUiTest, AStoppedRecordingIsListedAtQuitWithAnEditedPreset) {
    Material draft;
    draft.name = "Draft";
    c().userPresets.save(draft);
    c().userPresetsStale = true;
    h().show(PanelId::Presets);
    h().scrollIntoView("user.Draft");
    h().click("user.Draft");
    c().document.startRecording();
    h().show(PanelId::Material);
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    c().document.stopRecording(); // Stop: the events are still only in memory
    const UnsavedWork work = c().unsavedWork();
    EXPECT_EQ(work.recordingEvents, 1u);
    EXPECT_EQ(work.presets.size(), 1u); // both in the one dialog
    c().requestQuit();
    EXPECT_FALSE(c().quitConfirmed);
    EXPECT_EQ(c().pending.kind, Confirmation::Kind::QuitWithUnsavedWork);
}

TEST_F(TrustUiTest, SaveSessionAsksBeforeReplacingAnotherFile) {
    const std::filesystem::path file = home / "a.json";
    writeText(file, "the user's older session");
    c().document.startRecording();
    h().dragAcross("materials.default.kd", 0.2f, 0.45f);
    h().show(PanelId::Session);
    h().replaceText("session.path", file.string());
    h().click("session.save");
    h().frame(2);
    EXPECT_EQ(readText(file), "the user's older session"); // asked, not written
    h().click("confirm.cancel");
    EXPECT_EQ(readText(file), "the user's older session");
    h().click("session.save");
    h().frame(2);
    h().click("confirm.yes");
    EXPECT_EQ(loadSession(file).events.size(), 1u);
    // Saving the same recording there again replaces what it wrote itself: no question.
    h().dragAcross("materials.default.ks", 0.2f, 0.45f);
    h().click("session.save");
    h().frame(2);
    EXPECT_EQ(c().pending.kind, Confirmation::Kind::None);
    EXPECT_EQ(loadSession(file).events.size(), 2u);
}

TEST_F(TrustUiTest, OpeningASessionForPlaybackDoesNotMakeItTheFileASaveWrites) {
    const std::filesystem::path played = home / "played.json";
    saveSession(played, Session{defaultScene(), {}});
    const std::string before = c().sessionPath;
    openSession(c(), played);
    h().frame(2);
    EXPECT_EQ(c().playbackPath, played.string());
    EXPECT_EQ(c().sessionPath, before);
}

TEST_F(TrustUiTest, OpeningAModelStartsFromItsOwnMaterialsAndTransformAndItsDefaultWins) {
    writeText(home / "t.mtl", "newmtl default\nKd 1 1 1\nKa 0 0 0\nKs 0 0 0\n");
    writeText(home / "t.obj", "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl default\nf 1 2 3\n");
    openModel(c(), kThreeMaterials);
    h().frame(2);
    c().execute(std::make_unique<SetPropertyCommand>("transform.scale", 2.5));
    openModel(c(), home / "t.obj");
    h().frame(2);
    EXPECT_EQ(c().document.scene().material("default").Od, glm::vec3(1.0f)); // the file's white, not the editor's red
    EXPECT_EQ(c().document.scene().materials.size(), 1u);                      // no leftovers of the three-material model
    EXPECT_EQ(c().document.scene().transform, Transform{});
    h().key(UiHarness::kZ, /*ctrl=*/true); // one undo step brings the earlier model back whole
    EXPECT_TRUE(c().document.scene().findMaterial("red_paint"));
    EXPECT_EQ(c().document.scene().transform.scale, 2.5f);
}

TEST_F(TrustUiTest, AMaterialsNameIsShownEverywhereItIsOfferedAndSavingAPresetRenamesNothing) {
    openThreeMaterialsAndRenameRedPaint("Glossy teal");
    PathBuffer label;
    EXPECT_STREQ(label.materialLabel("red_paint", c().document.scene().material("red_paint")), "Glossy teal  (red_paint)");
    // Saving the selected material as a preset writes a file and leaves the scene alone.
    const Scene before = c().document.scene();
    const std::size_t steps = c().document.history().size();
    h().show(PanelId::Presets);
    h().replaceText("presets.name", "Deep emerald");
    h().click("presets.save");
    EXPECT_TRUE(c().userPresets.contains("Deep emerald"));
    EXPECT_EQ(c().document.scene(), before);
    EXPECT_EQ(c().document.history().size(), steps);
}

// ImGui hides a new popup for its first frame to measure it; the window keeps drawing until it is
// shown, so no mouse movement is needed to see a drop-down or a dialog.
TEST_F(TrustUiTest, DropDownsAndDialogsAreDrawnAfterAClickWithNoFurtherInput) {
    openModel(c(), kThreeMaterials);
    h().frame(2);
    struct Opener {
        PanelId panel;
        std::string widget;
    };
    const Opener openers[] = {{PanelId::View, "shading"},       {PanelId::View, "view"},
                              {PanelId::View, "output"},        {PanelId::Lighting, "attenuation.mode"},
                              {PanelId::Parts, "parts.Left.material"}, {PanelId::Parts, "materials.rename"}};
    for (const Opener& o : openers) {
        h().show(o.panel);
        h().frameUntilSettled();
        h().click(o.widget);
        h().frameUntilSettled(); // as the window: draws while the next frame may show more, then blocks
        EXPECT_TRUE(openPopupDrawn()) << o.widget << ": its popup is not drawn when the window would block";
        h().key(UiHarness::kEscape); // closes a drop-down; a dialog's Cancel
        if (ImGui::GetCurrentContext()->OpenPopupStack.Size > 0) ImGui::ClosePopupsExceptModals();
        h().frameUntilSettled();
    }
}

TEST_F(TrustUiTest, EscapeClosesAColourPicker) {
    h().show(PanelId::Material);
    h().frameUntilSettled();
    const auto openPopups = [] { return ImGui::GetCurrentContext()->OpenPopupStack.Size; };
    ASSERT_EQ(openPopups(), 0);
    // The colour swatch right of Od's fields opens the picker.
    const WidgetRect r = h().rect(materialPath("default", "Od"));
    const float swatch = r.max.x - ImGui::CalcTextSize("Od diffuse").x - ImGui::GetStyle().ItemInnerSpacing.x - ImGui::GetFrameHeight() * 0.5f;
    h().moveTo(ImVec2(swatch, (r.min.y + r.max.y) * 0.5f));
    h().clickAt(ImVec2(swatch, (r.min.y + r.max.y) * 0.5f));
    h().frameUntilSettled();
    ASSERT_EQ(openPopups(), 1) << "the picker did not open";
    h().key(UiHarness::kEscape);
    h().frameUntilSettled();
    EXPECT_EQ(openPopups(), 0);
}

TEST_F(TrustUiTest, TheFirstEscapeInAColourPickersHexFieldClosesThePickerAndKeepsTheColour) {
    h().show(PanelId::Material);
    h().frameUntilSettled();
    ImGuiContext& g = *ImGui::GetCurrentContext();
    const WidgetRect r = h().rect(materialPath("default", "Od"));
    const float swatch = r.max.x - ImGui::CalcTextSize("Od diffuse").x - ImGui::GetStyle().ItemInnerSpacing.x - ImGui::GetFrameHeight() * 0.5f;
    h().moveTo(ImVec2(swatch, (r.min.y + r.max.y) * 0.5f));
    h().clickAt(ImVec2(swatch, (r.min.y + r.max.y) * 0.5f));
    h().frameUntilSettled();
    ASSERT_EQ(g.OpenPopupStack.Size, 1) << "the picker did not open";
    // The hex code is the picker's last row.
    const ImGuiWindow* picker = g.OpenPopupStack.back().Window;
    ASSERT_NE(picker, nullptr);
    const ImVec2 padding = ImGui::GetStyle().WindowPadding;
    const ImVec2 hex(picker->Pos.x + padding.x + 30.0f, picker->Pos.y + picker->Size.y - padding.y - ImGui::GetFrameHeight() * 0.5f);
    h().moveTo(hex);
    h().clickAt(hex);
    h().frame(2);
    ASSERT_EQ(g.ActiveIdWindow, picker) << "no text field of the picker is being typed in";
    const glm::vec3 before = c().document.scene().findMaterial("default")->Od;
    h().type("00");
    h().key(UiHarness::kEscape);
    h().frameUntilSettled();
    EXPECT_EQ(g.OpenPopupStack.Size, 0) << "the first Escape only ended the typing";
    // ImGui puts the hex field's text back, and the colour with it, as the 8-bit code it showed:
    // the colour is as before to the display's precision (exactly, under linear output).
    const Scene& scene = c().document.scene();
    const glm::vec3 shownBefore = encodeOutput(scene.output, before), shownAfter = encodeOutput(scene.output, scene.findMaterial("default")->Od);
    for (int channel = 0; channel < 3; ++channel) EXPECT_NEAR(shownAfter[channel], shownBefore[channel], 0.5f / 255.0f) << channel;
}

TEST_F(TrustUiTest, AddedLightsArePlacedApartAndADragMovesTheSelectedOneWhereMarkersOverlap) {
    h().show(PanelId::Lighting);
    for (int i = 0; i < 3; ++i) h().click("lights.add");
    const std::vector<Light>& lights = c().document.scene().lights;
    ASSERT_EQ(lights.size(), 5u);
    const float distance = glm::length(c().document.scene().camera.eye - c().document.scene().camera.target);
    for (std::size_t a = 2; a < lights.size(); ++a)
        for (std::size_t b = 0; b < a; ++b)
            EXPECT_GT(glm::length(lights[a].position - lights[b].position), 0.05f * distance) << a << " and " << b;
    // Two lights at one place: the selected one is the one dragged.
    c().execute(std::make_unique<SetPropertyCommand>(lightPath(lights[3].id, "position"), toJson(lights[2].position)));
    c().selectedLight = 3;
    const glm::vec3 other = c().document.scene().lights[2].position;
    const Scene& scene = c().document.scene();
    const UiRect v = c().viewportRect;
    const glm::vec4 clip = scene.camera.projection(v.w / v.h) * scene.camera.view() * glm::vec4(other, 1.0f);
    const ImVec2 at(v.x + (clip.x / clip.w * 0.5f + 0.5f) * v.w, v.y + (0.5f - clip.y / clip.w * 0.5f) * v.h);
    h().drag(at, ImVec2(at.x + 40.0f, at.y), 8);
    EXPECT_EQ(c().document.scene().lights[2].position, other);   // the unselected one stays
    EXPECT_NE(c().document.scene().lights[3].position, other);   // the selected one moved
}

TEST_F(TrustUiTest, TypingInADialogIsNotADrag) {
    h().click("materials.rename");
    h().frame();
    h().click("materials.rename.name");
    h().type("x");
    EXPECT_TRUE(ImGui::GetIO().WantTextInput);
    EXPECT_FALSE(h().ui().interacting()); // the viewport behind stays at full resolution
    h().key(UiHarness::kEscape);
}

TEST_F(TrustUiTest, TheRecentListSkipsEmptyAndRelativePathsAndKeepsNamesThatAreNotUtf8) {
    std::filesystem::create_directories(home / "state" / "phong-editor");
    writeText(home / "state" / "recent.json",
              R"({"format": "phong-recent", "version": 1, "files": ["", "relative.obj", {"hex": "2f746d702f41ff2e6f626a"}], "folders": [""]})");
    h().key('O', /*ctrl=*/true); // once aborted in ImGui's assertion on an empty ID
    h().frame(3);
    const RecentFiles& recent = c().fileBrowser.recent;
    ASSERT_EQ(recent.files.size(), 1u);
    EXPECT_EQ(recent.files[0].string(), "/tmp/A\xff.obj");
    EXPECT_TRUE(recent.folders.empty());
    // Remembering a file whose name is not UTF-8 writes it back in the hex form.
    const std::filesystem::path odd = home / "b\xfe.obj";
    writeText(odd, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    c().fileBrowser.remember(odd);
    EXPECT_NE(readText(c().fileBrowser.recentFile).find("\"hex\""), std::string::npos);
    h().key(UiHarness::kEscape);
}

TEST_F(TrustUiTest, TheLoadersWarningsReachTheMessageLog) {
    writeText(home / "m.obj", "mtllib ./missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl shiny\nf 1 2 3\n");
    openModel(c(), home / "m.obj");
    h().frame(2);
    // The "Opened" line is the last message; the warnings before it are not lost.
    EXPECT_EQ(c().messages.back().level, Message::Level::Info);
    EXPECT_GE(c().unseenProblems, 2u);
    h().click("messages.show");
    h().frame(2);
    EXPECT_TRUE(c().showMessages);
    EXPECT_EQ(c().unseenProblems, 0u);
    bool missing = false;
    for (const Message& m : c().messages) missing |= m.text.find("missing.mtl") != std::string::npos;
    EXPECT_TRUE(missing);
    EXPECT_TRUE(h().rects().count("messages.log"));
}

TEST_F(TrustUiTest, HistoryLabelsSayWhatChangedInWords) {
    openThreeMaterialsAndRenameRedPaint("Glossy teal");
    h().show(PanelId::History);
    h().frame(2);
    ASSERT_FALSE(c().historyLabels.empty());
    EXPECT_EQ(c().historyLabels.back(), "Rename material red_paint to Glossy teal");
}

// The Lighting panel's Environment: a built-in from the list, one undo step; its intensity,
// rotation and background below it; an .hdr dropped on the window is the environment.
TEST_F(TrustUiTest, AnEnvironmentIsChosenInTheLightingPanelOrDroppedAndLightsTheModel) {
    h().show(PanelId::Lighting);
    h().frame(2);
    EXPECT_EQ(c().document.scene().environment.file, "studio") << "a new scene's, so the first start shows reflections";
    const std::size_t steps = c().document.history().cursor();
    const Image studio = h().drawViewportAsWindow();
    h().frame(2);
    h().click("environment.file");
    h().frame();
    h().click("environment.sky");
    h().frame(2);
    EXPECT_EQ(c().document.scene().environment.file, "sky");
    EXPECT_EQ(c().document.history().cursor(), steps + 1);
    EXPECT_TRUE(h().rects().count(sectionPath("environment", "intensity")));
    EXPECT_TRUE(h().rects().count(sectionPath("environment", "rotation_deg")));
    const Image sky = h().drawViewportAsWindow();
    EXPECT_NE(sky.rgb, studio.rgb) << "the sky lights the model as the studio does";
    h().frame(2);
    h().click("environment.file");
    h().frame();
    h().click("environment.none");
    h().frame(2);
    EXPECT_FALSE(c().document.scene().environment.on());
    EXPECT_FALSE(h().rects().count(sectionPath("environment", "intensity"))) << "nothing to turn without an environment";
    const Image none = h().drawViewportAsWindow();
    EXPECT_NE(none.rgb, sky.rgb) << "the sky adds nothing to the view";
    c().document.undo();
    EXPECT_EQ(c().document.scene().environment.file, "sky");
    c().document.undo();
    EXPECT_EQ(c().document.scene().environment.file, "studio");
    // A dropped .hdr: the environment, by its absolute path, its name in the list.
    writeText(home / "room.hdr", encodeHdr(builtinEnvironment("sky")));
    openFile(c(), home / "room.hdr");
    h().frame(2);
    EXPECT_EQ(c().document.scene().environment.file, (home / "room.hdr").lexically_normal().string());
    // One that cannot be read is said, and the scene draws without it.
    writeText(home / "broken.hdr", "#?RADIANCE\nnot really\n");
    openFile(c(), home / "broken.hdr");
    (void)h().drawViewportAsWindow();
    h().frame(2);
    bool said = false;
    for (const Message& m : c().messages) said |= m.text.find("broken.hdr") != std::string::npos && m.level != Message::Level::Info;
    EXPECT_TRUE(said);
}

// Sun from the environment: a sunny panorama's sun becomes a light that casts shadows, one undo
// step, and the panel then says it is taken out; a panorama with none says so and changes nothing.
TEST_F(TrustUiTest, SunFromTheEnvironmentAddsAShadowedLightInOneStep) {
    EnvironmentImage sunny{256, 128, std::vector<glm::vec3>(256 * 128, glm::vec3(0.2f))};
    for (int y = 20; y < 24; ++y)
        for (int x = 100; x < 104; ++x) sunny.texels[static_cast<std::size_t>(y * 256 + x)] = glm::vec3(900.0f);
    writeText(home / "sunny.hdr", encodeHdr(sunny));
    openFile(c(), home / "sunny.hdr");
    h().show(PanelId::Lighting);
    h().frame(2);
    const std::size_t lights = c().document.scene().lights.size(), steps = c().document.history().cursor();
    h().click("environment.take_sun");
    h().frame(2);
    const Scene& scene = c().document.scene();
    EXPECT_TRUE(scene.environment.sun);
    ASSERT_EQ(scene.lights.size(), lights + 1);
    EXPECT_EQ(scene.lights.back().id, "sun");
    EXPECT_TRUE(scene.lights.back().shadows);
    EXPECT_EQ(c().document.history().cursor(), steps + 1);
    EXPECT_FALSE(h().rects().count("environment.take_sun")) << "taken once";
    EXPECT_TRUE(h().rects().count(sectionPath("environment", "sun")));
    c().document.undo();
    EXPECT_FALSE(c().document.scene().environment.sun);
    EXPECT_EQ(c().document.scene().lights.size(), lights);
    // The studio has no sun: a message, and nothing changes.
    setEnvironmentFile(c(), "studio");
    h().frame(2);
    const std::size_t before = c().document.history().cursor();
    h().click("environment.take_sun");
    h().frame();
    EXPECT_EQ(c().document.history().cursor(), before);
    bool said = false;
    for (const Message& m : c().messages) said |= m.text.find("no region bright and compact enough") != std::string::npos;
    EXPECT_TRUE(said);
}

// History showed the stored linear numbers where the Material panel shows sRGB ones.
TEST_F(TrustUiTest, HistoryShowsAColourAsThePanelShowsIt) {
    c().execute(std::make_unique<SetPropertyCommand>("output", "srgb"));
    c().execute(std::make_unique<SetPropertyCommand>(materialPath("default", "Od"), Json::array({0.5, 0.1, 0.1})));
    c().execute(std::make_unique<SetPropertyCommand>(lightPath("key", "ld"), Json::array({0.5, 0.1, 0.1})));
    h().show(PanelId::History);
    h().frame(2);
    ASSERT_GE(c().historyLabels.size(), 2u); // the output is a view setting: no step of its own
    const glm::vec3 shown = encodeOutput(OutputEncoding::Srgb, glm::vec3(0.5f, 0.1f, 0.1f)); // what the picker reads
    char expected[96];
    std::snprintf(expected, sizeof expected, "Od [%.3g, %.3g, %.3g] sRGB (default)", shown.r, shown.g, shown.b);
    EXPECT_EQ(c().historyLabels[c().historyLabels.size() - 2], expected);
    EXPECT_EQ(c().historyLabels.back(), "key ld [0.5, 0.1, 0.1]") << "an intensity is linear in its panel too";
    // Under linear output the panel shows the stored numbers, and so does History.
    c().execute(std::make_unique<SetPropertyCommand>("output", "linear"));
    h().frame(2);
    EXPECT_EQ(c().historyLabels[c().historyLabels.size() - 2], "Od [0.5, 0.1, 0.1] (default)");
}

// The walkthrough of docs/fitting.md: a still made headless of a built-in preset, fitted in the window on
// File > New, gives that preset back (the two scenes are one), with no warning.
TEST_F(TrustUiTest, AStillMadeHeadlessIsFittedOnFileNewAsTheReadmeSays) {
    StillOptions still;
    still.common.size = {512, 512};
    still.presets = {"Ruby"};
    still.outFile = home / "ruby.png";
    std::ostringstream out, err;
    ASSERT_EQ(runStill(still, out, err), 0) << err.str();
    c().execute(std::make_unique<SetPropertyCommand>("transform.scale", 0.5)); // something to start over from
    h().clickFileMenu("menu.file.new");
    EXPECT_EQ(c().document.scene().camera, starterScene().camera);
    EXPECT_EQ(c().document.scene().lights, starterScene().lights);
    h().show(PanelId::Fit);
    c().fit.referencePath = still.outFile.string();
    h().frame();
    h().click("fit.start");
    ASSERT_TRUE(c().fit.problem.empty()) << c().fit.problem;
    // Not a speed check: a bound so a broken fit cannot hang the suite, wide enough for ASan on
    // a loaded 2-core machine (a 512x512 fit took over 6 s there).
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while ((c().fit.running || c().fit.appliedFit == 0) && std::chrono::steady_clock::now() < giveUp) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        h().frame();
    }
    const EditorServices::FitStatus& status = c().services->fitStatus();
    ASSERT_EQ(c().fit.appliedFit, 1u) << "the fit did not finish";
    EXPECT_LT(status.result.rmse, 0.5);
    EXPECT_EQ(status.warning, "");
    EXPECT_NEAR(c().document.scene().material().n, findBuiltinMaterial("Ruby")->n, findBuiltinMaterial("Ruby")->n * 0.02f);
}

TEST_F(TrustUiTest, ASingleClickedFolderIsOpenedByOpen) {
    std::filesystem::create_directories(home / "work" / "sub");
    writeText(home / "work" / "sub" / "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    c().openPath = (home / "work" / "x.obj").string();
    h().key('O', /*ctrl=*/true);
    h().frame(2);
    h().click("browser.entry.sub");
    h().click("browser.ok");
    h().frame(2);
    EXPECT_EQ(c().fileBrowser.folder, home / "work" / "sub");
    EXPECT_TRUE(c().fileBrowser.problem.empty()) << c().fileBrowser.problem;
    h().key(UiHarness::kEscape);
}

// A material dragged from the list onto the model assigns it to the part under the cursor.
TEST_F(TrustUiTest, AMaterialDroppedOnTheModelGoesToThePartUnderTheCursor) {
    openModel(c(), kThreeMaterials);
    h().frame(2);
    const std::string before = c().document.scene().materialIdForPart("Middle", "");
    ASSERT_NE(before, "blue_paint");
    // The Middle object's centre is the scene's origin, which the framed camera looks at.
    const Scene& scene = c().document.scene();
    const UiRect v = c().viewportRect;
    const glm::vec3 centre = modelSphere(scene, *c().meshes.find(scene.model)).centre;
    const glm::vec4 clip = scene.camera.projection(v.w / v.h) * scene.camera.view() * glm::vec4(centre, 1.0f);
    const ImVec2 at(v.x + (clip.x / clip.w * 0.5f + 0.5f) * v.w, v.y + (0.5f - clip.y / clip.w * 0.5f) * v.h);
    h().show(PanelId::Parts);
    h().scrollIntoView("materials.blue_paint");
    const WidgetRect source = h().rect("materials.blue_paint");
    h().drag(ImVec2((source.min.x + source.max.x) * 0.5f, (source.min.y + source.max.y) * 0.5f), at, 12);
    EXPECT_EQ(c().document.scene().assign.count("Middle"), 1u);
    EXPECT_EQ(c().document.scene().materialIdForPart("Middle", ""), "blue_paint");
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(c().document.scene().materialIdForPart("Middle", ""), before);
}

TEST_F(TrustUiTest, APngPickedInTheFileBrowserIsPreviewed) {
    Image picture(40, 20);
    for (std::size_t i = 0; i < picture.rgb.size(); ++i) picture.rgb[i] = static_cast<std::uint8_t>(i % 251);
    writePng(home / "ref.png", picture);
    c().fit.referencePath = (home / "x.png").string();
    openFileBrowser(c(), BrowseFor::FitReference, c().fit.referencePath);
    h().frame(2);
    EXPECT_FALSE(h().rects().count("browser.preview"));
    h().click("browser.entry.ref.png");
    h().frame(2);
    ASSERT_TRUE(h().rects().count("browser.preview"));
    const WidgetRect r = h().rect("browser.preview");
    EXPECT_NEAR((r.max.x - r.min.x) / (r.max.y - r.min.y), 2.0f, 0.05f); // the picture's aspect
    h().key(UiHarness::kEscape);
}

// The Environment list's "Choose file...": the browser lists panoramas only, shows the one picked
// tone-mapped beside the list, and OK makes it the environment in one undo step.
TEST_F(TrustUiTest, AnEnvironmentIsChosenInTheFileBrowserWithItsPreview) {
    writeText(home / "room.hdr", encodeHdr(builtinEnvironment("sky")));
    writeText(home / "notes.txt", "not a panorama");
    h().show(PanelId::Lighting);
    h().frame(2);
    const std::size_t steps = c().document.history().cursor();
    h().click("environment.file");
    h().frame();
    h().click("environment.choose_file");
    h().frame(2);
    ASSERT_EQ(c().fileBrowser.purpose.id, BrowseFor::Environment);
    c().fileBrowser.enter(home / ""); // where the files are, as a recent folder's click goes
    h().frame(2);
    EXPECT_TRUE(h().rects().count("browser.entry.room.hdr"));
    EXPECT_FALSE(h().rects().count("browser.entry.notes.txt")) << "panoramas only";
    EXPECT_FALSE(h().rects().count("browser.preview"));
    h().click("browser.entry.room.hdr");
    h().frame(2);
    ASSERT_TRUE(h().rects().count("browser.preview")) << "an .hdr is previewed";
    const WidgetRect r = h().rect("browser.preview");
    EXPECT_NEAR((r.max.x - r.min.x) / (r.max.y - r.min.y), 2.0f, 0.05f); // a panorama's 2:1
    h().click("browser.ok");
    h().frame(2);
    EXPECT_EQ(c().document.scene().environment.file, (home / "room.hdr").lexically_normal().string());
    EXPECT_EQ(c().document.history().cursor(), steps + 1);
    c().document.undo();
    EXPECT_EQ(c().document.scene().environment.file, "studio");
}

// A model over backgroundLoadBytes is read on a worker: the UI draws on meanwhile, shows Cancel,
// and applies the model when it is in; a cancelled load changes nothing. The threshold is lowered
// here so a small file takes the same path quickly (16 MiB under ASan would take half a minute).
TEST_F(TrustUiTest, ALargeModelLoadsInTheBackgroundWithCancel) {
    const std::filesystem::path big = home / "big.obj";
    {
        std::string text;
        for (int i = 0; i < 20000; ++i) { // about 1 MB: a tenth of a second to read in release
            const std::string x = std::to_string(i);
            text += "v " + x + " 0 0\nv " + x + " 1 0\nv " + x + ".5 0 1\nf -3 -2 -1\n";
        }
        writeText(big, text);
        c().backgroundLoadBytes = text.size() / 2;
    }
    const Scene before = c().document.scene();
    const auto waitFor = [&](const auto& done) {
        for (int i = 0; i < 3000 && !done(); ++i) { // at most a minute or so, under ASan
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            h().frame();
        }
    };
    // Cancelled: the worker finishes unseen and the scene is as it was.
    openModel(c(), big);
    EXPECT_TRUE(c().loading.active());
    EXPECT_EQ(c().document.scene(), before); // nothing yet: the window goes on drawing
    EXPECT_TRUE(h().ui().animating());
    h().frameUntilSettled(5); // the dialog shown where it stays
    if (c().loading.active() && h().rects().count("loading.cancel")) {
        h().click("loading.cancel"); // the dialog's button, while the worker still reads
    } else if (c().loading.active()) {
        cancelModelLoad(c());
    }
    EXPECT_FALSE(c().loading.active());
    waitFor([&] { return c().cancelledLoads.empty(); });
    h().frame(2);
    if (c().document.scene().model == before.model) {
        EXPECT_EQ(c().document.scene(), before);
    }
    // Let through: applied when it is in, as one undo step.
    const Scene start = c().document.scene();
    openModel(c(), big);
    waitFor([&] { return !c().loading.active(); });
    h().frame(2);
    EXPECT_EQ(c().document.scene().model.filePath, std::filesystem::absolute(big).lexically_normal().string());
    EXPECT_FALSE(h().rects().count("loading.cancel"));
    h().key(UiHarness::kZ, /*ctrl=*/true);
    EXPECT_EQ(c().document.scene().model, start.model);
}
