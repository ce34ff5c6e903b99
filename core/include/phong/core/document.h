#pragma once
// The document the editor works on: the scene, its undo history and the session recorder.
// Every change goes through execute(), undo() or redo(), so the history and a recording see
// the same edits, and revision() tells views when to refresh.
#include "phong/core/history.h"
#include "phong/core/scene.h"
#include "phong/core/session.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>

namespace phong {

enum class EditMode {
    Step,     // one undo step
    Continue, // part of a drag: merged with the open step of the same target
};

// Whether camera, debug-view and output edits (Command::changesViewOnly) are undo steps. They are
// not in the editor and in version-2 sessions; version-1 sessions were written when they were.
enum class ViewChanges { AreNotUndoSteps, AreUndoSteps };

class Document {
public:
    using Clock = std::function<double()>; // seconds, any origin

    explicit Document(Scene scene = defaultScene(), Clock clock = steadySeconds,
                      ViewChanges viewChanges = ViewChanges::AreNotUndoSteps);

    const Scene& scene() const { return scene_; }
    const History& history() const { return history_; }
    std::uint64_t revision() const { return revision_; }

    // Throws InputError with the scene untouched. A view change is applied and recorded without
    // an undo step (and leaves what can be redone as it was).
    void execute(std::unique_ptr<Command> command, EditMode mode = EditMode::Step);
    void endEdit() {
        history_.seal();
        viewDragOpen_ = false;
    }
    bool undo();
    bool redo();
    // Starts over from `scene` with an empty history (opening a session or a saved scene).
    void reset(Scene scene);

    void startRecording();
    // The recording so far (or the last one, after stopRecording()).
    const Session& recording() const { return recording_; }
    void stopRecording() { recording_on_ = false; }
    bool isRecording() const { return recording_on_; }
    // Which recording this is: each startRecording() begins a new one, so a file that held the
    // last recording does not hold this one.
    std::uint64_t recordingGeneration() const { return recordingGeneration_; }
    // Changes whenever the recording does (an event added or merged, a new recording), and only
    // then: what a file holds is still the recording when this is what it was at the save.
    std::uint64_t recordingRevision() const { return recordingRevision_; }
    void addSnapshot(const std::string& name); // throws InputError for an unsafe name

    static double steadySeconds();

private:
    void record(SessionEvent event, bool replaceLast);
    void recordDifference(const Scene& sceneBefore);
    void executeViewChange(std::unique_ptr<Command> command, EditMode mode);

    Scene scene_;
    History history_;
    Clock clock_;
    ViewChanges viewChanges_;
    bool viewDragOpen_ = false; // the last recorded event is a view drag that the next Continue joins
    std::uint64_t revision_ = 0;
    Session recording_;
    bool recording_on_ = false;
    std::uint64_t recordingGeneration_ = 0;
    std::uint64_t recordingRevision_ = 0;
    double recordingStart_ = 0.0;
    std::size_t recordingBase_ = 0; // history steps below this index were made before the recording
};

// Steps through a session's events on a document, for the headless replay and the editor's
// playback. Each edit event is one undo step.
class SessionPlayer {
public:
    explicit SessionPlayer(std::shared_ptr<const Session> session) : session_(std::move(session)) {}

    const Session& session() const { return *session_; }
    std::size_t position() const { return position_; }
    std::size_t size() const { return session_->events.size(); }
    bool done() const { return position_ >= size(); }

    // Puts the document at the session's starting scene.
    void rewind(Document& document);
    // Applies the next event and returns it. Throws InputError naming the event.
    const SessionEvent& step(Document& document);
    // Rewinds, then steps up to `position` events.
    void seek(Document& document, std::size_t position);

private:
    std::shared_ptr<const Session> session_;
    std::size_t position_ = 0;
};

} // namespace phong
