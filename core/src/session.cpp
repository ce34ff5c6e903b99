#include "phong/core/session.h"

#include "phong/core/atomic_file.h"
#include "phong/core/document.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <unistd.h>

namespace phong {

Json SessionEvent::toJson(const std::filesystem::path& baseDir) const {
    Json j;
    switch (kind) {
    case Kind::Edit: j = command->toJson(baseDir); break;
    case Kind::Undo: j = Json{{"op", "undo"}}; break;
    case Kind::Redo: j = Json{{"op", "redo"}}; break;
    case Kind::Snapshot: j = Json{{"op", "snapshot"}, {"name", snapshotName}}; break;
    }
    j["t"] = t;
    return j;
}

bool Session::hasSnapshots() const {
    return std::any_of(events.begin(), events.end(),
                       [](const SessionEvent& e) { return e.kind == SessionEvent::Kind::Snapshot; });
}

bool isSafeSnapshotName(const std::string& name) {
    if (name.empty() || name.size() > 100 || name.front() == '.') return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
}

namespace {

SessionEvent eventFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    SessionEvent event;
    if (const Json* t = member(value, "t")) {
        event.t = readNumber(*t, place / "t");
        if (event.t < 0.0) (place / "t").fail("must not be negative");
    }
    const Json* op = member(value, "op");
    if (!op) place.fail("missing \"op\"");
    const std::string name = readString(*op, place / "op");
    if (name == "undo" || name == "redo") {
        warnUnknownKeys(value, {"op", "t"}, place);
        event.kind = name == "undo" ? SessionEvent::Kind::Undo : SessionEvent::Kind::Redo;
    } else if (name == "snapshot") {
        warnUnknownKeys(value, {"op", "t", "name"}, place);
        event.kind = SessionEvent::Kind::Snapshot;
        const Json* snapshotName = member(value, "name");
        if (!snapshotName) place.fail("a snapshot needs a \"name\"");
        event.snapshotName = readString(*snapshotName, place / "name");
        if (!isSafeSnapshotName(event.snapshotName))
            (place / "name")
                .fail(quote(event.snapshotName) +
                      " is not a safe snapshot name (1 to 100 of A-Z a-z 0-9 _ - ., not starting with '.')");
    } else {
        event.kind = SessionEvent::Kind::Edit;
        event.command = commandFromJson(value, place);
    }
    return event;
}

// Cheap checks before a replay loads anything: the OBJ file is there and is a plain file.
// (Opening a FIFO to look would block; the full read comes when the model is loaded.)
void checkModelFile(const ModelSource& model, const std::string& where) {
    if (!model.isFile()) return;
    const std::string kind = notRegularFileKind(model.filePath);
    if (!kind.empty()) throw InputError(located(where, "OBJ file " + model.filePath + " is not a regular file (" + kind + ")"));
    if (::access(model.filePath.c_str(), R_OK) != 0)
        throw InputError(located(where, "OBJ file " + model.filePath + " is missing or cannot be read"));
}

// `NAME.diff.png` is where --expect writes the difference image of snapshot NAME.
void checkDiffNameCollisions(const Session& session, const Place& eventsPlace) {
    std::set<std::string> names;
    for (const SessionEvent& e : session.events)
        if (e.kind == SessionEvent::Kind::Snapshot) names.insert(e.snapshotName);
    for (std::size_t i = 0; i < session.events.size(); ++i) {
        const std::string& name = session.events[i].snapshotName;
        if (session.events[i].kind != SessionEvent::Kind::Snapshot || !name.ends_with(".diff")) continue;
        const std::string compared = name.substr(0, name.size() - 5);
        if (names.count(compared))
            (eventsPlace[i] / "name")
                .fail("snapshot name " + quote(name) + " would overwrite the difference image of snapshot " +
                      quote(compared) + " (" + compared + ".diff.png)");
    }
}

// Version 1 made camera, view and output edits undo steps; later versions do not. An undo or redo
// of a version-1 file that took such an edit back (or forward) is rewritten as the "set" it
// amounts to, so the session means in memory what it meant in its file, event for event (the
// snapshots keep their places). The other undos and redos are left alone: without view changes on
// it, the history holds the same edits in the same order at each event. Stops at the first edit
// that fails, which checkSession reports.
void keepVersion1ViewSteps(Session& session, const std::string& file) {
    Document v1(session.scene, [] { return 0.0; }, ViewChanges::AreUndoSteps);
    for (std::size_t i = 0; i < session.events.size(); ++i) {
        SessionEvent& event = session.events[i];
        const bool isUndo = event.kind == SessionEvent::Kind::Undo;
        if (event.kind == SessionEvent::Kind::Edit) {
            try {
                v1.execute(event.command->clone());
            } catch (const InputError&) {
                return;
            }
        } else if (isUndo || event.kind == SessionEvent::Kind::Redo) {
            const History& history = v1.history();
            if (isUndo ? !history.canUndo() : !history.canRedo())
                throw InputError(located(file, located("events[" + std::to_string(i) + "]",
                                                       isUndo ? "undo with nothing to undo" : "redo with nothing to redo")));
            const Command& step = history.at(isUndo ? history.cursor() - 1 : history.cursor());
            const auto* viewEdit = step.changesViewOnly() ? dynamic_cast<const SetPropertyCommand*>(&step) : nullptr;
            const std::string path = viewEdit ? viewEdit->path() : std::string();
            isUndo ? v1.undo() : v1.redo();
            if (viewEdit) {
                const JsonContext none;
                event.kind = SessionEvent::Kind::Edit;
                event.command = std::make_shared<SetPropertyCommand>(path, getProperty(v1.scene(), path, Place(none, path)));
            }
        }
    }
}

} // namespace

Session sessionFromJson(const Json& root, const JsonContext& fileContext) {
    JsonContext context = fileContext;
    context.version = checkFormatHeader(root, "phong-session", kSessionVersion, Place(fileContext, ""));
    const Place place(context, "");
    warnUnknownKeys(root, {"format", "version", "scene", "events"}, place);
    Session session;
    if (const Json* scene = member(root, "scene")) {
        // The model's materials first: the scene's values for their ids are read over them.
        MaterialMap brought;
        const Json* model = scene->is_object() ? member(*scene, "model") : nullptr;
        if (model && !readsOneMaterial(place)) {
            // Read quietly: its warnings come once, when the scene is read.
            JsonContext quiet = context;
            quiet.diagnostics = nullptr;
            const ModelSource source = modelFromJson(*model, Place(quiet, "scene.model"));
            if (source.useMtl) {
                checkModelFile(source, located(context.file, "scene.model"));
                try {
                    brought = modelMaterials(source, context.diagnostics);
                } catch (const InputError& e) {
                    (place / "scene" / "model").fail(e.what());
                }
            }
        }
        session.scene = sceneFromJson(*scene, place / "scene", defaultScene(), brought);
    }
    if (const Json* events = member(root, "events")) {
        const Place eventsPlace = place / "events";
        requireArray(*events, eventsPlace);
        std::set<std::string> snapshotNames;
        for (std::size_t i = 0; i < events->size(); ++i) {
            SessionEvent event = eventFromJson((*events)[i], eventsPlace[i]);
            if (event.kind == SessionEvent::Kind::Snapshot && !snapshotNames.insert(event.snapshotName).second)
                (eventsPlace[i] / "name").fail("snapshot name \"" + event.snapshotName + "\" is used twice");
            session.events.push_back(std::move(event));
        }
        checkDiffNameCollisions(session, eventsPlace);
        if (context.version < 2) keepVersion1ViewSteps(session, context.file);
    }
    return session;
}

void checkSession(const Session& session, const std::string& file) {
    checkModelFile(session.scene.model, located(file, "scene.model"));
    auto shared = std::make_shared<const Session>(session);
    Document scratch(session.scene, [] { return 0.0; });
    SessionPlayer player(shared);
    player.rewind(scratch);
    while (!player.done()) {
        const std::string where = located(file, "events[" + std::to_string(player.position()) + "]");
        try {
            player.step(scratch);
        } catch (const InputError& e) {
            throw InputError(located(file, e.what())); // the player's message names the event
        }
        if (session.events[player.position() - 1].kind == SessionEvent::Kind::Edit)
            checkModelFile(scratch.scene().model, where);
    }
}

std::vector<ModelSource> modelsShownBy(const Session& session) {
    std::vector<ModelSource> models{session.scene.model};
    Document scratch(session.scene, [] { return 0.0; });
    SessionPlayer player(std::make_shared<const Session>(session));
    player.rewind(scratch);
    while (!player.done()) {
        player.step(scratch);
        if (std::find(models.begin(), models.end(), scratch.scene().model) == models.end())
            models.push_back(scratch.scene().model);
    }
    return models;
}

void warnAboutUnknownParts(const Session& session, const MeshCache& meshes, const std::string& file, Diagnostics& diagnostics) {
    std::set<std::pair<std::string, std::string>> said; // (model, part)
    const auto check = [&](const Scene& scene, const std::string& where) {
        const MeshData* mesh = meshes.find(scene.model);
        if (!mesh) return;
        for (const auto& assignment : scene.assign) {
            const std::string& part = assignment.first; // (named, not bound: clang 14's lambdas cannot capture a binding)
            const bool known = std::any_of(mesh->parts.begin(), mesh->parts.end(), [&](const MeshPart& p) { return p.name == part; });
            const std::string model = scene.model.isFile() ? scene.model.filePath : std::string(toString(scene.model.primitive));
            if (!known && said.insert({model, part}).second)
                diagnostics.warn(located(file, located(where, "model.assign names the part " + quote(printable(part, 60)) +
                                                             ", which " + printable(model, 120) + " does not have; it changes nothing")));
        }
    };
    check(session.scene, "scene");
    Document scratch(session.scene, [] { return 0.0; });
    SessionPlayer player(std::make_shared<const Session>(session));
    player.rewind(scratch);
    while (!player.done()) {
        const std::string where = "events[" + std::to_string(player.position()) + "]";
        player.step(scratch);
        check(scratch.scene(), where);
    }
}

Session loadSession(const std::filesystem::path& path, Diagnostics* diagnostics) {
    const Json root = readJsonFile(path);
    const JsonContext context{path.string(), path.parent_path(), diagnostics};
    Session session = sessionFromJson(root, context);
    checkSession(session, path.string());
    return session;
}

Json sessionToJson(const Session& session, const std::filesystem::path& baseDir) {
    Json events = Json::array();
    for (const SessionEvent& e : session.events) events.push_back(e.toJson(baseDir));
    return Json{{"format", "phong-session"},
                {"version", kSessionVersion},
                {"scene", toJson(session.scene, baseDir)},
                {"events", events}};
}

void saveSession(const std::filesystem::path& path, const Session& session) {
    const std::filesystem::path baseDir = std::filesystem::absolute(path).parent_path();
    writeFileAtomically(path, jsonFileText(sessionToJson(session, baseDir), path.string()));
}

} // namespace phong
