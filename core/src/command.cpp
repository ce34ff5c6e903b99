#include "phong/core/command.h"

#include "phong/core/field_schema.h"
#include "phong/core/framing.h"
#include "phong/core/preset.h"
#include "phong/core/property_path.h"
#include "phong/core/reference.h"
#include "phong/core/scene_json.h"
#include "phong/core/mesh.h"

#include <algorithm>

namespace phong {

// --- SetPropertyCommand ---

SetPropertyCommand::SetPropertyCommand(std::string path, Json value, JsonContext context)
    : path_(std::move(path)), value_(std::move(value)), context_(std::move(context)) {
    context_.diagnostics = nullptr; // a command outlives whoever read it: warnings came at read time
}

void SetPropertyCommand::apply(Scene& scene) {
    const Place place(context_, path_);
    Json previous = getProperty(scene, path_, place);
    setProperty(scene, path_, value_, place);
    previous_ = std::move(previous);
}

void SetPropertyCommand::undo(Scene& scene) {
    const JsonContext noBase;
    setProperty(scene, path_, previous_, Place(noBase, path_));
}

bool SetPropertyCommand::mergeWith(const Command& next) {
    const auto* other = dynamic_cast<const SetPropertyCommand*>(&next);
    if (!other || other->path_ != path_) return false;
    value_ = other->value_; // previous_ stays: undo goes back to before the drag began
    context_ = other->context_;
    return true;
}

bool SetPropertyCommand::changesViewOnly() const { return isViewPath(path_); }

Json SetPropertyCommand::toJson(const std::filesystem::path& baseDir) const {
    Json value = value_;
    // A model value carries a resolved path; write it relative to where the session is saved.
    if (path_ == "model" && value.is_object()) {
        const JsonContext c{"", context_.baseDir, nullptr, context_.version};
        const Json* assign = member(value_, "assign");
        value = phong::toJson(modelFromJson(value, Place(c, path_)), baseDir);
        if (assign) value["assign"] = *assign;
    }
    // So does a texture map's file: resolved against the file it came from, written relative.
    const std::size_t dot = path_.rfind('.');
    const std::string_view last = dot == std::string::npos ? std::string_view() : std::string_view(path_).substr(dot + 1);
    const bool isMap = std::any_of(kMapSlots.begin(), kMapSlots.end(), [&](const MapSlotInfo& i) { return i.key == last; });
    if (isMap && !value.is_null() && path_.rfind("materials", 0) == 0) {
        const JsonContext c{"", context_.baseDir, nullptr, context_.version};
        Json material{{std::string(last), phong::toJson(textureMapFromJson(value, Place(c, path_)))}};
        makeMapFilesRelative(material, baseDir, true);
        value = material[std::string(last)];
    }
    return Json{{"op", "set"}, {"path", path_}, {"value", withTextsEncoded(value)}};
}

namespace {

// A value as a person reads it: 0.425 for 0.42500001192092896, [0.1, 0.2, 0.3], on/off; empty
// for a whole object, which reads better as its path alone.
std::string readableValue(const Json& v) {
    char text[32];
    if (v.is_number()) {
        std::snprintf(text, sizeof text, "%.3g", v.get<double>());
        return text;
    }
    if (v.is_boolean()) return v.get<bool>() ? "on" : "off";
    if (v.is_string()) return printable(v.get<std::string>(), 40);
    if (v.is_array() && v.size() <= 4 && std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_number(); })) {
        std::string list;
        for (const Json& e : v) list += (list.empty() ? "" : ", ") + readableValue(e);
        return "[" + list + "]";
    }
    return {};
}

// A surface colour's path ("materials.<id>.Od", "background"): the table says which fields are.
bool isDisplayedColour(std::string_view path) {
    if (const std::optional<IdPath> m = splitIdPath(path, "materials")) {
        const Field<Material>* f = findField(materialFields(), m->rest);
        return f && f->spec.displayedColour;
    }
    const Field<Scene>* f = findField(sceneFields(), path);
    return f && f->spec.displayedColour;
}

} // namespace

std::string SetPropertyCommand::label() const { return labelShowingColoursIn(OutputEncoding::Linear); }

std::string SetPropertyCommand::labelShowingColoursIn(OutputEncoding colours) const {
    std::string value = readableValue(value_);
    if (colours == OutputEncoding::Srgb && isDisplayedColour(path_) && value_.is_array() && value_.size() == 3 &&
        std::all_of(value_.begin(), value_.end(), [](const Json& e) { return e.is_number(); })) {
        const glm::vec3 linear(value_[0].get<float>(), value_[1].get<float>(), value_[2].get<float>());
        const glm::vec3 shown = encodeOutput(OutputEncoding::Srgb, glm::clamp(linear, 0.0f, 1.0f));
        value = readableValue(Json::array({shown.r, shown.g, shown.b})) + " sRGB";
    }
    const auto withValue = [&](std::string what) { return value.empty() ? what : what + " " + value; };
    const std::string_view path = path_;
    // "kd 0.43 (green_paint)", "key position [1, 2, 3]", "Assign blue_paint to Left": what the user changed.
    // Read as the newest version reads paths; a version-2 path with dots in an id reads close enough.
    if (const std::optional<IdPath> m = splitIdPath(path, "materials")) {
        const std::string id = printable(m->id, 60);
        if (m->rest == "name" && value_.is_string()) return "Rename material " + id + " to " + printable(value_.get<std::string>(), 60);
        // A map: replaced by which image, or removed (both read "map_Kd (id)" before).
        const bool isMap = mapSlotForStatement(m->rest).has_value();
        if (isMap && value_.is_null()) return "Remove " + m->rest + " (" + id + ")";
        if (isMap && value_.is_object() && value_.contains("file") && value_["file"].is_string())
            return m->rest + " " + printable(std::filesystem::path(value_["file"].get<std::string>()).filename().string(), 60) + " (" + id + ")";
        if (!m->rest.empty() && findField(materialFields(), m->rest)) return withValue(m->rest) + " (" + id + ")";
        // A version-2 path whose id holds dots: its field is after the last dot.
        const std::string_view bare = path.substr(std::string_view("materials.").size());
        const auto dot = bare.rfind('.');
        if (path.starts_with("materials.") && dot != std::string_view::npos && findField(materialFields(), bare.substr(dot + 1)))
            return withValue(std::string(bare.substr(dot + 1))) + " (" + printable(bare.substr(0, dot), 60) + ")";
        return "Material " + printable(m->id + (m->rest.empty() ? "" : "." + m->rest), 60);
    }
    if (const std::optional<IdPath> a = splitIdPath(path, "model.assign")) {
        const std::string part = printable(a->id, 60);
        return value_.is_null() ? "Unassign " + part : "Assign " + value + " to " + part;
    }
    std::string words(path);
    std::replace(words.begin(), words.end(), '.', ' ');
    if (path.starts_with("lights.")) words = words.substr(7);
    return withValue(printable(words, 80));
}

// --- AddLightCommand / RemoveLightCommand ---

void AddLightCommand::apply(Scene& scene) {
    if (scene.lights.size() >= static_cast<std::size_t>(kMaxLights))
        throw InputError("cannot add light \"" + light_.id + "\": the scene already has the maximum of " +
                         std::to_string(kMaxLights) + " lights");
    if (scene.findLight(light_.id)) throw InputError("a light with id \"" + light_.id + "\" already exists");
    scene.lights.push_back(light_);
}

void AddLightCommand::undo(Scene& scene) {
    std::erase_if(scene.lights, [&](const Light& l) { return l.id == light_.id; });
}

Json AddLightCommand::toJson(const std::filesystem::path&) const {
    return Json{{"op", "add_light"}, {"light", phong::toJson(light_)}};
}

void RemoveLightCommand::apply(Scene& scene) {
    const auto it = std::find_if(scene.lights.begin(), scene.lights.end(), [&](const Light& l) { return l.id == id_; });
    if (it == scene.lights.end()) throw InputError("no light with id \"" + id_ + "\" to remove");
    index_ = static_cast<std::size_t>(it - scene.lights.begin());
    removed_ = *it;
    scene.lights.erase(it);
}

void RemoveLightCommand::undo(Scene& scene) {
    scene.lights.insert(scene.lights.begin() + static_cast<std::ptrdiff_t>(std::min(index_, scene.lights.size())),
                        removed_);
}

Json RemoveLightCommand::toJson(const std::filesystem::path&) const {
    return Json{{"op", "remove_light"}, {"id", id_}};
}

// --- LoadPresetCommand / LoadModelCommand ---

void LoadPresetCommand::apply(Scene& scene) {
    Material* m = scene.findMaterial(id_);
    if (!m) throw InputError("no material with id " + quote(id_) + " to load the preset into");
    previous_ = *m;
    *m = material_;
}

void LoadPresetCommand::undo(Scene& scene) { scene.material(id_) = previous_; }

Json LoadPresetCommand::toJson(const std::filesystem::path&) const {
    // Inline, so a saved session replays the same even after the preset file changes.
    return Json{{"op", "load_preset"}, {"material", id_}, {"preset", presetToJson(material_)}};
}

void LoadModelCommand::apply(Scene& scene) {
    previous_ = scene.model;
    previousAssign_ = std::move(scene.assign);
    scene.assign.clear();
    scene.model = model_;
    added_.clear();
    if (policy_ != ModelMaterials::Join) {
        const bool replace = policy_ == ModelMaterials::Replace;
        previousTransform_ = scene.transform;
        scene.transform = Transform{};
        MaterialMap next = materials_;
        if (replace) {
            for (auto& [id, m] : next) m.fromModel = true;
            // The user's own materials stay beside the model's (an id the model has is the model's).
            for (const auto& [id, m] : scene.materials)
                if (!m.fromModel && id != kDefaultMaterialId && next.size() + 1 < static_cast<std::size_t>(kMaxMaterials))
                    next.emplace(id, m);
        }
        if (!next.count(kDefaultMaterialId)) {
            const Material* own = scene.findMaterial(kDefaultMaterialId);
            const bool keep = own && !(replace && own->fromModel);
            next.emplace(std::string(kDefaultMaterialId), keep ? *own : Material{}); // Material{}: the starter's
        }
        // modelMaterials() keeps at most kMaxMaterials - 1, so "default" always fits; a map made
        // elsewhere keeps its first ids.
        while (next.size() > static_cast<std::size_t>(kMaxMaterials)) {
            auto last = std::prev(next.end());
            if (last->first == kDefaultMaterialId) --last;
            next.erase(last);
        }
        previousMaterials_ = std::exchange(scene.materials, std::move(next));
        previousLights_ = scene.lights;
        if (!lights_.empty()) {
            scene.lights = lights_;
            if (replace)
                for (Light& light : scene.lights) light.fromModel = true;
        } else if (replace) {
            const auto brought = std::erase_if(scene.lights, [](const Light& l) { return l.fromModel; });
            if (brought > 0 && scene.lights.empty()) {
                // The starter's lights where the starter's view has them, seen from this view.
                const Scene starter = starterScene();
                scene.lights = starter.lights;
                moveLightsWithView(scene.lights, starter.camera, scene.camera);
            }
        }
        return;
    }
    // Join: the ids the scene lacks, as many as fit (their parts fall back to "default").
    for (const auto& [id, m] : materials_) {
        if (scene.materials.size() >= static_cast<std::size_t>(kMaxMaterials)) break;
        if (scene.materials.emplace(id, m).second) added_.push_back(id);
    }
}

void LoadModelCommand::undo(Scene& scene) {
    if (policy_ != ModelMaterials::Join) {
        scene.materials = previousMaterials_;
        scene.transform = previousTransform_;
        scene.lights = previousLights_;
    }
    for (const std::string& id : added_) scene.materials.erase(id);
    scene.model = previous_;
    scene.assign = previousAssign_;
}

Json LoadModelCommand::toJson(const std::filesystem::path& baseDir) const {
    // The materials are the OBJ's to give again when the event is read: a session says what
    // the model is, and its MTL file says what it brings.
    Json j{{"op", "load_model"}, {"model", phong::toJson(model_, baseDir)}};
    if (policy_ != ModelMaterials::Join) j["fresh"] = true;
    if (policy_ == ModelMaterials::Replace) j["replaces_model"] = true;
    return j;
}

std::string LoadModelCommand::label() const {
    return "Load model " + (model_.isFile() ? std::filesystem::path(model_.filePath).filename().string()
                                            : std::string(toString(model_.primitive)));
}

// --- AddMaterialCommand / RemoveMaterialCommand ---

void AddMaterialCommand::apply(Scene& scene) {
    if (scene.materials.size() >= static_cast<std::size_t>(kMaxMaterials))
        throw InputError("cannot add material " + quote(id_) + ": the scene already has the maximum of " +
                         std::to_string(kMaxMaterials) + " materials");
    if (scene.findMaterial(id_)) throw InputError("a material with id " + quote(id_) + " already exists");
    scene.materials.emplace(id_, material_);
}

void AddMaterialCommand::undo(Scene& scene) { scene.materials.erase(id_); }

Json AddMaterialCommand::toJson(const std::filesystem::path&) const {
    return Json{{"op", "add_material"}, {"id", id_}, {"material", phong::toJson(material_)}};
}

void RemoveMaterialCommand::apply(Scene& scene) {
    const Material* m = scene.findMaterial(id_);
    if (!m) throw InputError("no material with id " + quote(id_) + " to remove");
    if (replacement_ == id_) throw InputError("a material cannot replace itself");
    if (!scene.findMaterial(replacement_)) throw InputError("no material with id " + quote(replacement_) + " to replace it");
    removed_ = *m;
    reassigned_.clear();
    for (auto& [part, id] : scene.assign)
        if (id == id_) {
            id = replacement_;
            reassigned_.push_back(part);
        }
    scene.materials.erase(id_);
}

void RemoveMaterialCommand::undo(Scene& scene) {
    scene.materials.emplace(id_, removed_);
    for (const std::string& part : reassigned_) scene.assign[part] = id_;
}

Json RemoveMaterialCommand::toJson(const std::filesystem::path&) const {
    return Json{{"op", "remove_material"}, {"id", id_}, {"replacement", replacement_}};
}

// --- CompositeCommand ---

CompositeCommand::CompositeCommand(const CompositeCommand& other) : label_(other.label_) {
    for (const auto& c : other.commands_) commands_.push_back(c->clone());
}

void CompositeCommand::apply(Scene& scene) {
    std::size_t applied = 0;
    try {
        for (; applied < commands_.size(); ++applied) commands_[applied]->apply(scene);
    } catch (...) {
        while (applied-- > 0) commands_[applied]->undo(scene);
        throw;
    }
}

void CompositeCommand::undo(Scene& scene) {
    for (std::size_t i = commands_.size(); i-- > 0;) commands_[i]->undo(scene);
}

Json CompositeCommand::toJson(const std::filesystem::path& baseDir) const {
    Json events = Json::array();
    for (const auto& c : commands_) events.push_back(c->toJson(baseDir));
    return Json{{"op", "group"}, {"label", toJsonText(label_)}, {"events", events}};
}

std::vector<std::unique_ptr<Command>> sceneDifference(const Scene& from, const Scene& to) {
    const Json before = phong::toJson(from, {});
    Json after = phong::toJson(to, {});
    // Setting "materials" reads each material over its current values (setMaterials), and a file
    // leaves out what a material does not have (a map, a measured BRDF, from_model): each such key
    // the same material has in `from` is said to be null here, so the edit takes it away.
    for (auto& [id, material] : after["materials"].items()) {
        const auto was = before["materials"].find(id);
        if (was == before["materials"].end()) continue;
        for (const auto& [key, value] : was->items())
            if (!material.contains(key)) material[key] = key == "from_model" ? Json(false) : Json(nullptr);
    }
    std::vector<std::unique_ptr<Command>> edits;
    for (const auto& [key, value] : after.items())
        if (!before.contains(key) || before[key] != value) edits.push_back(std::make_unique<SetPropertyCommand>(key, value));
    return edits;
}

std::unique_ptr<Command> makeDeleteMaterial(const Scene& scene, std::span<const MeshPart> parts, const std::string& id,
                                            const std::string& replacement) {
    std::vector<std::unique_ptr<Command>> edits;
    // Parts drawn with it by their own material name get the replacement by assignment.
    for (const MeshPart& part : parts)
        if (scene.materialIdForPart(part.name, part.material) == id && !scene.assign.count(part.name))
            edits.push_back(std::make_unique<SetPropertyCommand>(assignPath(part.name), replacement));
    edits.push_back(std::make_unique<RemoveMaterialCommand>(id, replacement));
    return std::make_unique<CompositeCommand>("Delete material " + id, std::move(edits));
}

// --- reading ---

namespace {

// A version-1 path of the one material, as the default material's.
std::string canonicalPath(std::string path, const Place& place) {
    if (!readsOneMaterial(place)) return path;
    if (path == "material") return materialPath(kDefaultMaterialId);
    if (path.starts_with("material.")) return materialPath(kDefaultMaterialId, std::string_view(path).substr(9));
    return path;
}

std::string readMaterialId(const Json& value, const Place& place) {
    std::string id = readString(value, place);
    if (!isValidMaterialId(id)) place.fail(quote(id) + " is not a valid material id (1 to 128 bytes, no control characters)");
    return id;
}

} // namespace

std::unique_ptr<Command> commandFromJson(const Json& event, const Place& place) {
    requireObject(event, place);
    const Json* op = member(event, "op");
    if (!op) place.fail("missing \"op\"");
    const std::string name = readString(*op, place / "op");
    const auto required = [&](std::string_view key) -> const Json& {
        const Json* v = member(event, key);
        if (!v) place.fail(quote(name) + " needs " + quote(key));
        return *v;
    };
    if (name == "set") {
        warnUnknownKeys(event, {"op", "t", "path", "value"}, place);
        const std::string path = canonicalPath(readString(required("path"), place / "path"), place);
        const Json& value = required("value");
        checkPropertyValue(path, value, place / "value");
        return std::make_unique<SetPropertyCommand>(path, value, place.context());
    }
    if (name == "add_light") {
        warnUnknownKeys(event, {"op", "t", "light"}, place);
        return std::make_unique<AddLightCommand>(lightFromJson(required("light"), place / "light"));
    }
    if (name == "remove_light") {
        warnUnknownKeys(event, {"op", "t", "id"}, place);
        return std::make_unique<RemoveLightCommand>(readString(required("id"), place / "id"));
    }
    if (name == "load_preset") {
        warnUnknownKeys(event, {"op", "t", "preset", "file", "material"}, place);
        const Json* inlinePreset = member(event, "preset");
        const Json* file = member(event, "file");
        if ((inlinePreset != nullptr) == (file != nullptr)) place.fail("load_preset needs exactly one of \"preset\" or \"file\"");
        // Version 1 has one material; later versions say which material the preset replaces.
        std::string id(kDefaultMaterialId);
        if (const Json* material = member(event, "material")) {
            id = readMaterialId(*material, place / "material");
        } else if (!readsOneMaterial(place)) {
            place.fail("load_preset needs \"material\": the id of the material it replaces");
        }
        if (inlinePreset) return std::make_unique<LoadPresetCommand>(id, presetFromJson(*inlinePreset, place / "preset"));
        const std::filesystem::path written = readText(*file, place / "file");
        std::filesystem::path path = written.is_relative() ? place.context().baseDir / written : written;
        std::error_code ec;
        // A bare name that is no file beside the session is a built-in preset's ("Ruby").
        if (!written.has_parent_path() && !written.has_extension() &&
            std::filesystem::symlink_status(path, ec).type() == std::filesystem::file_type::not_found)
            path = written;
        try {
            return std::make_unique<LoadPresetCommand>(id, loadPresetOrBuiltin(path, place.context().diagnostics), path);
        } catch (const InputError& e) {
            (place / "file").fail(e.what());
        }
    }
    if (name == "load_model") {
        warnUnknownKeys(event, {"op", "t", "model", "fresh", "replaces_model"}, place);
        ModelSource model = modelFromJson(required("model"), place / "model");
        const Json* fresh = member(event, "fresh");
        const Json* replaces = member(event, "replaces_model");
        const bool isFresh = fresh && readBool(*fresh, place / "fresh");
        const bool isReplace = replaces && readBool(*replaces, place / "replaces_model");
        if (isReplace && !isFresh) (place / "replaces_model").fail("needs \"fresh\": true");
        const ModelMaterials policy = isReplace ? ModelMaterials::Replace : isFresh ? ModelMaterials::Fresh : ModelMaterials::Join;
        if (!model.useMtl) return std::make_unique<LoadModelCommand>(std::move(model), MaterialMap{}, policy);
        try {
            MaterialMap materials = modelMaterials(model, place.context().diagnostics);
            std::vector<Light> lights = policy != ModelMaterials::Join ? modelLights(model) : std::vector<Light>{};
            return std::make_unique<LoadModelCommand>(std::move(model), std::move(materials), policy, std::move(lights));
        } catch (const InputError& e) {
            (place / "model").fail(e.what());
        }
    }
    if (name == "add_material") {
        warnUnknownKeys(event, {"op", "t", "id", "material"}, place);
        std::string id = readMaterialId(required("id"), place / "id");
        const Json* material = member(event, "material");
        return std::make_unique<AddMaterialCommand>(std::move(id), material ? materialFromJson(*material, place / "material")
                                                                            : Material{});
    }
    if (name == "remove_material") {
        warnUnknownKeys(event, {"op", "t", "id", "replacement"}, place);
        return std::make_unique<RemoveMaterialCommand>(readMaterialId(required("id"), place / "id"),
                                                       readMaterialId(required("replacement"), place / "replacement"));
    }
    if (name == "group") {
        warnUnknownKeys(event, {"op", "t", "label", "events"}, place);
        const Json* label = member(event, "label");
        const Json& events = required("events");
        requireArray(events, place / "events");
        std::vector<std::unique_ptr<Command>> commands;
        for (std::size_t i = 0; i < events.size(); ++i) commands.push_back(commandFromJson(events[i], (place / "events")[i]));
        return std::make_unique<CompositeCommand>(label ? readText(*label, place / "label") : std::string("Group"),
                                                  std::move(commands));
    }
    (place / "op").fail("unknown op " + quote(name));
}

} // namespace phong
