#include "phong/core/property_path.h"

#include "phong/core/field_schema.h"
#include "phong/core/scene_json.h"

#include <algorithm>
#include <optional>

namespace phong {
namespace {

// A path split at its first dot.
struct Segments {
    std::string_view head, rest;
    bool hasRest;
};

// A bracketed id starts a segment of its own: "materials[\"a.b\"].kd" is "materials" and
// "[\"a.b\"].kd".
Segments split(std::string_view path) {
    const auto stop = path.find_first_of(".[");
    if (stop == std::string_view::npos) return {path, {}, false};
    if (path[stop] == '[') return {path.substr(0, stop), path.substr(stop), true};
    return {path.substr(0, stop), path.substr(stop + 1), true};
}

[[noreturn]] void unknown(std::string_view path, const Place& place) { place.fail("unknown property " + quote(path)); }

// An id written in brackets as a JSON string, ["a.kd"], so that it is one id whatever it holds;
// `rest` is what follows the closing bracket (after its dot). Nothing when `text` does not
// start with '['.
struct QuotedId {
    std::string id;
    std::string_view rest;
    bool hasRest;
};

std::optional<QuotedId> quotedId(std::string_view text, std::string_view path, const Place& place) {
    if (!text.starts_with("[")) return std::nullopt;
    // The closing bracket is the first ']' after a complete JSON string.
    bool escaped = false;
    std::size_t end = std::string_view::npos;
    for (std::size_t i = 2; i < text.size() && text[1] == '"'; ++i) {
        if (escaped) {
            escaped = false;
        } else if (text[i] == '\\') {
            escaped = true;
        } else if (text[i] == '"') {
            end = i + 1;
            break;
        }
    }
    if (end == std::string_view::npos || end >= text.size() || text[end] != ']')
        place.fail(quote(path) + ": a bracketed id is a JSON string in brackets, as [\"a.kd\"]");
    const Json parsed = Json::parse(text.substr(1, end - 1), nullptr, false);
    if (!parsed.is_string()) place.fail(quote(path) + ": the bracketed id is not a JSON string");
    std::string_view after = text.substr(end + 1);
    if (!after.empty() && after.front() != '.') place.fail(quote(path) + ": a bracketed id is followed by '.' or nothing");
    const bool hasRest = !after.empty();
    if (hasRest) after.remove_prefix(1);
    return QuotedId{parsed.get<std::string>(), after, hasRest};
}

// A part name after "model.assign.": bracketed, or the whole rest.
std::string partName(std::string_view rest, std::string_view path, const Place& place) {
    if (const std::optional<QuotedId> q = quotedId(rest, path, place)) {
        if (q->hasRest) unknown(path, place);
        return q->id;
    }
    return std::string(rest);
}

// `collection` and an id, as a path: "materials.red", or bracketed where the id holds what a
// bare one cannot ("materials[\"a.kd\"]").
std::string withId(std::string_view collection, std::string_view id) {
    if (!idNeedsBrackets(id)) return std::string(collection) + "." + std::string(id);
    return std::string(collection) + "[" + Json(std::string(id)).dump(-1, ' ', false, Json::error_handler_t::replace) + "]";
}

// A material path's id and field: the whole rest when the scene has that id, else the rest up
// to its last dot when that is an id and what follows a field.
struct MaterialTarget {
    std::string_view id, field;
};

MaterialTarget resolveBareMaterial(const Scene& scene, std::string_view rest, std::string_view path, const Place& place);

// Sessions of version 1 and 2 wrote ids with dots bare ("materials.Material.001.kd"), resolved
// against the scene's ids; from version 3 a bare id ends at the first dot and any other is
// bracketed, so a path means one thing whatever ids the scene has.
bool bareIdsHoldDots(const Place& place) {
    const int version = place.context().version;
    return version == 1 || version == 2;
}

struct MaterialTargetOwned {
    std::string id;
    std::string field;
};

MaterialTargetOwned resolveMaterial(const Scene& scene, std::string_view rest, std::string_view path, const Place& place) {
    if (const std::optional<QuotedId> q = quotedId(rest, path, place)) {
        if (!scene.findMaterial(q->id)) place.fail("no material with id " + quote(q->id));
        if (q->hasRest && !findField(materialFields(), q->rest)) unknown(path, place);
        return {q->id, std::string(q->rest)};
    }
    if (bareIdsHoldDots(place)) {
        const MaterialTarget t = resolveBareMaterial(scene, rest, path, place);
        return {std::string(t.id), std::string(t.field)};
    }
    const Segments id = split(rest);
    if (id.head.empty()) place.fail(quote(path) + ": missing material id");
    if (!scene.findMaterial(id.head))
        place.fail("no material with id " + quote(id.head) +
                   (id.hasRest && scene.findMaterial(rest.substr(0, rest.rfind('.')))
                        ? " (an id with dots is written in brackets: materials[\"" + std::string(rest.substr(0, rest.rfind('.'))) + "\"])"
                        : std::string()));
    if (id.hasRest && !findField(materialFields(), id.rest)) unknown(path, place);
    return {std::string(id.head), std::string(id.rest)};
}

MaterialTarget resolveBareMaterial(const Scene& scene, std::string_view rest, std::string_view path, const Place& place) {
    if (rest.empty()) place.fail(quote(path) + ": missing material id");
    if (scene.findMaterial(rest)) return {rest, {}};
    const auto dot = rest.rfind('.');
    if (dot != std::string_view::npos && scene.findMaterial(rest.substr(0, dot))) {
        const std::string_view field = rest.substr(dot + 1);
        if (!findField(materialFields(), field)) unknown(path, place);
        return {rest.substr(0, dot), field};
    }
    const std::string_view id = dot != std::string_view::npos && findField(materialFields(), rest.substr(dot + 1))
                                    ? rest.substr(0, dot)
                                    : rest;
    place.fail("no material with id " + quote(id));
}

std::size_t lightIndex(const Scene& scene, std::string_view id, const Place& place) {
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].id == id) return i;
    place.fail("no light with id " + quote(id));
}

// A section made of one table's fields (transform, camera, attenuation): the whole object, read
// over the current one, or one field.
template <typename T, typename Check>
void setSection(T& target, std::span<const Field<T>> fields, const Segments& s, const Json& value, std::string_view path,
                const Place& place, T (*fromJson)(const Json&, const Place&, const T&), Check check) {
    if (!s.hasRest) {
        target = fromJson(value, place, target);
        return;
    }
    const Field<T>* f = findField(fields, s.rest);
    if (!f) unknown(path, place);
    T updated = target;
    f->set(updated, value, place, f->spec);
    check(updated, place);
    target = std::move(updated);
}

template <typename T>
Json getSection(const T& source, std::span<const Field<T>> fields, const Segments& s, std::string_view path,
                const Place& place) {
    if (!s.hasRest) return fieldsToJson(source, fields);
    const Field<T>* f = findField(fields, s.rest);
    if (!f) unknown(path, place);
    return f->get(source);
}

constexpr auto noCheck = [](auto&, const Place&) {};

// The model object as files write it, assignments included, for whole-model edits.
Json modelJson(const Scene& scene) {
    Json j = toJson(scene.model, {});
    if (!scene.assign.empty()) j["assign"] = toJson(scene.assign);
    return j;
}

void setModel(Scene& scene, const Segments& s, const Json& value, std::string_view path, const Place& place) {
    if (!s.hasRest) {
        ModelSource model = modelFromJson(value, place);
        PartAssignment assign;
        if (const Json* a = member(value, "assign")) assign = assignmentFromJson(*a, place / "assign");
        scene.model = std::move(model);
        scene.assign = std::move(assign);
        return;
    }
    const Segments field = split(s.rest);
    if (field.head == "assign") {
        if (!field.hasRest) {
            scene.assign = assignmentFromJson(value, place);
            return;
        }
        if (field.rest.empty()) place.fail(quote(path) + ": missing part name");
        const std::string part = partName(field.rest, path, place);
        if (value.is_null()) {
            scene.assign.erase(part);
            return;
        }
        const std::string id = readString(value, place);
        if (!scene.findMaterial(id)) place.fail("no material with id " + quote(id));
        scene.assign[part] = id;
        return;
    }
    // One field of the model: through its JSON, which knows which fields go together. "primitive"
    // makes the model that primitive and "obj" makes it that file (keeping crease_deg and
    // use_mtl of an OBJ model, else the defaults), whichever the model was before.
    if (field.hasRest) unknown(path, place);
    Json j = toJson(scene.model, {});
    if (s.rest == "primitive") {
        j = Json{{"primitive", value}};
    } else if (s.rest == "obj") {
        if (!scene.model.isFile()) j = Json{{"crease_deg", kDefaultCreaseDeg}, {"use_mtl", true}};
        j.erase("primitive");
        j["obj"] = value;
    } else if (!member(j, s.rest)) {
        if (s.rest == "crease_deg" || s.rest == "use_mtl") place.fail(quote(path) + ": only an OBJ model has " + quote(s.rest));
        unknown(path, place);
    } else {
        j[std::string(s.rest)] = value;
    }
    scene.model = modelFromJson(j, place);
}

Json getModel(const Scene& scene, const Segments& s, std::string_view path, const Place& place) {
    if (!s.hasRest) return modelJson(scene);
    const Segments field = split(s.rest);
    if (field.head == "assign") {
        if (!field.hasRest) return toJson(scene.assign);
        const auto it = scene.assign.find(partName(field.rest, path, place));
        return it == scene.assign.end() ? Json(nullptr) : Json(it->second);
    }
    const Json j = toJson(scene.model, {});
    if (field.hasRest) unknown(path, place);
    if (s.rest == "primitive" || s.rest == "obj") { // the one the model is not: null
        const Json* v = member(j, s.rest);
        return v ? *v : Json(nullptr);
    }
    const Json* v = member(j, s.rest);
    if (!v) unknown(path, place);
    return *v;
}

void setLights(Scene& scene, const Segments& s, const Json& value, std::string_view path, const Place& place) {
    if (!s.hasRest) {
        scene.lights = lightsFromJson(value, place);
        return;
    }
    const Segments light = split(s.rest);
    if (light.head.empty()) place.fail(quote(path) + ": missing light id");
    const std::size_t index = lightIndex(scene, light.head, place);
    if (!light.hasRest) {
        Light updated = lightFromJson(value, place);
        if (updated.id != light.head) place.fail("a light's id cannot be changed");
        scene.lights[index] = std::move(updated);
        return;
    }
    if (light.rest == "id") place.fail("a light's id cannot be changed");
    const Field<Light>* f = findField(lightFields(), light.rest);
    if (!f) unknown(path, place);
    Light updated = scene.lights[index];
    f->set(updated, value, place, f->spec);
    scene.lights[index] = std::move(updated);
}

Json getLights(const Scene& scene, const Segments& s, std::string_view path, const Place& place) {
    if (!s.hasRest) return toJson(scene.lights);
    const Segments light = split(s.rest);
    const Light& l = scene.lights[lightIndex(scene, light.head, place)];
    if (!light.hasRest) return toJson(l);
    if (light.rest == "id") return l.id;
    const Field<Light>* f = findField(lightFields(), light.rest);
    if (!f) unknown(path, place);
    return f->get(l);
}

void setMaterials(Scene& scene, const Segments& s, const Json& value, std::string_view path, const Place& place) {
    if (!s.hasRest) {
        // The whole collection: exactly the ids given, each read over its current values.
        requireObject(value, place);
        MaterialMap materials;
        for (const auto& [id, m] : scene.materials)
            if (member(value, id)) materials.emplace(id, m);
        scene.materials = materialsFromJson(value, place, materials);
        return;
    }
    const MaterialTargetOwned t = resolveMaterial(scene, s.rest, path, place);
    Material& m = *scene.findMaterial(t.id);
    if (t.field.empty()) {
        m = materialFromJson(value, place, m);
        return;
    }
    const Field<Material>* f = findField(materialFields(), t.field);
    Material updated = m;
    f->set(updated, value, place, f->spec);
    m = std::move(updated);
}

Json getMaterials(const Scene& scene, const Segments& s, std::string_view path, const Place& place) {
    if (!s.hasRest) return toJson(scene.materials);
    const MaterialTargetOwned t = resolveMaterial(scene, s.rest, path, place);
    const Material& m = *scene.findMaterial(t.id);
    if (t.field.empty()) return toJson(m);
    return findField(materialFields(), t.field)->get(m);
}

} // namespace

Json getProperty(const Scene& scene, std::string_view path, const Place& place) {
    const Segments s = split(path);
    if (s.head == "materials") return getMaterials(scene, s, path, place);
    if (s.head == "lights") return getLights(scene, s, path, place);
    if (s.head == "model") return getModel(scene, s, path, place);
    if (s.head == "transform") return getSection(scene.transform, transformFields(), s, path, place);
    if (s.head == "camera") return getSection(scene.camera, cameraFields(), s, path, place);
    if (s.head == "attenuation") return getSection(scene.attenuation, attenuationFields(), s, path, place);
    if (s.head == "environment")
        return s.hasRest || scene.environment.on() ? getSection(scene.environment, environmentFields(), s, path, place) : Json(nullptr);
    if (const Field<Scene>* f = findField(sceneFields(), s.head); f && !s.hasRest) return f->get(scene);
    unknown(path, place);
}

void setProperty(Scene& scene, std::string_view path, const Json& value, const Place& place) {
    setPropertyChecked(scene, path, value, place, Combinations::Checked);
}

void setPropertyChecked(Scene& scene, std::string_view path, const Json& value, const Place& place, Combinations combinations) {
    const Segments s = split(path);
    if (s.head == "materials") return setMaterials(scene, s, value, path, place);
    if (s.head == "lights") return setLights(scene, s, value, path, place);
    if (s.head == "model") return setModel(scene, s, value, path, place);
    if (s.head == "transform")
        return setSection(scene.transform, transformFields(), s, value, path, place, transformFromJson, noCheck);
    if (s.head == "camera" && combinations == Combinations::Unchecked && s.hasRest)
        return setSection(scene.camera, cameraFields(), s, value, path, place, cameraFromJson, noCheck);
    if (s.head == "camera")
        return setSection(scene.camera, cameraFields(), s, value, path, place, cameraFromJson, checkCamera);
    if (s.head == "attenuation")
        return setSection(scene.attenuation, attenuationFields(), s, value, path, place, attenuationFromJson, noCheck);
    if (s.head == "environment")
        return setSection(scene.environment, environmentFields(), s, value, path, place, environmentFromJson, noCheck);
    // A field's set() reads the value before it assigns: on error the scene is as it was.
    if (const Field<Scene>* f = findField(sceneFields(), s.head); f && !s.hasRest) return f->set(scene, value, place, f->spec);
    unknown(path, place);
}

void checkPropertyValue(std::string_view path, const Json& value, const Place& place) {
    Scene scratch = defaultScene();
    const Segments s = split(path);
    if (s.head == "model") {
        // Fields only an OBJ model has (crease_deg) are checked against one; no file is read here.
        if (s.rest != "primitive") scratch.model.filePath = "scratch.obj";
        const Segments field = split(s.rest);
        if (field.head == "assign" && field.hasRest && value.is_string()) {
            const std::string id = value.get<std::string>();
            if (isValidMaterialId(id)) scratch.materials.emplace(id, Material{});
        }
    } else if (s.head == "lights" && s.hasRest) {
        const std::string id(split(s.rest).head);
        if (isValidLightId(id) && !scratch.findLight(id)) scratch.lights.push_back(Light{id});
    } else if (s.head == "materials" && s.hasRest) {
        // The id is bracketed, or the rest, or the rest up to a last dot followed by a field's name.
        std::string id;
        if (const std::optional<QuotedId> q = quotedId(s.rest, path, place)) {
            id = q->id;
        } else if (bareIdsHoldDots(place)) {
            const auto dot = s.rest.rfind('.');
            const bool field = dot != std::string_view::npos && findField(materialFields(), s.rest.substr(dot + 1));
            id = std::string(field ? s.rest.substr(0, dot) : s.rest);
        } else {
            id = std::string(split(s.rest).head);
        }
        if (isValidMaterialId(id)) scratch.materials.emplace(id, Material{});
    }
    // One camera field is checked for its type and range only: whether it fits the others (near
    // below far, eye apart from target) depends on the scene at that event, which the dry run of
    // a session (checkSession) and setProperty see.
    setPropertyChecked(scratch, path, value, place, Combinations::Unchecked);
}

std::optional<IdPath> splitIdPath(std::string_view path, std::string_view collection) {
    if (!path.starts_with(collection)) return std::nullopt;
    std::string_view rest = path.substr(collection.size());
    if (rest.starts_with("[")) {
        static const JsonContext quiet{};
        try {
            const std::optional<QuotedId> q = quotedId(rest, path, Place(quiet, ""));
            return IdPath{q->id, std::string(q->rest)};
        } catch (const InputError&) {
            return std::nullopt;
        }
    }
    if (!rest.starts_with(".")) return std::nullopt;
    rest.remove_prefix(1);
    if (collection == "model.assign") return IdPath{std::string(rest), {}}; // a part name is the whole rest
    const Segments s = split(rest);
    return IdPath{std::string(s.head), std::string(s.rest)};
}

bool idNeedsBrackets(std::string_view id) { return id.empty() || id.find_first_of(".[]\"") != std::string_view::npos; }

bool isViewPath(std::string_view path) {
    // The one list of view settings (Blender's rule: looking around is not an edit).
    static constexpr std::string_view kViewSettings[] = {"camera", "view", "output", "exposure", "tone_map"};
    const std::string_view top = split(path).head;
    for (std::string_view v : kViewSettings)
        if (top == v) return true;
    return false;
}

std::string materialPath(std::string_view id) { return withId("materials", id); }
std::string materialPath(std::string_view id, std::string_view field) { return materialPath(id) + "." + std::string(field); }
std::string lightPath(std::string_view id) { return "lights." + std::string(id); }
std::string lightPath(std::string_view id, std::string_view field) { return lightPath(id) + "." + std::string(field); }
std::string assignPath(std::string_view part) { return withId("model.assign", part); }
std::string sectionPath(std::string_view section, std::string_view field) {
    return std::string(section) + "." + std::string(field);
}

} // namespace phong
