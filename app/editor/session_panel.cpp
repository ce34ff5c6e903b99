// Session: record / stop, snapshots, save; open a session and play it back in the window
// (play, pause, step, scrub), so the user sees what the headless replay will render.
#include "file_actions.h"
#include "panels.h"

namespace phong {
namespace {

void drawRecording(EditorContext& c) {
    Document& doc = c.document;
    if (!doc.isRecording()) {
        if (ImGui::Button("Record")) startRecording(c);
    } else {
        ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.7f, 0.15f, 0.15f, 1.0f));
        if (ImGui::Button("Stop")) doc.stopRecording();
        ImGui::PopStyleColor();
    }
    c.note("session.record");
    ImGui::SameLine();
    ImGui::Text("%s, %zu events", doc.isRecording() ? "recording" : "stopped", doc.recording().events.size());

    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
    ImGui::InputText("##snapshot", &c.snapshotName);
    c.note("session.snapshot_name");
    ImGui::SameLine();
    if (!doc.isRecording()) ImGui::BeginDisabled();
    if (ImGui::Button("Add snapshot")) {
        try {
            doc.addSnapshot(c.snapshotName);
            c.post(Message::Level::Info, "Snapshot \"" + c.snapshotName + "\" added");
            // Suggest the next name: snapshot-1 -> snapshot-2.
            const auto dash = c.snapshotName.find_last_of('-');
            if (dash != std::string::npos && dash + 1 < c.snapshotName.size() &&
                std::isdigit(static_cast<unsigned char>(c.snapshotName[dash + 1])))
                c.snapshotName = c.snapshotName.substr(0, dash + 1) + std::to_string(std::stoi(c.snapshotName.substr(dash + 1)) + 1);
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what());
        }
    }
    if (!doc.isRecording()) ImGui::EndDisabled();
    c.note("session.add_snapshot");

    // One field per button, each saying what it is for: the file a save writes is never the one
    // a playback was opened from unless the user types it there.
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    ImGui::InputText("save to##session", &c.sessionPath);
    c.note("session.path");
    ImGui::SameLine();
    if (ImGui::Button("Save session")) saveRecording(c, c.sessionPath);
    c.note("session.save");
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    ImGui::InputText("play back##session", &c.playbackPath);
    c.note("session.playback_path");
    ImGui::SameLine();
    if (c.playbackPath.empty()) ImGui::BeginDisabled();
    if (ImGui::Button("Open for playback")) openSession(c, c.playbackPath);
    if (c.playbackPath.empty()) ImGui::EndDisabled();
    c.note("session.open");
}

void drawPlayback(EditorContext& c) {
    Playback& p = c.playback;
    if (!p.player) {
        ImGui::TextDisabled("Open a session to play it back here.");
        return;
    }
    ImGui::TextDisabled("%s", p.file.string().c_str());
    if (ImGui::Button(p.playing ? "Pause" : "Play")) {
        p.playing = !p.playing;
        if (p.player->done() && p.playing) p.player->rewind(c.document);
        p.nextEventAt = ImGui::GetTime();
    }
    ImGui::SameLine();
    const bool done = p.player->done();
    if (done) ImGui::BeginDisabled();
    if (ImGui::Button("Step")) {
        p.playing = false;
        try {
            p.player->step(c.document);
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what());
        }
    }
    if (done) ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Rewind")) {
        p.playing = false;
        p.player->rewind(c.document);
    }
    int position = static_cast<int>(p.player->position());
    if (ImGui::SliderInt("event", &position, 0, static_cast<int>(p.player->size()))) {
        p.playing = false;
        try {
            p.player->seek(c.document, static_cast<std::size_t>(position));
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what());
        }
    }
    if (p.player->position() > 0) {
        if (p.lastEventLabelPosition != p.player->position()) { // made when the position changes, not per frame
            p.lastEventLabel = p.session->events[p.player->position() - 1].toJson({}).dump().substr(0, 80);
            p.lastEventLabelPosition = p.player->position();
        }
        ImGui::TextDisabled("last: %s", p.lastEventLabel.c_str());
    }
}

} // namespace

// Advances a playing session by the recorded timing (at most one event a frame).
void advancePlayback(EditorContext& c) {
    Playback& p = c.playback;
    if (!p.player || !p.playing) return;
    if (p.player->done()) {
        p.playing = false;
        return;
    }
    const double now = ImGui::GetTime();
    if (now < p.nextEventAt) return;
    const std::size_t index = p.player->position();
    try {
        p.player->step(c.document);
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
        p.playing = false;
        return;
    }
    const auto& events = p.session->events;
    const double gap = index + 1 < events.size() ? events[index + 1].t - events[index].t : 0.0;
    p.nextEventAt = now + std::clamp(gap, 0.05, 2.0); // recorded pace, kept watchable
}

void drawSessionPanel(EditorContext& c) {
    drawRecording(c);
    sectionHeading("Playback");
    drawPlayback(c);
}

} // namespace phong
