#include "phong/core/document.h"

#include "phong/core/scene_json.h"

#include <algorithm>

namespace phong {

double Document::steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Document::Document(Scene scene, Clock clock, ViewChanges viewChanges)
    : scene_(std::move(scene)), clock_(std::move(clock)), viewChanges_(viewChanges) {}

void Document::execute(std::unique_ptr<Command> command, EditMode mode) {
    if (viewChanges_ == ViewChanges::AreNotUndoSteps && command->changesViewOnly()) {
        executeViewChange(std::move(command), mode);
        return;
    }
    viewDragOpen_ = false;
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

void Document::executeViewChange(std::unique_ptr<Command> command, EditMode mode) {
    std::shared_ptr<Command> recorded = recording_on_ ? std::shared_ptr<Command>(command->clone()) : nullptr;
    command->apply(scene_); // throws with the scene untouched
    // An open slider drag is closed, so its next frame cannot fold into this event.
    history_.seal();
    ++revision_;
    const bool joinsDrag = mode == EditMode::Continue && viewDragOpen_;
    viewDragOpen_ = mode == EditMode::Continue;
    if (!recording_on_) return;
    if (joinsDrag && !recording_.events.empty() && recording_.events.back().kind == SessionEvent::Kind::Edit) {
        // A camera drag is one event holding its latest value, as a slider drag is.
        SessionEvent& last = recording_.events.back();
        std::unique_ptr<Command> merged = last.command->clone();
        if (merged->mergeWith(*recorded)) {
            last.command = std::move(merged);
            last.t = clock_() - recordingStart_;
            ++recordingRevision_;
            return;
        }
    }
    record(SessionEvent{SessionEvent::Kind::Edit, 0.0, std::move(recorded), {}}, false);
}

bool Document::undo() {
    viewDragOpen_ = false;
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
    viewDragOpen_ = false;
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
    viewDragOpen_ = false;
    ++revision_;
    recording_on_ = false;
}

void Document::startRecording() {
    recording_ = Session{scene_, {}};
    recording_on_ = true;
    ++recordingGeneration_;
    ++recordingRevision_;
    recordingStart_ = clock_();
    recordingBase_ = history_.cursor();
    endEdit(); // an edit before the recording began is not continued by one inside it
}

void Document::addSnapshot(const std::string& name) {
    if (!isSafeSnapshotName(name))
        throw InputError(quote(name) + " is not a safe snapshot name (1 to 100 of A-Z a-z 0-9 _ - ., not starting with '.')");
    for (const SessionEvent& e : recording_.events)
        if (e.kind == SessionEvent::Kind::Snapshot && e.snapshotName == name)
            throw InputError("a snapshot named \"" + name + "\" is already in the recording");
    viewDragOpen_ = false;
    if (recording_on_) record(SessionEvent{SessionEvent::Kind::Snapshot, 0.0, nullptr, name}, false);
}

void Document::record(SessionEvent event, bool replaceLast) {
    event.t = clock_() - recordingStart_;
    ++recordingRevision_;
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
