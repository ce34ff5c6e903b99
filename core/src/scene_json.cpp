#include "phong/core/scene_json.h"

#include <algorithm>

#include "phong/core/field_schema.h"

#include <set>

namespace phong {
namespace {

// The keys a reader knows: its table's, and `extra`.
template <typename T>
void warnUnknownFields(const Json& object, std::span<const Field<T>> fields, std::initializer_list<std::string_view> extra,
                       const Place& place) {
    for (const auto& [key, value] : object.items()) {
        bool known = findField(fields, key) != nullptr;
        for (std::string_view k : extra) known = known || k == key;
        if (!known) (place / printable(key, 64)).warn("unknown key ignored");
    }
}

// Reads `object[key]` with `read` when present.
template <typename T, typename Read>
void readOptional(const Json& object, std::string_view key, const Place& place, T& target, Read read) {
    if (const Json* v = member(object, key)) target = read(*v, place / key);
}

} // namespace

bool readsOneMaterial(const Place& place) { return place.context().version == 1; }

namespace {
// "from_model" is where a light or material came from, not one of its fields (no panel edits it):
// written only when true, so files of what the user made read as before. A preset never has it.
constexpr std::string_view kFromModelKey = "from_model";
} // namespace

Json toJson(const Material& m) { return fieldsToJson(m, materialFields()); }

Material materialFromJson(const Json& value, const Place& place, const Material& defaults) {
    requireObject(value, place);
    // "measured_fit": what a preset fitted to a measured material was fitted to (measured_presets.h).
    warnUnknownFields(value, materialFields(), {"format", "version", "measured_fit", kFromModelKey}, place);
    Material m = defaults;
    readFields(m, value, place, materialFields());
    return m;
}

Json toJson(const TextureMap& map) {
    Json j{{"file", toJsonText(map.path)}};
    if (map.offset != glm::vec2(0.0f)) j["offset"] = Json::array({map.offset.x, map.offset.y});
    if (map.scale != glm::vec2(1.0f)) j["scale"] = Json::array({map.scale.x, map.scale.y});
    if (map.rotationDeg != 0.0f) j["rotate_deg"] = map.rotationDeg;
    if (map.clamp) j["clamp"] = true;
    if (map.channel != MapChannel::Default) j["imfchan"] = std::string(kMapChannelNames[static_cast<std::size_t>(map.channel)]);
    if (map.base != 0.0f || map.gain != 1.0f) j["mm"] = Json::array({map.base, map.gain});
    if (map.bumpMultiplier != 1.0f) j["bm"] = map.bumpMultiplier;
    if (map.texCoord != 0) j["texcoord"] = map.texCoord;
    return j;
}

namespace {

glm::vec2 readVec2(const Json& value, const Place& place) {
    requireArray(value, place);
    if (value.size() != 2) place.fail("expected 2 numbers, found " + std::to_string(value.size()));
    return {readNumber(value[0], place[0]), readNumber(value[1], place[1])};
}

} // namespace

TextureMap textureMapFromJson(const Json& value, const Place& place) {
    TextureMap map;
    const Json* file = &value;
    if (value.is_object()) {
        warnUnknownKeys(value, {"file", "offset", "scale", "rotate_deg", "clamp", "imfchan", "mm", "bm", "texcoord"}, place);
        file = member(value, "file");
        if (!file) place.fail("needs \"file\"");
        if (const Json* v = member(value, "offset")) map.offset = readVec2(*v, place / "offset");
        if (const Json* v = member(value, "scale")) map.scale = readVec2(*v, place / "scale");
        if (const Json* v = member(value, "rotate_deg")) map.rotationDeg = readNumber(*v, place / "rotate_deg");
        if (const Json* v = member(value, "clamp")) map.clamp = readBool(*v, place / "clamp");
        if (const Json* v = member(value, "imfchan")) {
            const std::string name = readString(*v, place / "imfchan");
            const auto it = std::find(kMapChannelNames.begin() + 1, kMapChannelNames.end(), name);
            if (it == kMapChannelNames.end()) (place / "imfchan").fail(quote(name) + " is not one of r, g, b, m, l, z");
            map.channel = static_cast<MapChannel>(it - kMapChannelNames.begin());
        }
        if (const Json* v = member(value, "mm")) {
            const glm::vec2 mm = readVec2(*v, place / "mm");
            map.base = mm.x;
            map.gain = mm.y;
        }
        if (const Json* v = member(value, "bm")) map.bumpMultiplier = readNumber(*v, place / "bm");
        if (const Json* v = member(value, "texcoord")) {
            const int set = readInt(*v, place / "texcoord");
            if (set != 0 && set != 1) (place / "texcoord").fail("names the texture coordinate set: 0 or 1, not " + std::to_string(set));
            map.texCoord = static_cast<std::uint8_t>(set);
        }
    }
    const Place filePlace = value.is_object() ? place / "file" : place;
    const std::string written = readText(*file, filePlace);
    if (written.empty()) filePlace.fail("the file name is empty");
    if (written.find('\n') != std::string::npos || written.find('\r') != std::string::npos)
        filePlace.fail("a file name cannot hold a line break");
    const std::filesystem::path path(written);
    map.path = (path.is_relative() && !place.context().baseDir.empty() ? place.context().baseDir / path : path)
                   .lexically_normal()
                   .string();
    return map;
}

void makeMapFilesRelative(Json& materials, const std::filesystem::path& baseDir, bool oneMaterial) {
    if (baseDir.empty() || !materials.is_object()) return;
    const auto relativeFile = [&](Json& file) {
        if (!file.is_string()) return; // {"hex": ...}: left as written
        const std::filesystem::path path(file.get<std::string>());
        if (!path.is_absolute()) return;
        std::error_code ec;
        const std::filesystem::path relative = std::filesystem::relative(path, baseDir, ec);
        if (!ec && !relative.empty()) file = relative.generic_string();
    };
    const auto material = [&](Json& m) {
        if (!m.is_object()) return;
        for (const MapSlotInfo& info : kMapSlots)
            if (auto it = m.find(std::string(info.key)); it != m.end()) {
                if (it->is_object() && it->contains("file")) relativeFile((*it)["file"]);
                if (it->is_string()) relativeFile(*it);
            }
    };
    if (oneMaterial) {
        material(materials);
    } else {
        for (auto& [id, m] : materials.items()) material(m);
    }
}

Json toJson(const Light& light) {
    Json j = fieldsToJson(light, lightFields());
    j["id"] = light.id;
    if (light.fromModel) j[std::string(kFromModelKey)] = true;
    return j;
}

std::string readLightId(const Json& value, const Place& place) {
    std::string id = readString(value, place);
    if (!isValidLightId(id)) place.fail(quote(id) + " is not a valid light id (1 to 32 of A-Z a-z 0-9 _ -)");
    return id;
}

Light lightFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    warnUnknownFields(value, lightFields(), {"id", kFromModelKey}, place);
    Light light;
    const Json* id = member(value, "id");
    if (!id) place.fail("a light needs an \"id\"");
    light.id = readLightId(*id, place / "id");
    readFields(light, value, place, lightFields());
    if (const Json* v = member(value, kFromModelKey)) light.fromModel = readBool(*v, place / kFromModelKey);
    return light;
}

// Every field is written whatever the mode, so switching modes back keeps the user's values.
Json toJson(const Attenuation& a) { return fieldsToJson(a, attenuationFields()); }

Attenuation attenuationFromJson(const Json& value, const Place& place, const Attenuation& defaults) {
    requireObject(value, place);
    warnUnknownFields(value, attenuationFields(), {}, place);
    Attenuation a = defaults;
    readFields(a, value, place, attenuationFields());
    return a;
}

Json toJson(const Environment& e, const std::filesystem::path& baseDir) {
    if (!e.on()) return nullptr;
    Json j = fieldsToJson(e, environmentFields());
    const std::filesystem::path path(e.file);
    if (!baseDir.empty() && !isBuiltinEnvironment(e.file) && path.is_absolute()) {
        std::error_code ec;
        const std::filesystem::path relative = std::filesystem::relative(path, baseDir, ec);
        if (!ec && !relative.empty()) j["file"] = relative.generic_string();
    }
    return j;
}

Environment environmentFromJson(const Json& value, const Place& place, const Environment& defaults) {
    if (value.is_null()) return Environment{};
    requireObject(value, place);
    warnUnknownFields(value, environmentFields(), {}, place);
    Environment e = defaults;
    readFields(e, value, place, environmentFields());
    return e;
}

Json toJson(const Transform& t) { return fieldsToJson(t, transformFields()); }

Transform transformFromJson(const Json& value, const Place& place, const Transform& defaults) {
    requireObject(value, place);
    warnUnknownFields(value, transformFields(), {}, place);
    Transform t = defaults;
    readFields(t, value, place, transformFields());
    return t;
}

Json toJson(const Camera& c) { return fieldsToJson(c, cameraFields()); }

void checkCamera(Camera& c, const Place& place) {
    if (c.near <= 0.0f) (place / "near").fail("must be greater than 0");
    if (c.far <= c.near) (place / "far").fail("must be greater than near");
    if (glm::dot(c.eye - c.target, c.eye - c.target) == 0.0f) place.fail("eye and target are the same point");
    if (glm::dot(c.up, c.up) == 0.0f) (place / "up").fail("must not be the zero vector");
    if (c.safeUp() != c.up) {
        const glm::vec3 u = c.safeUp();
        (place / "up").warn("is parallel to the view direction, which leaves the view without an orientation; using " +
                            toJson(u).dump());
        c.up = u;
    }
}

Camera cameraFromJson(const Json& value, const Place& place, const Camera& defaults) {
    requireObject(value, place);
    warnUnknownFields(value, cameraFields(), {}, place);
    Camera c = defaults;
    readFields(c, value, place, cameraFields());
    checkCamera(c, place);
    return c;
}

Json toJson(const ModelSource& model, const std::filesystem::path& baseDir) {
    if (!model.isFile()) return Json{{"primitive", std::string(toString(model.primitive))}};
    std::filesystem::path path = model.filePath;
    if (!baseDir.empty() && path.is_absolute()) {
        std::error_code ec;
        const std::filesystem::path relative = std::filesystem::relative(path, baseDir, ec);
        if (!ec && !relative.empty()) path = relative;
    }
    return Json{{"obj", toJsonText(path.generic_string())}, {"crease_deg", model.creaseDeg}, {"use_mtl", model.useMtl}};
}

ModelSource modelFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    warnUnknownKeys(value, {"primitive", "obj", "crease_deg", "use_mtl", "assign"}, place);
    const Json* primitive = member(value, "primitive");
    const Json* obj = member(value, "obj");
    if ((primitive != nullptr) == (obj != nullptr)) place.fail("needs exactly one of \"primitive\" or \"obj\"");
    ModelSource model;
    if (primitive) {
        const std::string name = readString(*primitive, place / "primitive");
        const std::optional<Primitive> p = primitiveFromString(name);
        if (!p) (place / "primitive").fail(quote(name) + " is not one of " + primitiveNames());
        model.primitive = *p;
        return model;
    }
    const std::string path = readText(*obj, place / "obj");
    if (path.empty()) (place / "obj").fail("the path is empty");
    std::filesystem::path resolved = path;
    if (resolved.is_relative() && !place.context().baseDir.empty()) resolved = place.context().baseDir / resolved;
    model.filePath = resolved.lexically_normal().string();
    // Files from before crease_deg smoothed generated normals across every edge: absent, it keeps
    // that meaning. The editor always writes it.
    model.creaseDeg = kLegacyCreaseDeg;
    readOptional(value, "crease_deg", place, model.creaseDeg,
                 [](const Json& v, const Place& p) { return readClamped(v, p, 0.0f, 180.0f); });
    // A version-1 session drew the whole model in its one material.
    model.useMtl = !readsOneMaterial(place);
    readOptional(value, "use_mtl", place, model.useMtl, readBool);
    return model;
}

Json toJson(const PartAssignment& assign) {
    Json j = Json::object();
    for (const auto& [part, id] : assign) j[part] = id;
    return j;
}

PartAssignment assignmentFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    PartAssignment assign;
    for (const auto& [part, id] : value.items()) {
        const Place at = place / printable(part, 64);
        std::string material = readString(id, at);
        if (!isValidMaterialId(material)) at.fail(quote(material) + " is not a valid material id");
        assign.emplace(part, std::move(material));
    }
    return assign;
}

Json toJson(const MaterialMap& materials) {
    Json j = Json::object();
    for (const auto& [id, m] : materials) {
        j[id] = toJson(m);
        if (m.fromModel) j[id][std::string(kFromModelKey)] = true;
    }
    return j;
}

MaterialMap materialsFromJson(const Json& value, const Place& place, const MaterialMap& defaults) {
    requireObject(value, place);
    MaterialMap materials = defaults;
    for (const auto& [id, fields] : value.items()) {
        const Place at = place / printable(id, 64);
        if (!isValidMaterialId(id)) at.fail(quote(id) + " is not a valid material id (1 to 128 bytes, no control characters)");
        const auto it = defaults.find(id);
        Material& m = materials[id] = materialFromJson(fields, at, it == defaults.end() ? Material{} : it->second);
        if (const Json* v = fields.is_object() ? member(fields, kFromModelKey) : nullptr) m.fromModel = readBool(*v, at / kFromModelKey);
    }
    if (materials.empty()) place.fail("a scene needs at least one material");
    if (materials.size() > static_cast<std::size_t>(kMaxMaterials))
        place.fail(std::to_string(materials.size()) + " materials, more than the maximum of " + std::to_string(kMaxMaterials));
    return materials;
}

Json toJson(const std::vector<Light>& lights) {
    Json j = Json::array();
    for (const Light& light : lights) j.push_back(toJson(light));
    return j;
}

std::vector<Light> lightsFromJson(const Json& value, const Place& place) {
    requireArray(value, place);
    if (value.size() > static_cast<std::size_t>(kMaxLights))
        place.fail(std::to_string(value.size()) + " lights, more than the maximum of " + std::to_string(kMaxLights));
    std::vector<Light> lights;
    std::set<std::string> ids;
    for (std::size_t i = 0; i < value.size(); ++i) {
        Light light = lightFromJson(value[i], place[i]);
        if (!ids.insert(light.id).second) (place[i] / "id").fail("duplicate light id " + quote(light.id));
        lights.push_back(std::move(light));
    }
    return lights;
}

Json toJson(const Scene& s, const std::filesystem::path& baseDir) {
    Json model = toJson(s.model, baseDir);
    if (!s.assign.empty()) model["assign"] = toJson(s.assign);
    Json j{{"model", model},
           {"transform", toJson(s.transform)},
           {"camera", toJson(s.camera)},
           {"materials", toJson(s.materials)},
           {"attenuation", toJson(s.attenuation)},
           {"lights", toJson(s.lights)},
           {"environment", toJson(s.environment, baseDir)}};
    for (const Field<Scene>& f : sceneFields()) j[std::string(f.spec.key)] = f.get(s);
    makeMapFilesRelative(j["materials"], baseDir, false);
    return j;
}

Scene sceneFromJson(const Json& value, const Place& place, const Scene& defaults, const MaterialMap& modelMaterials) {
    requireObject(value, place);
    const bool oneMaterial = readsOneMaterial(place);
    if (oneMaterial) {
        warnUnknownFields(value, sceneFields(), {"model", "transform", "camera", "material", "attenuation", "lights", "environment"}, place);
    } else {
        warnUnknownFields(value, sceneFields(), {"model", "transform", "camera", "materials", "attenuation", "lights", "environment"}, place);
    }
    Scene s = defaults;
    if (const Json* model = member(value, "model")) {
        s.model = modelFromJson(*model, place / "model");
        s.assign.clear();
        if (const Json* assign = member(*model, "assign")) s.assign = assignmentFromJson(*assign, place / "model" / "assign");
    }
    readOptional(value, "transform", place, s.transform,
                 [&](const Json& v, const Place& p) { return transformFromJson(v, p, defaults.transform); });
    readOptional(value, "camera", place, s.camera,
                 [&](const Json& v, const Place& p) { return cameraFromJson(v, p, defaults.camera); });
    if (oneMaterial) {
        // Version 1: the one material of the whole model, which is the default one now.
        readOptional(value, "material", place, s.material(), [&](const Json& v, const Place& p) {
            return materialFromJson(v, p, defaults.material());
        });
    } else {
        // The model's materials are there unless the file gives values for their ids.
        MaterialMap base = member(value, "materials") ? MaterialMap{} : defaults.materials;
        for (const auto& [id, m] : modelMaterials) base.emplace(id, m);
        const Json* given = member(value, "materials");
        s.materials = materialsFromJson(given ? *given : Json::object(), place / "materials", base);
    }
    readOptional(value, "attenuation", place, s.attenuation,
                 [&](const Json& v, const Place& p) { return attenuationFromJson(v, p, defaults.attenuation); });
    readOptional(value, "lights", place, s.lights, lightsFromJson);
    readOptional(value, "environment", place, s.environment,
                 [&](const Json& v, const Place& p) { return environmentFromJson(v, p, defaults.environment); });
    readFields(s, value, place, sceneFields());
    for (const auto& [part, id] : s.assign)
        if (!s.findMaterial(id))
            (place / "model" / "assign" / printable(part, 64))
                .warn("no material with id " + quote(id) + "; the part keeps its own");
    return s;
}

} // namespace phong
