#include "phong/core/document.h"

#include "phong/core/scene_json.h"

#include <algorithm>

namespace phong {

double Document::steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Document::Document(Scene scene, Clock clock) : scene_(std::move(scene)), clock_(std::move(clock)) {}

void Document::execute(std::unique_ptr<Command> command, EditMode mode) {
    std::shared_ptr<Command> recorded = recording_on_ ? std::shared_ptr<Command>(command->clone()) : nullptr;
    const bool merged = history_.execute(scene_, std::move(command), mode == EditMode::Continue);
    ++revision_;
    // A new step made after undoing past the recording's start belongs to the recording.
    recordingBase_ = std::min(recordingBase_, history_.cursor() - 1);
    if (recording_on_) {
        // A merged drag is one event holding its latest value, as it is one undo step.
        SessionEvent event{SessionEvent::Kind::Edit, 0.0, std::move(recorded), {}};
        record(std::move(event), merged);
    }
}

bool Document::undo() {
    // Undoing a step made before the recording began cannot replay as "undo" (the replay has no
    // such step): it is recorded as the edits that give the same scene.
    const bool beforeRecording = recording_on_ && history_.cursor() <= recordingBase_;
    const Scene before = beforeRecording ? scene_ : Scene();
    if (!history_.undo(scene_)) return false;
    ++revision_;
    if (beforeRecording) {
        recordDifference(before);
    } else if (recording_on_) {
        record(SessionEvent{SessionEvent::Kind::Undo, 0.0, nullptr, {}}, false);
    }
    return true;
}

bool Document::redo() {
    const bool beforeRecording = recording_on_ && history_.cursor() < recordingBase_;
    const Scene before = beforeRecording ? scene_ : Scene();
    if (!history_.redo(scene_)) return false;
    ++revision_;
    if (beforeRecording) {
        recordDifference(before);
    } else if (recording_on_) {
        record(SessionEvent{SessionEvent::Kind::Redo, 0.0, nullptr, {}}, false);
    }
    return true;
}

void Document::recordDifference(const Scene& before) {
    for (std::unique_ptr<Command>& edit : sceneDifference(before, scene_))
        record(SessionEvent{SessionEvent::Kind::Edit, 0.0, std::shared_ptr<const Command>(std::move(edit)), {}}, false);
}

void Document::reset(Scene scene) {
    scene_ = std::move(scene);
    history_.clear();
    recordingBase_ = 0;
    ++revision_;
    recording_on_ = false;
}

void Document::startRecording() {
    recording_ = Session{scene_, {}};
    recording_on_ = true;
    recordingStart_ = clock_();
    recordingBase_ = history_.cursor();
    history_.seal(); // an edit before the recording began is not continued by one inside it
}

void Document::addSnapshot(const std::string& name) {
    if (!isSafeSnapshotName(name))
        throw InputError(quote(name) + " is not a safe snapshot name (1 to 100 of A-Z a-z 0-9 _ - ., not starting with '.')");
    for (const SessionEvent& e : recording_.events)
        if (e.kind == SessionEvent::Kind::Snapshot && e.snapshotName == name)
            throw InputError("a snapshot named \"" + name + "\" is already in the recording");
    if (recording_on_) record(SessionEvent{SessionEvent::Kind::Snapshot, 0.0, nullptr, name}, false);
}

void Document::record(SessionEvent event, bool replaceLast) {
    event.t = clock_() - recordingStart_;
    // History only merges into the top step, which is the last recorded edit: undo, redo and
    // startRecording() all seal it first.
    if (replaceLast && !recording_.events.empty() && recording_.events.back().kind == SessionEvent::Kind::Edit) {
        recording_.events.back() = std::move(event);
    } else {
        recording_.events.push_back(std::move(event));
    }
}

// --- SessionPlayer ---

void SessionPlayer::rewind(Document& document) {
    document.reset(session_->scene);
    position_ = 0;
}

const SessionEvent& SessionPlayer::step(Document& document) {
    const SessionEvent& event = session_->events.at(position_);
    const std::string where = "events[" + std::to_string(position_) + "]";
    try {
        switch (event.kind) {
        case SessionEvent::Kind::Edit: document.execute(event.command->clone(), EditMode::Step); break;
        case SessionEvent::Kind::Undo:
            if (!document.undo()) throw InputError("undo with nothing to undo");
            break;
        case SessionEvent::Kind::Redo:
            if (!document.redo()) throw InputError("redo with nothing to redo");
            break;
        case SessionEvent::Kind::Snapshot: break;
        }
    } catch (const InputError& e) {
        throw InputError(located(where, e.what()));
    }
    ++position_;
    return event;
}

void SessionPlayer::seek(Document& document, std::size_t position) {
    rewind(document);
    while (position_ < position && !done()) step(document);
}

} // namespace phong
