// The questions asked before work is thrown away: replacing an edited scene with a playback,
// quitting while a recording holds unsaved events, deleting a preset's file. One modal at a time,
// from EditorContext::pending; Escape or Cancel keeps everything as it was.
#include "file_actions.h"
#include "panels.h"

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

void askQuit(EditorContext& c) {
    ImGui::Text("The recording holds %zu events that are not saved.", c.document.recording().events.size());
    if (ImGui::Button("Save and quit")) {
        const std::size_t before = c.messages.size();
        saveRecording(c, c.sessionPath);
        const bool saved = c.messages.size() > before && c.messages.back().level == Message::Level::Info;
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
    ImGui::TextDisabled("Saved as %s (the Session panel's file).", c.sessionPath.c_str());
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

void drawConfirmations(EditorContext& c) {
    if (c.pending.kind == Confirmation::Kind::None) return;
    if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    switch (c.pending.kind) {
    case Confirmation::Kind::ReplaceSceneWithPlayback: askReplaceScene(c); break;
    case Confirmation::Kind::QuitWhileRecording: askQuit(c); break;
    case Confirmation::Kind::DeletePreset: askDeletePreset(c); break;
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
