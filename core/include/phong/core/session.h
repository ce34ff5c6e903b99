#pragma once
// Sessions: a starting scene and a list of events, the phong-session format
// (docs/file-formats.md). The editor records them; the headless mode replays them.
#include "phong/core/command.h"
#include "phong/core/diagnostics.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace phong {

// Version 2 added materials by id (scene.materials, model.assign, materials.<id> paths,
// load_preset's "material"); version 1 files keep their meaning: one material for the whole model.
// Version 3: a bare id in a property path ends at its first dot, an id holding dots is bracketed
// (materials["Material.001"].kd; property_path.h), so a path addresses one thing whatever ids
// the scene has; version 1 and 2 paths keep their resolution against the scene's ids.
// Version 4 added the display transform (exposure, tone_map): a file before it has neither and
// means 0 EV and no tone map, the image it always made.
inline constexpr int kSessionVersion = 4;

struct SessionEvent {
    enum class Kind { Edit, Undo, Redo, Snapshot };
    Kind kind = Kind::Edit;
    double t = 0.0;                         // seconds since recording began
    std::shared_ptr<const Command> command; // for Edit: a prototype, cloned when applied
    std::string snapshotName;               // for Snapshot

    Json toJson(const std::filesystem::path& baseDir) const;
};

struct Session {
    Scene scene = defaultScene();
    std::vector<SessionEvent> events;

    bool hasSnapshots() const;
};

// Snapshot names become file names: 1..100 of [A-Za-z0-9_.-], not starting with '.'.
bool isSafeSnapshotName(const std::string& name);

// Reads and checks a whole session: its JSON, every event, every file it names, and a dry run of
// every event on a scratch copy (so an unknown light id or an undo with nothing to undo is found
// before anything is drawn). Throws InputError naming the file and the event.
// Warns about every part assignment (the scene's, or made by an event) naming a part the model
// at that point does not have: it changes nothing, and is likely a typo or another model's part.
// The models must be in `meshes` (modelsShownBy's); one warning per part and model.
void warnAboutUnknownParts(const Session& session, const MeshCache& meshes, const std::string& file, Diagnostics& diagnostics);

Session loadSession(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
Session sessionFromJson(const Json& root, const JsonContext& context);
void checkSession(const Session& session, const std::string& file);

// Every model the session shows (its scene's and each load_model's or set's), in order, once
// each: what a replay loads before drawing anything. The session must have passed checkSession.
std::vector<ModelSource> modelsShownBy(const Session& session);

Json sessionToJson(const Session& session, const std::filesystem::path& baseDir);
void saveSession(const std::filesystem::path& path, const Session& session); // atomic

} // namespace phong
