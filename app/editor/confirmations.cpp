// The questions asked before work is thrown away: replacing an edited scene with a playback,
// quitting with unsaved work (a recording, an edited preset), deleting a preset's file. One modal at a time,
// from EditorContext::pending; Escape or Cancel keeps everything as it was.
#include "file_actions.h"
#include "panels.h"
#include "scene_file.h"

#include <cmath>

namespace phong {
namespace {

constexpr const char* kTitle = "Are you sure?###confirm";

void answered(EditorContext& c) {
    c.pending = Confirmation{};
    ImGui::CloseCurrentPopup();
}

void askReplaceScene(EditorContext& c) {
    ImGui::Text("Playing back %s replaces the scene and its %zu undo steps.", c.pending.file.filename().c_str(),
                c.document.history().size());
    if (ImGui::Button("Open for playback")) {
        const std::filesystem::path file = c.pending.file;
        answered(c);
        openSession(c, file, /*confirmed=*/true);
    }
    c.note("confirm.yes");
}

// Saves what unsavedWork() lists; false (with the messages saying why) when something failed.
bool saveUnsavedWork(EditorContext& c, const UnsavedWork& work) {
    const auto failed = [&](std::size_t before) {
        for (std::size_t i = before; i < c.messages.size(); ++i)
            if (c.messages[i].level == Message::Level::Error) return true;
        return false;
    };
    const std::size_t before = c.messages.size();
    if (!work.sceneFile.empty()) saveSceneAs(c, work.sceneFile);
    if (work.recordingEvents > 0) saveRecording(c, c.sessionPath, /*confirmed=*/true); // the dialog said it replaces
    for (const UnsavedWork::EditedPreset& p : work.presets) {
        try {
            c.userPresets.save(c.document.scene().material(p.materialId));
            c.post(Message::Level::Info, "Saved preset \"" + p.preset + "\"");
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what());
        }
    }
    c.userPresetsStale = true;
    return !failed(before);
}

void askQuit(EditorContext& c) {
    const UnsavedWork work = c.unsavedWork();
    ImGui::TextUnformatted("Quitting now loses:");
    if (!work.sceneFile.empty())
        ImGui::BulletText("the changes to the scene since it was saved to %s", work.sceneFile.c_str());
    if (work.recordingEvents > 0) {
        ImGui::BulletText("the recording's %zu events (%s), not saved to %s", work.recordingEvents,
                          c.document.isRecording() ? "recording" : "stopped", c.sessionPath.c_str());
        if (work.recordingReplacesAFile)
            ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "    Save replaces the file %s that is there now", c.sessionPath.c_str());
    }
    for (const UnsavedWork::EditedPreset& p : work.presets)
        ImGui::BulletText("the edits of material %s since the preset \"%s\" was applied (its file is older)",
                          p.label.c_str(), p.preset.c_str());
    ImGui::TextDisabled("The scene itself is kept for the next start.");
    if (ImGui::Button(work.presets.empty() ? "Save and quit" : "Save all and quit")) {
        const bool saved = saveUnsavedWork(c, work);
        answered(c);
        c.quitConfirmed = saved; // a failed save keeps the editor open, with its message
    }
    c.note("confirm.save");
    ImGui::SameLine();
    if (ImGui::Button("Discard and quit")) {
        answered(c);
        c.quitConfirmed = true;
    }
    c.note("confirm.yes");
}

void askOverwriteSession(EditorContext& c) {
    ImGui::Text("%s is there already. Replace it with this recording's %zu events?", c.pending.file.string().c_str(),
                c.document.recording().events.size());
    ImGui::TextDisabled("What it holds now is lost.");
    if (ImGui::Button("Replace")) {
        const std::filesystem::path file = c.pending.file;
        answered(c);
        saveRecording(c, file, /*confirmed=*/true);
    }
    c.note("confirm.yes");
}

// File > New or opening another scene while the scene's file lacks its changes.
void askCloseUnsavedScene(EditorContext& c) {
    ImGui::Text("%s has changes that are not saved.", c.sceneFile.path.filename().c_str());
    ImGui::TextDisabled("%s", c.sceneFile.path.c_str());
    const auto proceed = [&](bool save) {
        const std::filesystem::path next = c.pending.file;
        answered(c);
        if (save) {
            saveSceneAs(c, c.sceneFile.path);
            if (sceneIsModified(c)) return; // the save failed: its message says why, and nothing is closed
        }
        if (next.empty()) {
            newScene(c, /*confirmed=*/true);
        } else {
            openSceneFile(c, next, /*confirmed=*/true);
        }
    };
    if (ImGui::Button("Save")) proceed(true);
    c.note("confirm.save");
    ImGui::SameLine();
    if (ImGui::Button("Discard changes")) proceed(false);
    c.note("confirm.yes");
}

void askDeletePreset(EditorContext& c) {
    ImGui::Text("Delete the preset \"%s\"? Its file is removed:", c.pending.name.c_str());
    ImGui::TextDisabled("%s", c.userPresets.pathFor(c.pending.name).c_str());
    if (ImGui::Button("Delete")) {
        const std::string name = c.pending.name;
        answered(c);
        if (c.userPresets.remove(name)) c.post(Message::Level::Info, "Deleted preset \"" + name + "\"");
        c.userPresetsStale = true;
    }
    c.note("confirm.yes");
}

} // namespace

// A model read in the background: its file, how long so far, and Cancel (the scene stays).
void drawModelLoading(EditorContext& c) {
    constexpr const char* kLoading = "Opening a model###loading";
    if (!c.loading.active()) {
        if (ImGui::IsPopupOpen(kLoading) && ImGui::BeginPopupModal(kLoading)) { // done: the dialog goes
            ImGui::CloseCurrentPopup();
            ImGui::EndPopup();
        }
        return;
    }
    if (!ImGui::IsPopupOpen(kLoading)) ImGui::OpenPopup(kLoading);
    if (!ImGui::BeginPopupModal(kLoading, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("Reading %s (%.0f MiB)", c.loading.path.filename().c_str(), static_cast<double>(c.loading.bytes) / (1024.0 * 1024.0));
    const double seconds = ImGui::GetTime() - c.loading.startedAt;
    // The reader says nothing of how far it is: a bar that moves shows it is working.
    const float sweep = static_cast<float>(std::fmod(seconds, 2.0) / 2.0);
    ImGui::ProgressBar(sweep, ImVec2(320.0f * uiScale(), 0.0f), "");
    ImGui::SameLine();
    ImGui::Text("%.1f s", seconds);
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
        cancelModelLoad(c);
        ImGui::CloseCurrentPopup();
    }
    c.note("loading.cancel");
    ImGui::EndPopup();
}

void drawConfirmations(EditorContext& c) {
    drawModelLoading(c);
    if (c.pending.kind == Confirmation::Kind::None) return;
    if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    switch (c.pending.kind) {
    case Confirmation::Kind::ReplaceSceneWithPlayback: askReplaceScene(c); break;
    case Confirmation::Kind::QuitWithUnsavedWork: askQuit(c); break;
    case Confirmation::Kind::DeletePreset: askDeletePreset(c); break;
    case Confirmation::Kind::OverwriteSession: askOverwriteSession(c); break;
    case Confirmation::Kind::CloseUnsavedScene: askCloseUnsavedScene(c); break;
    case Confirmation::Kind::None: break;
    }
    if (c.pending.kind != Confirmation::Kind::None) {
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) answered(c);
        c.note("confirm.cancel");
    }
    ImGui::EndPopup();
}

} // namespace phong
