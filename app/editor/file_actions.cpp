#include "file_actions.h"

#include "edit_widgets.h"
#include "scene_file.h"

#include "phong/core/atomic_file.h"
#include "phong/core/environment_sun.h"
#include "phong/core/framing.h"
#include "phong/core/gltf.h"
#include "phong/core/input_file.h"
#include "phong/core/scene_json.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/obj_export.h"
#include "phong/core/property_path.h"
#include "phong/core/session.h"
#include "phong/core/texture_image.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <optional>

namespace phong {
namespace {

template <typename Action>
void guarded(EditorContext& c, Action action) {
    try {
        action();
    } catch (const InputError& e) {
        c.post(Message::Level::Error, e.what());
    } catch (const std::exception& e) { // a bug or no memory: the user keeps the scene and hears of it
        c.post(Message::Level::Error, std::string("unexpected error: ") + e.what());
    }
}

} // namespace

namespace {

// The model from its own materials and transform, in place of what the previous model brought
// (ModelMaterials::Replace), framed in the viewport from the side that shows it, the lights moving
// with the view (frameScene): one undo step. Returns how many of the scene's materials the model's
// replaced, or nothing on failure. Lights the model brings (a glTF file's) replace the scene's and
// stay where the file put them.
std::optional<std::size_t> loadFramed(EditorContext& c, const ModelSource& model, const MeshData& mesh, MaterialMap materials,
                                      std::vector<Light> lights = {}) {
    Scene next = c.document.scene();
    const std::size_t before = next.materials.size();
    const bool ownLights = !lights.empty();
    LoadModelCommand load(model, std::move(materials), ModelMaterials::Replace, std::move(lights));
    load.apply(next);
    std::vector<std::unique_ptr<Command>> edits;
    edits.push_back(load.clone());
    frameScene(next, mesh, c.viewportAspect, ownLights ? LightsFollow::No : LightsFollow::Yes);
    edits.push_back(std::make_unique<SetPropertyCommand>("camera", toJson(next.camera)));
    for (const Light& light : next.lights)
        if (!ownLights) edits.push_back(std::make_unique<SetPropertyCommand>(lightPath(light.id, "position"), toJson(light.position)));
    if (!c.execute(std::make_unique<CompositeCommand>(load.label(), std::move(edits)))) return std::nullopt;
    c.selectedPart.clear();
    if (!mesh.parts.empty()) c.selectedMaterial = c.document.scene().materialIdForPart(mesh.parts[0].name, mesh.parts[0].material);
    return before;
}

} // namespace

namespace {

// What opening a model does once its mesh and materials are read, on the UI thread.
void applyLoadedModel(EditorContext& c, const std::filesystem::path& path, const ModelSource& model,
                      const std::shared_ptr<const MeshData>& mesh, MaterialMap materials, std::vector<Light> lights,
                      const Diagnostics& d) {
    {
        c.postWarnings(d);
        const std::size_t brought = materials.size();
        const std::size_t lightsBrought = lights.size();
        if (const std::optional<std::size_t> replaced = loadFramed(c, model, *mesh, std::move(materials), std::move(lights)))
            c.post(Message::Level::Info, "Opened " + path.string() + " (" + counted(mesh->triangleCount(), "triangle") + ", " +
                                             counted(mesh->parts.size(), "part") + ", " + counted(brought, "material") +
                                             (lightsBrought ? ", " + counted(lightsBrought, "light") : std::string()) +
                                             "), in place of the scene's " + counted(*replaced, "material") +
                                             (lightsBrought ? " and lights" : "") + " (Ctrl+Z brings them back)");
    }
}

} // namespace

void openModel(EditorContext& c, const std::filesystem::path& path) {
    guarded(c, [&] {
        const ModelSource model{Primitive::Sphere, std::filesystem::absolute(path).lexically_normal().string()};
        std::error_code ec;
        const std::uintmax_t bytes = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : 0;
        if (bytes > c.backgroundLoadBytes && !c.meshes.find(model)) {
            if (c.loading.active()) cancelModelLoad(c); // the newer request wins
            c.loading.path = path;
            c.loading.model = model;
            c.loading.bytes = bytes;
            c.loading.startedAt = ImGui::GetTime();
            // The worker reads only the file: it touches nothing of the editor's.
            c.loading.result = std::async(std::launch::async, [model] {
                ModelLoad::Result r;
                try {
                    ModelContents contents = loadModelContents(model, &r.diagnostics);
                    r.mesh = std::make_shared<const MeshData>(std::move(contents.mesh));
                    r.materials = std::move(contents.materials);
                    r.lights = std::move(contents.lights);
                } catch (const InputError& e) {
                    r.error = e.what();
                } catch (const std::exception& e) {
                    r.error = std::string("unexpected error: ") + e.what();
                }
                return r;
            });
            return;
        }
        Diagnostics d;
        // Read first: a broken file changes nothing. A mesh already loaded is not read again.
        if (c.meshes.find(model)) {
            applyLoadedModel(c, path, model, c.meshes.get(model), modelMaterials(model, &d), modelLights(model), d);
            return;
        }
        ModelContents contents = loadModelContents(model, &d);
        auto mesh = std::make_shared<const MeshData>(std::move(contents.mesh));
        c.meshes.put(model, mesh);
        applyLoadedModel(c, path, model, mesh, std::move(contents.materials), std::move(contents.lights), d);
    });
}

void pollModelLoad(EditorContext& c) {
    // Cancelled loads finish on their own; their results are dropped once they are in.
    std::erase_if(c.cancelledLoads, [](std::future<ModelLoad::Result>& f) {
        return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    });
    if (!c.loading.active() || c.loading.result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    ModelLoad::Result r = c.loading.result.get();
    const std::filesystem::path path = c.loading.path;
    const ModelSource model = c.loading.model;
    if (!r.error.empty()) {
        c.postWarnings(r.diagnostics);
        c.post(Message::Level::Error, r.error); // the scene stays as it was
        return;
    }
    c.meshes.put(model, r.mesh);
    guarded(c, [&] { applyLoadedModel(c, path, model, r.mesh, std::move(r.materials), std::move(r.lights), r.diagnostics); });
}

void cancelModelLoad(EditorContext& c) {
    if (!c.loading.active()) return;
    c.post(Message::Level::Info, "Stopped opening " + c.loading.path.string() + "; the scene is as it was");
    c.cancelledLoads.push_back(std::move(c.loading.result));
}

void openPrimitive(EditorContext& c, Primitive primitive) {
    guarded(c, [&] {
        // A primitive brings no materials: it is drawn with the default, the user's own or else
        // the starter's; what the previous model brought goes, as for any model.
        const ModelSource model{primitive, {}};
        loadFramed(c, model, *c.meshes.get(model), {});
    });
}

void openPresetFile(EditorContext& c, const std::filesystem::path& path) {
    guarded(c, [&] {
        Diagnostics d;
        Material m = loadPreset(path, &d);
        c.postWarnings(d);
        c.execute(std::make_unique<LoadPresetCommand>(c.selectedMaterial, std::move(m), path));
    });
}

void importMtl(EditorContext& c, const std::filesystem::path& path) {
    guarded(c, [&] {
        Diagnostics d;
        std::vector<Material> materials = loadMtl(path, &d);
        c.postWarnings(d);
        // Each material by its newmtl name: those the scene has are replaced, the others added.
        const Scene& scene = c.document.scene();
        std::vector<std::unique_ptr<Command>> edits;
        for (Material& m : materials) {
            const std::string id = materialIdFromName(m.name);
            if (scene.findMaterial(id)) {
                edits.push_back(std::make_unique<LoadPresetCommand>(id, std::move(m), path));
            } else {
                edits.push_back(std::make_unique<AddMaterialCommand>(id, std::move(m)));
            }
        }
        const std::size_t count = edits.size();
        if (c.execute(std::make_unique<CompositeCommand>("Import " + path.filename().string(), std::move(edits))))
            c.post(Message::Level::Info, "Imported " + counted(count, "material") + " from " + path.string());
    });
}

void openSession(EditorContext& c, const std::filesystem::path& path, bool confirmed) {
    if (!confirmed && c.document.history().size() > 0) {
        c.pending = Confirmation{Confirmation::Kind::ReplaceSceneWithPlayback, path, {}};
        return;
    }
    guarded(c, [&] {
        Diagnostics d;
        auto session = std::make_shared<const Session>(loadSession(path, &d));
        // Load every model the session shows now, so playback cannot fail half-way.
        for (const ModelSource& model : modelsShownBy(*session)) c.meshes.get(model, &d);
        c.postWarnings(d);
        c.playback.session = session;
        c.playback.player = std::make_unique<SessionPlayer>(session);
        c.playback.file = path;
        c.playbackPath = path.string();
        c.playback.playing = false;
        c.playback.player->rewind(c.document);
        forgetSceneFile(c); // the scene is the session's now, not the scene file's
        c.workspace.reveal(PanelId::Session); // its playback controls
        c.post(Message::Level::Info, "Opened session " + path.string() + " (" + std::to_string(session->events.size()) +
                                         " events): press Play or Step");
    });
}

bool isTextureImageFile(const std::filesystem::path& path) {
    const std::string extension = lowerExtension(path);
    return std::find(std::begin(kTextureImageExtensions), std::end(kTextureImageExtensions), extension) !=
           std::end(kTextureImageExtensions);
}

void assignTextureMap(EditorContext& c, const std::filesystem::path& path, MapSlot slot) {
    const Material* m = c.document.scene().findMaterial(c.selectedMaterial);
    if (!m) return;
    TextureMap map = m->maps[slot].value_or(TextureMap{});
    map.path = std::filesystem::absolute(path).lexically_normal().string();
    PathBuffer p;
    const std::string_view key = mapSlotInfo(slot).key;
    if (c.execute(std::make_unique<SetPropertyCommand>(std::string(p.material(c.selectedMaterial, key)), toJson(map))))
        c.post(Message::Level::Info, std::string(key) + " of " + c.selectedMaterial + ": " + map.path);
}

void removeTextureMap(EditorContext& c, MapSlot slot) {
    PathBuffer p;
    c.execute(std::make_unique<SetPropertyCommand>(std::string(p.material(c.selectedMaterial, mapSlotInfo(slot).key)), nullptr));
}

void setEnvironmentFile(EditorContext& c, const std::string& file) {
    Environment environment = c.document.scene().environment; // its intensity, rotation and background stay
    environment.file = file;
    const Json value = file.empty() ? Json(nullptr) : toJson(environment);
    if (c.execute(std::make_unique<SetPropertyCommand>("environment", value)))
        c.post(Message::Level::Info, file.empty() ? std::string("No environment") : "Environment: " + file);
}

void takeSunFromEnvironment(EditorContext& c) {
    guarded(c, [&] {
        const Scene& scene = c.document.scene();
        const EnvironmentImage image = environmentImage(scene.environment); // read when asked, never per frame
        if (c.execute(makeSunFromEnvironment(scene, image)))
            c.post(Message::Level::Info, "Sun from " + scene.environment.file + ": light \"" + c.document.scene().lights.back().id +
                                             "\" casts its shadows; the rest stays the environment");
    });
}

void openFile(EditorContext& c, const std::filesystem::path& path) {
    const std::string extension = lowerExtension(path);
    // A panorama: .hdr is one always; an 8-bit image is a texture map (drop it on a material).
    if (extension == ".hdr") return setEnvironmentFile(c, std::filesystem::absolute(path).lexically_normal().string());
    if (isTextureImageFile(path)) return assignTextureMap(c, path, c.hoveredMapSlot.value_or(MapSlot::Diffuse));
    if (extension == ".obj" || isGltfFile(path)) return openModel(c, path);
    if (extension == ".mtl") return importMtl(c, path);
    if (extension == ".json") {
        guarded(c, [&] {
            const Json root = readJsonFile(path);
            const Json* format = root.is_object() ? member(root, "format") : nullptr;
            if (format && *format == "phong-session") {
                // A session without events is a scene file (scene_file.h); one with events a recording.
                const Json* events = member(root, "events");
                if (!events || (events->is_array() && events->empty())) return openSceneFile(c, path);
                return openSession(c, path);
            }
            if (format && *format == "phong-material") return openPresetFile(c, path);
            throw InputError(located(path.string(), "not a phong-material preset nor a phong-session (its \"format\")"));
        });
        return;
    }
    c.post(Message::Level::Error,
           path.string() + ": cannot open files of this kind (a scene or session .json, .obj, .gltf, .glb, .mtl, a preset .json or an image)");
}

void exportScene(EditorContext& c, const std::filesystem::path& path) {
    guarded(c, [&] {
        const Scene& scene = c.document.scene();
        Diagnostics d;
        const std::shared_ptr<const MeshData> mesh = c.meshes.get(scene.model, &d);
        c.postWarnings(d);
        const std::string extension = lowerExtension(path);
        if (extension != ".obj" && !isGltfFile(path))
            throw InputError(located(path.string(), "export writes .glb, .gltf or .obj files"));
        const std::vector<std::string> notes = extension == ".obj" ? writeObj(scene, *mesh, path, c.exportMaps) : writeGltf(scene, *mesh, path);
        std::size_t lights = 0;
        for (const Light& l : scene.lights) lights += l.enabled ? 1 : 0;
        const std::string beside = extension == ".obj" ? " and its .mtl" : extension == ".gltf" ? " and its .bin" : "";
        c.post(Message::Level::Info, "Exported " + std::filesystem::absolute(path).lexically_normal().string() + beside + " (" +
                                         counted(mesh->parts.size(), "part") + ", " + counted(mesh->triangleCount(), "triangle") +
                                         (extension == ".obj" ? std::string() : ", " + counted(lights, "light")) + ")");
        for (const std::string& note : notes) c.post(Message::Level::Warning, "Export: " + note);
    });
}

void savePresetFile(EditorContext& c, const std::filesystem::path& path) {
    guarded(c, [&] {
        savePreset(path, c.document.scene().material(c.selectedMaterial));
        c.post(Message::Level::Info, "Saved preset " + path.string());
    });
}

void exportMtl(EditorContext& c, const std::filesystem::path& path) {
    guarded(c, [&] {
        saveMtl(path, c.document.scene().materials);
        c.post(Message::Level::Info, "Exported " + counted(c.document.scene().materials.size(), "material") + " to " +
                                         path.string());
    });
}

void startRecording(EditorContext& c) {
    c.document.startRecording();
    std::string note;
    if (!c.sessionPath.empty() && c.saveWouldReplaceAFile(c.sessionPath)) {
        const std::filesystem::path old = c.sessionPath;
        c.sessionPath = firstFreeNumbered(old.parent_path(), old.stem().string(), ".json").string();
        note = " (it saves to " + c.sessionPath + ": " + old.string() + " holds another session)";
    }
    c.post(Message::Level::Info, "Recording: every edit from now on goes into the session" + note);
}

void saveRecording(EditorContext& c, const std::filesystem::path& path, bool confirmed) {
    if (!confirmed && c.saveWouldReplaceAFile(path)) {
        c.pending = Confirmation{Confirmation::Kind::OverwriteSession, path, {}};
        return;
    }
    guarded(c, [&] {
        saveSession(path, c.document.recording());
        c.recordingSaved(path);
        c.post(Message::Level::Info, "Saved session " + std::filesystem::absolute(path).lexically_normal().string() + " (" +
                                         std::to_string(c.document.recording().events.size()) + " events)");
    });
}

void saveLastScene(EditorContext& c) {
    guarded(c, [&] {
        std::error_code ec;
        std::filesystem::create_directories(c.paths.state, ec);
        saveSession(c.paths.lastScene(), Session{c.document.scene(), {}});
    });
}

bool restoreLastScene(EditorContext& c) {
    std::error_code ec;
    if (!std::filesystem::exists(c.paths.lastScene(), ec)) return false;
    try {
        Diagnostics d;
        Session last = loadSession(c.paths.lastScene(), &d);
        c.meshes.get(last.scene.model, &d);
        c.postWarnings(d);
        c.document.reset(std::move(last.scene));
        return true;
    } catch (const InputError& e) {
        c.post(Message::Level::Warning, std::string("The last scene could not be restored: ") + e.what());
        return false;
    }
}

} // namespace phong
