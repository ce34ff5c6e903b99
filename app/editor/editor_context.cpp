#include "editor_context.h"

#include "scene_file.h"

#include <algorithm>

namespace phong {

void EditorContext::post(Message::Level level, std::string text) {
    messages.push_back({level, std::move(text), ImGui::GetTime()});
    while (messages.size() > 200) messages.pop_front();
    if (level != Message::Level::Info) ++unseenProblems;
}

void EditorContext::postWarnings(const Diagnostics& diagnostics) {
    for (const std::string& w : diagnostics.warnings) post(Message::Level::Warning, w);
}

bool EditorContext::execute(std::unique_ptr<Command> command, EditMode mode) {
    try {
        // A click that changes nothing makes no step (a drag's steps merge, so they are not probed).
        // Only here, in the editor: a session's events keep their steps, so its undos mean what they did.
        if (mode == EditMode::Step) {
            Scene probe = document.scene();
            command->clone()->apply(probe);
            if (probe == document.scene()) return true;
        }
        document.execute(std::move(command), mode);
        return true;
    } catch (const InputError& e) {
        post(Message::Level::Error, e.what());
        return false;
    }
}

void EditorContext::note(std::string_view name) const {
    if (widgetRects) (*widgetRects)[std::string(name)] = WidgetRect{ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
}

void EditorContext::notePath(std::string_view path) const {
    note(path);
    if (editedPaths) editedPaths->insert(std::string(path));
}

const std::vector<Material>& EditorContext::presetsInFolder() {
    if (userPresetsStale) {
        Diagnostics d;
        userPresetList = userPresets.list(&d);
        postWarnings(d);
        userPresetsStale = false;
    }
    return userPresetList;
}

std::span<const MeshPart> EditorContext::parts() const {
    const MeshData* mesh = meshes.find(document.scene().model);
    return mesh ? std::span<const MeshPart>(mesh->parts) : std::span<const MeshPart>();
}

UnsavedWork EditorContext::unsavedWork() {
    UnsavedWork work;
    // An untitled scene is kept for the next start (last-scene.json); a scene file's changes are not in it.
    if (!sceneFile.path.empty() && sceneIsModified(*this)) work.sceneFile = sceneFile.path;
    const std::size_t events = document.recording().events.size();
    // Stopped or not: a recording is the user's work until a file holds it.
    if (events > 0 && !recordingIsSaved()) {
        work.recordingEvents = events;
        work.recordingReplacesAFile = saveWouldReplaceAFile(sessionPath);
    }
    const std::vector<Material>& mine = presetsInFolder();
    for (const auto& [id, material] : document.scene().materials) {
        const auto preset = std::find_if(mine.begin(), mine.end(), [&](const Material& p) { return p.name == material.name; });
        if (preset != mine.end() && !(*preset == material))
            work.presets.push_back({id, material.name, material.name == id ? id : material.name + " (" + id + ")"});
    }
    return work;
}

bool EditorContext::saveWouldReplaceAFile(const std::filesystem::path& path) const {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return false;
    const std::filesystem::path target = std::filesystem::absolute(path).lexically_normal();
    if (playback.player && std::filesystem::absolute(playback.file).lexically_normal() == target) return true;
    return target != savedRecording.path || savedRecording.generation != document.recordingGeneration();
}

void EditorContext::requestQuit() {
    if (unsavedWork().any()) {
        pending = Confirmation{Confirmation::Kind::QuitWithUnsavedWork, {}, {}};
    } else {
        quitConfirmed = true;
    }
}

void EditorContext::selectPart(const std::string& part) {
    selectedPart = part;
    for (const MeshPart& p : parts())
        if (p.name == part) selectedMaterial = document.scene().materialIdForPart(p.name, p.material);
}

} // namespace phong
