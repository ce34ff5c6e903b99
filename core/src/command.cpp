#include "phong/core/command.h"

#include "phong/core/preset.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"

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

Json SetPropertyCommand::toJson(const std::filesystem::path& baseDir) const {
    Json value = value_;
    // A model value carries a resolved path; write it relative to where the session is saved.
    if (path_ == "model" && value.is_object()) {
        const JsonContext c{"", context_.baseDir, nullptr};
        value = phong::toJson(modelFromJson(value, Place(c, path_)), baseDir);
    }
    return Json{{"op", "set"}, {"path", path_}, {"value", withTextsEncoded(value)}};
}

std::string SetPropertyCommand::label() const {
    // Short values read well in the history list; a whole camera or material does not.
    const std::string value = dumpForDisplay(value_);
    return value.size() <= 32 ? "Set " + path_ + " = " + value : "Set " + path_;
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
    std::erase_if(scene.lights, [&](const PointLight& l) { return l.id == light_.id; });
}

Json AddLightCommand::toJson(const std::filesystem::path&) const {
    return Json{{"op", "add_light"}, {"light", phong::toJson(light_)}};
}

void RemoveLightCommand::apply(Scene& scene) {
    const auto it = std::find_if(scene.lights.begin(), scene.lights.end(), [&](const PointLight& l) { return l.id == id_; });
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
    previous_ = scene.material;
    scene.material = material_;
}

void LoadPresetCommand::undo(Scene& scene) { scene.material = previous_; }

Json LoadPresetCommand::toJson(const std::filesystem::path&) const {
    // Inline, so a saved session replays the same even after the preset file changes.
    return Json{{"op", "load_preset"}, {"preset", presetToJson(material_)}};
}

void LoadModelCommand::apply(Scene& scene) {
    previous_ = scene.model;
    scene.model = model_;
}

void LoadModelCommand::undo(Scene& scene) { scene.model = previous_; }

Json LoadModelCommand::toJson(const std::filesystem::path& baseDir) const {
    return Json{{"op", "load_model"}, {"model", phong::toJson(model_, baseDir)}};
}

std::string LoadModelCommand::label() const {
    return "Load model " + (model_.isObj() ? std::filesystem::path(model_.objPath).filename().string()
                                            : std::string(toString(model_.primitive)));
}

// --- reading ---

namespace {

// Type errors and clamp warnings belong to reading, with the event's place: try the value on a
// scratch scene that has the light the path names. Whether that light exists in the real scene
// is for apply() to say.
void checkSetValue(const std::string& path, const Json& value, const Place& place) {
    Scene scratch = defaultScene();
    // Fields only an OBJ model has (crease_deg) are checked against one; no file is read here.
    if (path.starts_with("model.")) scratch.model.objPath = "scratch.obj";
    const std::string lightsPrefix = "lights.";
    if (path.starts_with(lightsPrefix)) {
        const std::string id = path.substr(lightsPrefix.size(), path.find('.', lightsPrefix.size()) - lightsPrefix.size());
        if (isValidLightId(id) && !scratch.findLight(id)) scratch.lights.push_back(PointLight{id});
    }
    setProperty(scratch, path, value, place);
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
        const std::string path = readString(required("path"), place / "path");
        const Json& value = required("value");
        checkSetValue(path, value, place / "value");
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
        warnUnknownKeys(event, {"op", "t", "preset", "file"}, place);
        const Json* inlinePreset = member(event, "preset");
        const Json* file = member(event, "file");
        if ((inlinePreset != nullptr) == (file != nullptr)) place.fail("load_preset needs exactly one of \"preset\" or \"file\"");
        if (inlinePreset) return std::make_unique<LoadPresetCommand>(presetFromJson(*inlinePreset, place / "preset"));
        std::filesystem::path path = readText(*file, place / "file");
        if (path.is_relative()) path = place.context().baseDir / path;
        try {
            return std::make_unique<LoadPresetCommand>(loadPreset(path, place.context().diagnostics), path);
        } catch (const InputError& e) {
            (place / "file").fail(e.what());
        }
    }
    if (name == "load_model") {
        warnUnknownKeys(event, {"op", "t", "model"}, place);
        return std::make_unique<LoadModelCommand>(modelFromJson(required("model"), place / "model"));
    }
    (place / "op").fail("unknown op " + quote(name));
}

} // namespace phong
