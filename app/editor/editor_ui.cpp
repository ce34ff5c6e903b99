#include "editor_ui.h"

#include "compare.h"
#include "file_actions.h"
#include "panels.h"
#include "scene_file.h"
#include "workspace.h"

#include "phong/core/glsl_export.h"
#include "phong/core/three_export.h"
#include "phong/core/mtl.h"
#include "phong/core/scene_json.h"

#include <cstdio>
#include <imgui_internal.h> // ClosePopupsExceptModals

namespace phong {

EditorUi::EditorUi(EditorServices& services, AppPaths paths) : context_(services, std::move(paths)) {
    savedRevision_ = context_.document.revision();
}

void EditorUi::recordFrameTime(float milliseconds) {
    context_.frameTimesMs[static_cast<std::size_t>(context_.frameTimeCursor)] = milliseconds;
    context_.frameTimeCursor = (context_.frameTimeCursor + 1) % static_cast<int>(context_.frameTimesMs.size());
}

void EditorUi::frameModel() {
    EditorContext& c = context_;
    try {
        const auto mesh = c.meshes.get(c.document.scene().model);
        c.document.endEdit();
        // Framed in the viewport's rectangle, where the model is drawn.
        const float aspect = c.viewportRect.w / std::max(c.viewportRect.h, 1.0f);
        c.execute(std::make_unique<SetPropertyCommand>("camera", toJson(ViewportInput::framed(c.document.scene(), *mesh, aspect))));
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
    }
}

void EditorUi::shortcuts() {
    EditorContext& c = context_;
    const ImGuiIO& io = ImGui::GetIO();
    const auto pressed = [](int key) { return key >= 0 && ImGui::IsKeyPressed(key, false); };
    // Escape closes what pops up over the panels (a colour picker, a drop-down, a menu); a modal
    // question answers Escape itself, as Cancel.
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::ClosePopupsExceptModals();
    if (io.WantTextInput) return; // text fields keep their own Ctrl+Z
    if (io.KeyCtrl && pressed(ImGui::GetKeyIndex(ImGuiKey_Z))) {
        c.document.endEdit();
        io.KeyShift ? c.document.redo() : c.document.undo();
    }
    if (io.KeyCtrl && pressed(ImGui::GetKeyIndex(ImGuiKey_Y))) c.document.redo();
    if (!io.KeyCtrl && pressed(c.keys.frame)) frameModel();
    if (!io.KeyCtrl && pressed(c.keys.nextLightRig)) applyNextLightRig(c);
    if (pressed(c.keys.help)) c.showHelp = !c.showHelp;
    if (pressed(c.keys.reloadShaders)) {
        const std::string error = c.services->reloadShaders();
        c.post(error.empty() ? Message::Level::Info : Message::Level::Error, error.empty() ? "Shaders reloaded" : error);
    }
    if (pressed(c.keys.screenshot)) {
        // A new numbered file in the screenshots folder each time: F12 never overwrites one.
        std::error_code ec;
        std::filesystem::create_directories(c.paths.screenshots(), ec);
        const std::filesystem::path path = firstFreeNumbered(c.paths.screenshots(), "phong-screenshot", ".png");
        const std::string error = c.services->saveViewportScreenshot(path, c.screenshotSize[0], c.screenshotSize[1]);
        c.post(error.empty() ? Message::Level::Info : Message::Level::Error,
               error.empty() ? "Viewport saved to " + path.string() : error);
    }
}

namespace {

// Where File > Export starts: the last export, else beside the scene's file or the model (named
// after it), never the working folder a desktop launcher happened to start in.
std::filesystem::path exportStartingPath(const EditorContext& c) {
    const std::filesystem::path last(c.exportPath);
    if (last.is_absolute()) return last;
    const std::string extension = last.extension().string();
    if (!c.sceneFile.path.empty()) return c.sceneFile.path.parent_path() / (c.sceneFile.path.stem().string() + extension);
    const ModelSource& model = c.document.scene().model;
    if (model.isFile()) {
        const std::filesystem::path file(model.filePath);
        return file.parent_path() / (file.stem().string() + "-export" + extension);
    }
    return last;
}

// File > Open recent: the files chosen in the browser or saved to last, newest first.
void drawOpenRecentMenu(EditorContext& c) {
    const bool open = ImGui::BeginMenu("Open recent");
    c.note("menu.file.recent");
    if (!open) return;
    // Read when the menu opens, not per frame of the menu bar.
    if (ImGui::IsWindowAppearing()) {
        try {
            c.fileBrowser.recent = loadRecentFiles(c.paths.recentFiles());
        } catch (const InputError& e) {
            c.post(Message::Level::Warning, e.what());
        }
    }
    if (c.fileBrowser.recent.files.empty()) ImGui::TextDisabled("No recent files");
    std::optional<std::filesystem::path> chosen;
    for (const std::filesystem::path& file : c.fileBrowser.recent.files) {
        ImGui::PushID(file.c_str());
        if (ImGui::MenuItem(file.filename().c_str())) chosen = file;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", file.c_str());
        if (c.widgetRects) c.note("menu.file.recent." + file.filename().string());
        ImGui::PopID();
    }
    ImGui::EndMenu();
    if (chosen) openFile(c, *chosen); // after the loop over the list it may change
}

// An undo, a session step or a new model can take away what was selected.
void keepSelectionValid(EditorContext& c) {
    const Scene& scene = c.document.scene();
    if (!scene.findMaterial(c.selectedMaterial)) c.selectedMaterial = scene.materialIdForPart("", "");
    if (c.selectedPart.empty()) return;
    bool found = false;
    for (const MeshPart& p : c.parts()) found = found || p.name == c.selectedPart;
    if (!found) c.selectedPart.clear();
}

} // namespace

namespace {

// File: new, open (and recent), save, save as, the recording, export, a primitive, quit.
void drawFileMenu(EditorContext& c) {
    if (ImGui::BeginMenu("File")) {
        const bool newChosen = ImGui::MenuItem("New scene", "Ctrl+N");
        c.note("menu.file.new");
        if (newChosen) newScene(c);
        if (ImGui::MenuItem("Open...", "Ctrl+O")) openFileBrowser(c, BrowseFor::Open, c.openPath);
        drawOpenRecentMenu(c);
        ImGui::Separator();
        const bool saveChosen = ImGui::MenuItem("Save", "Ctrl+S");
        c.note("menu.file.save");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The scene as it is now, in one file: the model, its materials and maps, the lights, the camera, the view");
        if (saveChosen) saveScene(c);
        if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) openFileBrowser(c, BrowseFor::SaveScene, saveAsStartingPath(c));
        c.note("menu.file.save_as");
        ImGui::Separator();
        if (ImGui::MenuItem("Save recording", nullptr, false, !c.document.recording().events.empty()))
            saveRecording(c, c.sessionPath);
        c.note("menu.file.save_recording");
        const bool saveRecordingAs = ImGui::MenuItem("Save recording as...");
        c.note("menu.file.save_recording_as");
        if (saveRecordingAs) openFileBrowser(c, BrowseFor::SaveSession, c.sessionPath);
        const bool exportChosen = ImGui::MenuItem("Export...");
        c.note("menu.file.export");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The scene for other programs: glTF 2.0 (.glb, .gltf) or OBJ with its MTL");
        if (exportChosen) openFileBrowser(c, BrowseFor::ExportScene, exportStartingPath(c));
        if (ImGui::BeginMenu("Primitive")) {
            for (const Primitive p : {Primitive::Sphere, Primitive::Cube, Primitive::Plane, Primitive::Torus})
                if (ImGui::MenuItem(std::string(toString(p)).c_str()))
                    openPrimitive(c, p);
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) c.requestQuit();
        ImGui::EndMenu();
    }
}

// Material: the material the Material panel edits, copied as text another program reads.
void drawMaterialMenu(EditorContext& c) {
    const bool materialMenu = ImGui::BeginMenu("Material");
    c.note("menu.material");
    if (materialMenu) {
        // The material the Material panel edits, as text another program reads.
        const Scene& scene = c.document.scene();
        const Material& m = scene.material(c.selectedMaterial);
        const bool glsl = ImGui::MenuItem("Copy as GLSL");
        c.note("menu.material.copy_glsl");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("A fragment shader computing equation (7) with this material's values as constants\n"
                              "(the scene's shading model, energy setting and output encoding).");
        const bool mtl = ImGui::MenuItem("Copy as MTL");
        c.note("menu.material.copy_mtl");
        const bool three = ImGui::MenuItem("Copy as three.js JSON");
        c.note("menu.material.copy_three");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("A MeshPhongMaterial in three.js's toJSON format, for its MaterialLoader");
        if (glsl || mtl || three) {
            std::string text;
            std::vector<std::string> notes;
            if (glsl) {
                text = materialToGlsl(m, scene);
            } else if (mtl) {
                text = materialToMtl(m);
            } else {
                ThreeExport json = materialToThreeJson(m);
                text = json.json.dump(2);
                notes = std::move(json.notes);
            }
            ImGui::SetClipboardText(text.c_str());
            c.post(Message::Level::Info, "Copied material \"" + m.name + "\" as " +
                                             (glsl ? "GLSL" : mtl ? "MTL" : "three.js JSON") + " to the clipboard");
            for (const std::string& note : notes) c.post(Message::Level::Info, "three.js: " + note);
        }
        ImGui::EndMenu();
    }
}

// View: frame the model (returns true: the caller frames it), messages, panels, UI scale, layout,
// light markers, wireframe.
bool drawViewMenu(EditorContext& c) {
    bool frame = false;
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Frame model", "F")) frame = true;
        if (ImGui::MenuItem("Messages", nullptr, c.showMessages)) c.openMessageLog();
        c.note("menu.view.messages");
        if (ImGui::BeginMenu("Panels")) {
            for (const PanelInfo& panel : panelTable())
                ImGui::MenuItem(panel.name, nullptr, &c.workspace.shown[static_cast<std::size_t>(panel.id)]);
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("UI scale")) {
            for (const float scale : {0.75f, 1.0f, 1.25f, 1.5f, 2.0f}) {
                char label[16];
                std::snprintf(label, sizeof label, "%.0f %%", scale * 100.0f);
                if (ImGui::MenuItem(label, nullptr, c.workspace.uiScale == scale)) c.workspace.uiScale = scale;
            }
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem("Reset layout")) {
            const float scale = c.workspace.uiScale; // a layout reset keeps the size people read at
            c.workspace = WorkspaceState{};
            c.workspace.uiScale = scale;
        }
        ImGui::MenuItem("Light markers", nullptr, &c.viewport.lightMarkers);
        ImGui::MenuItem("Wireframe", nullptr, &c.viewport.wireframe);
        ImGui::EndMenu();
    }
    return frame;
}

// Ctrl+O, Ctrl+S, Ctrl+Shift+S and Ctrl+N, unless a text field has the keyboard.
void fileShortcuts(EditorContext& c) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool typing = io.WantTextInput;
    if (!typing && io.KeyCtrl && ImGui::IsKeyPressed('O', false)) openFileBrowser(c, BrowseFor::Open, c.openPath);
    if (!typing && io.KeyCtrl && ImGui::IsKeyPressed('S', false)) {
        if (io.KeyShift) {
            openFileBrowser(c, BrowseFor::SaveScene, saveAsStartingPath(c));
        } else {
            saveScene(c);
        }
    }
    if (!typing && io.KeyCtrl && ImGui::IsKeyPressed('N', false)) newScene(c);
}

} // namespace

void EditorUi::menuBar() {
    EditorContext& c = context_;
    if (ImGui::BeginMainMenuBar()) {
        drawFileMenu(c);
        if (ImGui::BeginMenu("Edit")) {
            if (ImGui::MenuItem("Undo", "Ctrl+Z", false, c.document.history().canUndo())) c.document.undo();
            if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, c.document.history().canRedo())) c.document.redo();
            ImGui::EndMenu();
        }
        drawMaterialMenu(c);
        if (drawViewMenu(c)) frameModel();
        if (ImGui::BeginMenu("Help")) {
            ImGui::MenuItem("Shortcuts", "F1", &c.showHelp);
            ImGui::EndMenu();
        }
        ImGui::EndMainMenuBar();
    }
    fileShortcuts(c);
    drawFileBrowser(c);
}

// View > UI scale sizes everything, as the monitor's content scale does: the text (the font is
// scaled from the next frame on) and the style's padding, spacing, rounding and borders, always
// from the window's own style so repeated changes do not drift.
void EditorUi::applyUiScale() {
    const float scale = context_.workspace.uiScale;
    ImGui::GetIO().FontGlobalScale = scale;
    const bool first = !baseStyle_;
    if (first) {
        baseStyle_ = ImGui::GetStyle();
        // A modal darkens what it stops (the dark style's default lightens it, so white light
        // markers and bright models looked as live as the dialog).
        baseStyle_->Colors[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
        baseStyle_->Colors[ImGuiCol_PopupBg].w = 1.0f; // a dialog's text over the scene, unmixed
    }
    if (scale == styledScale_ && !first) return;
    ImGuiStyle style = *baseStyle_;
    style.ScaleAllSizes(scale);
    ImGui::GetStyle() = style;
    styledScale_ = scale;
}

FrameRequests EditorUi::frame() {
    FrameRequests requests;
    EditorContext& c = context_;
    applyUiScale(); // before the first window of the frame
    advancePlayback(c);
    // A texture map that cannot be read is found when a draw first needs it: the message bar says so.
    for (std::string& problem : c.services->takeRenderProblems()) c.post(Message::Level::Warning, std::move(problem));
    for (std::string& note : c.services->takeRenderNotes()) c.post(Message::Level::Info, std::move(note));
    pollFit(c);
    pollModelLoad(c);
    menuBar();
    keepSelectionValid(c);
    c.mapRows = {}; // the Material panel sets the rows it shows; a hidden panel has none to drop on
    drawWorkspace(c);
    drawHelpWindow(c);
    drawMessageLog(c);
    drawMessageBar(c);
    shortcuts();
    viewport_.update(c);
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl && ImGui::IsKeyPressed('Q', false) && !io.WantTextInput) c.requestQuit();
    drawConfirmations(c);
    requests.quit = c.quitConfirmed;
    const int lights = static_cast<int>(c.document.scene().lights.size());
    if (c.selectedLight >= lights) c.selectedLight = -1;
    if (c.viewport.soloLight >= lights) c.viewport.soloLight = -1;
    c.viewport.highlightedLight = c.selectedLight;
    syncCompare(c);
    c.viewport.pixelScale = io.DisplayFramebufferScale.y;
    c.viewportAspect = c.viewportRect.w / std::max(c.viewportRect.h, 1.0f);
    return requests;
}

// A drag: of the viewport, or of a widget held with a mouse button (a slider, a colour). A text
// field being typed in is active too, but nothing moves: a dialog's field (Rename) must not
// leave the viewport behind it at the reduced resolution of a drag.
bool EditorUi::interacting() const {
    const ImGuiIO& io = ImGui::GetIO();
    const bool held = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
    return viewport_.dragging() || (ImGui::IsAnyItemActive() && held && !io.WantTextInput);
}

void EditorUi::autosave() {
    if (context_.document.revision() == savedRevision_ || interacting()) return;
    saveLastScene(context_);
    savedRevision_ = context_.document.revision();
}

} // namespace phong
