#pragma once
// Everything the panels share: the document (scene + history + recorder), the mesh cache, the
// preset folder, the message log and the UI's own state. GL-free: the GPU side is reached only
// through EditorServices.
#include "phong/core/light_rig.h"
#include "app_paths.h"
#include "editor_services.h"
#include "file_browser.h"
#include "widget_rects.h"

#include "phong/core/document.h"
#include "phong/core/inspection.h"
#include "phong/core/lobe.h"
#include "phong/core/measured_presets.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/obj_export.h"
#include "phong/core/preset.h"

#include <array>
#include <deque>
#include <future>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// How much bigger than ImGui's 13-pixel default the UI is drawn (the window loads its font at
// 13 px times the monitor's content scale). Sizes in the panels are multiplied by it.
inline float uiScale() { return ImGui::GetFontSize() / 13.0f; }

struct Message {
    enum class Level { Info, Warning, Error };
    Level level;
    std::string text;
    double time; // ImGui time when it was posted
};

// What the viewport shows besides the scene; the window maps it onto the renderer's DrawOptions.
struct ViewportOptions {
    bool lightMarkers = true;
    bool wireframe = false;
    int highlightedLight = -1; // the selected light, drawn emphasised
    int hoveredLight = -1;     // the light a click would pick, drawn larger
    float pixelScale = 1.0f;   // framebuffer pixels per UI pixel, for overlay widths
    bool reduceWhileDragging = true; // interactive_resolution.h
    bool refineAtRest = true;        // accumulate jittered frames once the view is still (viewport_renderer.h)
    // At rest, sample the environment and converge to its exact integral (viewport_renderer.h).
    bool convergeEnvironment = false;
    // What the viewport's refinement has reached (the window sets it each frame): its samples,
    // of how many, and whether it converges the environment; for the View panel's status line.
    int refinementSamples = 0, refinementGoal = 0;
    bool refiningRadiance = false;
    int soloLight = -1;              // index of the light shown alone (Lighting panel), or -1
    bool drawMaps = true;            // false: the materials as if without their texture maps (Material panel)
};

// The A/B compare (View panel; compare.h): a held state A beside the current one.
struct CompareState {
    bool holding = false;
    Scene held;             // A's materials, assignments, shading model and energy setting; its
                            // view, lights and model follow the current scene (syncCompare)
    float split = 0.5f;     // A left of this fraction of the viewport's width
    bool difference = false; // a heat map of the difference instead of the split
    float gain = 8.0f;      // the heat map's white is a difference of 1/gain
};

// The pixel inspector (Inspector panel): the pixel shown when the mouse is not over the viewport
// (the last one clicked), and the last probe, kept until the pixel or the scene changes.
struct InspectorState {
    bool pinned = false;
    int x = 0, y = 0, width = 0, height = 0; // framebuffer pixels of the viewport, origin bottom left
    std::uint64_t probedRevision = ~std::uint64_t{0};
    int probedX = -1, probedY = -1, probedWidth = 0, probedHeight = 0;
    EditorServices::SurfaceSample surface;
    // The terms there, worked out with the probe (so a frame that shows them allocates nothing).
    PointInspection terms;
    std::string partName;
    ShadowRaysCache shadowRays; // the reference's shadows for the model on screen
};

// The Lobe panel's settings and its curves, sampled again only when what they show changes.
struct LobeState {
    float incidenceDeg = 45.0f;
    Material sampledMaterial;
    float sampledIncidence = -1.0f;
    bool sampledNormalized = false;
    std::vector<LobeSample> phong, blinnPhong;
    std::vector<glm::vec3> phong3d; // the Phong lobe over the hemisphere: kLobe3dRings x kLobe3dSegments points
    // The measured BRDF beside the lobes (the material's own, or A's while comparing), its lobe at
    // the same incidence and the image slices of it and of the selected material's lobes.
    std::string measuredSource, sampledMeasured;
    float sampledMeasuredIncidence = -1.0f;
    std::vector<LobeSample> measured;
    BrdfSlice slice;
    std::vector<glm::vec3> difference; // |fitted - measured| per cell, made with the slice
    Material slicedMaterial;
    ShadingModel slicedShading = ShadingModel::Phong;
};
inline constexpr int kLobe3dRings = 12, kLobe3dSegments = 32;

// The Fit panel: the files it fits to, and which finished fit it has applied.
struct FitPanelState {
    std::string referencePath, maskPath;
    std::uint64_t appliedFit = 0; // EditorServices::FitStatus::finished when its result was applied
    bool running = false;         // the window keeps drawing while a fit runs (its progress bar)
    std::string problem;          // why the last Fit did not start
};

// The Material panel's energy readout, integrated again only when the material changes.
struct EnergyState {
    Material material;
    ShadingModel shading = ShadingModel::Phong;
    bool normalized = false;
    bool valid = false;
    glm::vec3 atNormal{0.0f}, at60{0.0f};
    std::string measured; // the measured BRDF the figures are of, when the material has one
    std::string heldMeasured; // A's measured BRDF while comparing, and its figures
    glm::vec3 heldAtNormal{0.0f}, heldAt60{0.0f};
};

// A rectangle in UI pixels (ImGui's coordinates: origin top left).
struct UiRect {
    float x = 0, y = 0, w = 0, h = 0;
    bool contains(ImVec2 p) const { return p.x >= x && p.y >= y && p.x < x + w && p.y < y + h; }
};

// The editor's panels (workspace.h has their table).
enum class PanelId { Parts, Material, Lighting, View, Transform, History, Presets, Session, Inspector, Lobe, Fit, Count };

// The workspace's own state: column sizes, the strip, which panels show. Sizes are shares of the
// display (at UI scale 1; a larger scale widens them with the text), so a layout left at 1024x700
// opens at 1920x1080 in proportion, not as the narrow columns that fitted the small window.
struct WorkspaceState {
    float leftShare = 0.25f, rightShare = 0.23f; // of the display's width
    float bottomShare = 0.31f;                   // of the height under the menu bar
    float uiScale = 1.0f; // View > UI scale: text (and the layout with it) on top of the monitor's scale
    bool bottomOpen = true;
    std::array<bool, static_cast<std::size_t>(PanelId::Count)> shown{true, true, true, true, true, true, true, true, true, true, true};
    int revealRequest = -1; // a PanelId to bring to front (its tab selected, its header open) next frame
    // While the mouse is over a column, its content never gets shorter than it was (workspace.cpp):
    // a shorter light list would let ImGui clamp the scroll, and what was under the mouse would
    // move away before the next click. Forgotten when the mouse leaves.
    float leftKeptHeight = 0.0f, rightKeptHeight = 0.0f, bottomKeptHeight = 0.0f;

    // Shows the panel and brings it to the front of its column or strip.
    void reveal(PanelId id) {
        shown[static_cast<std::size_t>(id)] = true;
        revealRequest = static_cast<int>(id);
        if (id >= PanelId::Presets) bottomOpen = true; // the strip's panels (workspace.cpp's table)
    }
};

// An action that would throw work away, waiting for the user's answer (confirmations.cpp).
struct Confirmation {
    enum class Kind { None, ReplaceSceneWithPlayback, QuitWithUnsavedWork, DeletePreset, OverwriteSession, CloseUnsavedScene };
    Kind kind = Kind::None;
    // The session to play back, the file a save would replace, or (CloseUnsavedScene) the scene
    // file to open once the question is answered; empty there: File > New.
    std::filesystem::path file;
    std::string name;           // the preset to delete
};

// What quitting now would lose (the scene itself is kept for the next start): recorded events not
// in the session file (while recording or after Stop), and materials edited after a preset of the
// user's folder was applied.
struct UnsavedWork {
    std::filesystem::path sceneFile; // the scene's own file when it has changes it does not hold
    std::size_t recordingEvents = 0; // 0: the recording is saved (or empty)
    bool recordingReplacesAFile = false; // saving it to the session path would replace another file
    struct EditedPreset {
        std::string materialId, preset;
        std::string label; // the material as the panels name it
    };
    std::vector<EditedPreset> presets;
    bool any() const { return !sceneFile.empty() || recordingEvents > 0 || !presets.empty(); }
};

// The scene's own file (File > Save, Save as, Open; scene_file.h): the document a user keeps.
// Untitled until saved or opened. `saved` is the scene as the file holds it, so "modified" is an
// exact comparison (an undo back to it is unmodified), made again only when the document changes.
struct SceneFile {
    std::filesystem::path path; // absolute; empty: untitled
    Scene saved = starterScene();
    std::uint64_t comparedRevision = ~std::uint64_t{0};
    bool modified = false;
    // The window's title, and the path and mark it was made for: remade only when they change.
    std::string title;
    std::filesystem::path titlePath;
    bool titleModified = false;
};

// Which recording a file holds (the recording's generation and revision when it was saved,
// Document::recordingGeneration/recordingRevision) and where.
struct SavedRecording {
    std::uint64_t generation = ~std::uint64_t{0};
    std::uint64_t revision = ~std::uint64_t{0};
    std::filesystem::path path;
};

// A model file read on a worker thread (file_actions.h, openModel): a large file must not
// freeze the window. The UI shows it with Cancel and applies it when it is done.
struct ModelLoad {
    struct Result {
        std::shared_ptr<const MeshData> mesh;
        MaterialMap materials;
        std::vector<Light> lights; // a glTF file's (modelLights)
        Diagnostics diagnostics;
        std::string error; // the InputError's message when the file could not be read
    };
    std::filesystem::path path;
    ModelSource model;
    std::uintmax_t bytes = 0;
    double startedAt = 0.0; // ImGui time
    std::future<Result> result;
    bool active() const { return result.valid(); }
};

// A session opened for playback in the window.
struct Playback {
    std::shared_ptr<const Session> session;
    std::unique_ptr<SessionPlayer> player;
    std::filesystem::path file;
    bool playing = false;
    double nextEventAt = 0.0; // ImGui time at which the next event is due while playing
    std::string lastEventLabel; // the last applied event as JSON, made when the position changes
    std::size_t lastEventLabelPosition = 0;
};

// Key indices the platform backend stores in io.KeysDown (GLFW's codes in the window).
struct ShortcutKeys {
    int frame = 'F';
    int help = 290;          // F1
    int reloadShaders = 294; // F5
    int screenshot = 301;    // F12
    int nextLightRig = 'L';  // applies the next built-in light rig
};

// The filter fields over the editor's long lists (ImGui's text filter: "gold,-paint" and so on),
// kept between frames.
struct ListFilters {
    ImGuiTextFilter parts, materials, presets, measured, files;
};

struct EditorContext {
    explicit EditorContext(EditorServices& s, AppPaths p)
        : services(&s), paths(std::move(p)), userPresets(paths.presets()) {}

    EditorServices* services;
    AppPaths paths;
    Document document{starterScene()};
    MeshCache meshes;
    PresetLibrary userPresets;
    std::vector<Material> userPresetList; // refreshed when the folder changes through the editor
    bool userPresetsStale = true;

    ViewportOptions viewport;
    ListFilters filters;
    CompareState compare;
    InspectorState inspector;
    LobeState lobe;
    EnergyState energy;
    FitPanelState fit;
    WorkspaceState workspace;
    UiRect viewportRect{0, 0, 1, 1}; // where the scene is drawn, set by the workspace each frame
    UiRect statusRect{0, 0, 1, 1};   // the status bar under everything: the message bar's place
    ShortcutKeys keys;
    // The Lighting panel's light rigs: the built-in one last applied (L cycles from it), the
    // name a Save as rig writes, and the user's saved rigs (read when first shown and after a save).
    int lightRigIndex = -1;
    std::string lightRigName = "my lights";
    std::vector<LightRig> userLightRigs;
    bool userLightRigsRead = false;
    std::deque<Message> messages;
    Playback playback;
    ModelLoad loading;                       // a model being read in the background, if any
    std::uintmax_t backgroundLoadBytes = 16ull * 1024 * 1024; // a larger model file loads on a worker
    std::vector<std::future<ModelLoad::Result>> cancelledLoads; // finishing unseen, then dropped
    int selectedLight = -1;
    // The material the Material panel edits and presets apply to, and the part picked last
    // (outlined in the viewport; empty for none). Kept valid by EditorUi each frame.
    std::string selectedMaterial{kDefaultMaterialId};
    std::string selectedPart;
    // Texture maps: the slot the Material panel's Replace... browses for, and the slot whose row
    // the mouse was over in the last frame (an image dropped on the window goes there, else to map_Kd).
    MapSlot browsingMapSlot = MapSlot::Diffuse;
    std::optional<MapSlot> hoveredMapSlot;
    std::array<UiRect, kMapSlotCount> mapRows{}; // each map row's rectangle in the last frame (w 0: not shown)
    // The map row at a point of the window (a file dropped there), if any.
    std::optional<MapSlot> mapSlotAt(ImVec2 point) const {
        for (std::size_t i = 0; i < mapRows.size(); ++i)
            if (mapRows[i].w > 0.0f && mapRows[i].contains(point)) return kMapSlots[i].slot;
        return std::nullopt;
    }
    bool showHelp = false;
    bool showMessages = false;      // the message log (View > Messages, or the bar's button)
    std::size_t unseenProblems = 0; // warnings and errors posted since the log was last shown
    void openMessageLog() {
        showMessages = true;
        unseenProblems = 0;
    }

    std::array<float, 240> frameTimesMs{}; // ring buffer for the View panel's graph
    std::vector<std::string> historyLabels; // the History panel's lines, remade when the document changes
    std::uint64_t historyLabelsRevision = ~std::uint64_t{0};
    int frameTimeCursor = 0;

    // Text fields kept between frames.
    // sessionPath: where Save session writes the recording; playbackPath: the session Open for
    // playback reads. Two fields, so opening a session to watch never makes it the file a save replaces.
    std::string openPath, exportPath = "scene.glb", presetName = "My material", presetFilePath, mtlPath, sessionPath = "session.json", playbackPath,
                                        snapshotName = "snapshot-1", screenshotPath = "phong-screenshot.png";
    int screenshotSize[2] = {1920, 1080};
    float viewportAspect = 16.0f / 9.0f; // of the display, for framing a model when it opens
    std::string pendingOverwrite; // preset name waiting for the overwrite confirmation
    Confirmation pending;            // asked in a modal until answered
    FileBrowser fileBrowser;         // File > Open and Save session as
    bool quitConfirmed = false;      // the user chose to quit (nothing to lose, or said so)
    SavedRecording savedRecording; // the recording a file holds, and which file
    SceneFile sceneFile;           // the document's own file, if it has one
    std::string materialName;        // the Rename popup's field
    std::string newFolderName;       // the file browser's New folder field
    MapFiles exportMaps = MapFiles::CopyBeside; // an OBJ export's maps: copied beside the MTL, or referenced
    std::string presetRenameFrom, presetRenameTo; // the Rename preset popup's preset and field
    // The Presets panel's Measured group: which fits it shows, and the one waiting for the
    // question whether to turn on what it was fitted with.
    ShadingModel measuredPresetShading = ShadingModel::BlinnPhong;
    std::optional<MeasuredPreset> pendingMeasuredPreset;
    std::string replacementMaterial; // the Delete popup's choice

    WidgetRects* widgetRects = nullptr;           // attached by UI tests only
    std::set<std::string>* editedPaths = nullptr; // UI tests: every property path an edit widget was bound to

    void post(Message::Level level, std::string text);
    void postWarnings(const Diagnostics& diagnostics);
    // Runs a command; an InputError becomes an error message and the scene stays as it was. A step
    // that would change nothing is not made.
    bool execute(std::unique_ptr<Command> command, EditMode mode = EditMode::Step);
    // Notes the last widget's rectangle under `name` when a test is watching.
    void note(std::string_view name) const;
    // The same for an edit widget bound to the property `path`, which is also noted as a path.
    void notePath(std::string_view path) const;
    const std::vector<Material>& presetsInFolder();
    // The parts of the model on screen (empty while it is not loaded); never loads a file.
    std::span<const MeshPart> parts() const;
    // Selects `part` and the material it is drawn with.
    void selectPart(const std::string& part);
    UnsavedWork unsavedWork();
    // Quits at once when nothing would be lost; asks first otherwise (unsavedWork()).
    void requestQuit();
    // Called when the recording was written to `path`: what it holds now is saved.
    void recordingSaved(const std::filesystem::path& path) {
        savedRecording = {document.recordingGeneration(), document.recordingRevision(),
                          std::filesystem::absolute(path).lexically_normal()};
    }
    // Whether a file holds the recording as it is now.
    bool recordingIsSaved() const {
        return savedRecording.generation == document.recordingGeneration() &&
               savedRecording.revision == document.recordingRevision();
    }
    // Whether saving the recording to `path` would replace a file that does not hold this
    // recording: another file, one holding an earlier recording, or the session opened for
    // playback (never a save target without a question naming it).
    bool saveWouldReplaceAFile(const std::filesystem::path& path) const;
};

} // namespace phong
