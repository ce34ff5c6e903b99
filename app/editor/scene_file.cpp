#include "scene_file.h"

#include "file_actions.h"
#include "panels.h"

#include "phong/core/session.h"

namespace phong {
namespace {

std::filesystem::path normalised(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    return (ec ? path : absolute).lexically_normal();
}

// Its own entry in Open recent, as a file chosen in the browser gets (FileBrowser::remember).
void remember(EditorContext& c, const std::filesystem::path& path) {
    try {
        c.fileBrowser.recentFile = c.paths.recentFiles();
        c.fileBrowser.recent = loadRecentFiles(c.fileBrowser.recentFile);
        c.fileBrowser.remember(path);
    } catch (const InputError& e) {
        c.post(Message::Level::Warning, std::string(e.what()) + " (the recent files are not kept)");
    }
}

// Whether the scene's own file would lose changes; then the question is asked instead.
bool asksBeforeClosing(EditorContext& c, const std::filesystem::path& next) {
    if (c.sceneFile.path.empty() || !sceneIsModified(c)) return false;
    c.pending = Confirmation{Confirmation::Kind::CloseUnsavedScene, next, {}};
    return true;
}

void becomeFile(EditorContext& c, const std::filesystem::path& path, const Scene& scene) {
    c.sceneFile.path = path;
    c.sceneFile.saved = scene;
    c.sceneFile.comparedRevision = ~std::uint64_t{0};
}

} // namespace

bool sceneIsModified(EditorContext& c) {
    SceneFile& f = c.sceneFile;
    if (f.comparedRevision != c.document.revision()) {
        f.modified = !(c.document.scene() == f.saved);
        f.comparedRevision = c.document.revision();
    }
    return f.modified;
}

const std::string& windowTitle(EditorContext& c) {
    SceneFile& f = c.sceneFile;
    const bool modified = sceneIsModified(c);
    if (f.title.empty() || f.titlePath != f.path || f.titleModified != modified) {
        f.title = (f.path.empty() ? std::string("untitled") : f.path.filename().string()) + (modified ? "*" : "") +
                  " - Phong material editor";
        f.titlePath = f.path;
        f.titleModified = modified;
    }
    return f.title;
}

void saveSceneAs(EditorContext& c, const std::filesystem::path& path) {
    const std::filesystem::path target = normalised(path);
    try {
        c.document.endEdit();
        saveSession(target, Session{c.document.scene(), {}});
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
        return;
    } catch (const std::exception& e) {
        c.post(Message::Level::Error, target.string() + ": not saved: " + e.what());
        return;
    }
    becomeFile(c, target, c.document.scene());
    c.post(Message::Level::Info, "Saved the scene to " + target.string());
    remember(c, target);
}

std::filesystem::path saveAsStartingPath(const EditorContext& c) {
    if (!c.sceneFile.path.empty()) return c.sceneFile.path;
    const ModelSource& model = c.document.scene().model;
    return model.isFile() ? std::filesystem::path(model.filePath).parent_path() / "scene.json" : std::filesystem::path("scene.json");
}

void saveScene(EditorContext& c) {
    if (c.sceneFile.path.empty()) {
        openFileBrowser(c, BrowseFor::SaveScene, saveAsStartingPath(c));
        return;
    }
    saveSceneAs(c, c.sceneFile.path);
}

void openSceneFile(EditorContext& c, const std::filesystem::path& path, bool confirmed) {
    if (!confirmed && asksBeforeClosing(c, path)) return;
    const std::filesystem::path target = normalised(path);
    try {
        Diagnostics d;
        Session file = loadSession(target, &d);
        if (!file.events.empty())
            throw InputError(located(target.string(), "a recording of " + counted(file.events.size(), "event") +
                                                          ", not a scene: open it for playback"));
        c.meshes.get(file.scene.model, &d); // a model that cannot be read fails here, before anything changes
        c.postWarnings(d);
        c.playback = Playback{};
        c.document.reset(file.scene);
        becomeFile(c, target, c.document.scene());
        c.selectedPart.clear();
        c.selectedLight = -1;
        c.post(Message::Level::Info, "Opened the scene " + target.string());
        remember(c, target);
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what()); // the scene stays as it was
    }
}

void newScene(EditorContext& c, bool confirmed) {
    if (!confirmed && asksBeforeClosing(c, {})) return;
    c.document.endEdit();
    // One undo step back to everything the editor starts with.
    c.execute(std::make_unique<CompositeCommand>("New scene", sceneDifference(c.document.scene(), starterScene())));
    c.selectedPart.clear();
    c.selectedLight = -1;
    forgetSceneFile(c);
    c.sceneFile.saved = starterScene();
}

void forgetSceneFile(EditorContext& c) {
    c.sceneFile.path.clear();
    c.sceneFile.saved = c.document.scene();
    c.sceneFile.comparedRevision = ~std::uint64_t{0};
}

} // namespace phong
