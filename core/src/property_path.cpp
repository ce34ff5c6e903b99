#include "phong/core/property_path.h"

#include "phong/core/field_schema.h"
#include "phong/core/scene_json.h"

#include <algorithm>

namespace phong {
namespace {

// A path split at its first dot.
struct Segments {
    std::string_view head, rest;
    bool hasRest;
};

Segments split(std::string_view path) {
    const auto dot = path.find('.');
    if (dot == std::string_view::npos) return {path, {}, false};
    return {path.substr(0, dot), path.substr(dot + 1), true};
}

[[noreturn]] void unknown(std::string_view path, const Place& place) { place.fail("unknown property " + quote(path)); }

// A material path's id and field: the whole rest when the scene has that id, else the rest up
// to its last dot when that is an id and what follows a field.
struct MaterialTarget {
    std::string_view id, field;
};

MaterialTarget resolveMaterial(const Scene& scene, std::string_view rest, std::string_view path, const Place& place) {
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
        const std::string part(field.rest);
        if (value.is_null()) {
            scene.assign.erase(part);
            return;
        }
        const std::string id = readString(value, place);
        if (!scene.findMaterial(id)) place.fail("no material with id " + quote(id));
        scene.assign[part] = id;
        return;
    }
    // One field of the model: through its JSON, which knows which fields go together.
    Json j = toJson(scene.model, {});
    if (field.hasRest || !member(j, s.rest)) unknown(path, place);
    j[std::string(s.rest)] = value;
    scene.model = modelFromJson(j, place);
}

Json getModel(const Scene& scene, const Segments& s, std::string_view path, const Place& place) {
    if (!s.hasRest) return modelJson(scene);
    const Segments field = split(s.rest);
    if (field.head == "assign") {
        if (!field.hasRest) return toJson(scene.assign);
        const auto it = scene.assign.find(field.rest);
        return it == scene.assign.end() ? Json(nullptr) : Json(it->second);
    }
    const Json j = toJson(scene.model, {});
    const Json* v = field.hasRest ? nullptr : member(j, s.rest);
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
        PointLight updated = lightFromJson(value, place);
        if (updated.id != light.head) place.fail("a light's id cannot be changed");
        scene.lights[index] = std::move(updated);
        return;
    }
    if (light.rest == "id") place.fail("a light's id cannot be changed");
    const Field<PointLight>* f = findField(lightFields(), light.rest);
    if (!f) unknown(path, place);
    PointLight updated = scene.lights[index];
    f->set(updated, value, place, f->spec);
    scene.lights[index] = std::move(updated);
}

Json getLights(const Scene& scene, const Segments& s, std::string_view path, const Place& place) {
    if (!s.hasRest) return toJson(scene.lights);
    const Segments light = split(s.rest);
    const PointLight& l = scene.lights[lightIndex(scene, light.head, place)];
    if (!light.hasRest) return toJson(l);
    if (light.rest == "id") return l.id;
    const Field<PointLight>* f = findField(lightFields(), light.rest);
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
    const MaterialTarget t = resolveMaterial(scene, s.rest, path, place);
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
    const MaterialTarget t = resolveMaterial(scene, s.rest, path, place);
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
    if (const Field<Scene>* f = findField(sceneFields(), s.head); f && !s.hasRest) return f->get(scene);
    unknown(path, place);
}

void setProperty(Scene& scene, std::string_view path, const Json& value, const Place& place) {
    const Segments s = split(path);
    if (s.head == "materials") return setMaterials(scene, s, value, path, place);
    if (s.head == "lights") return setLights(scene, s, value, path, place);
    if (s.head == "model") return setModel(scene, s, value, path, place);
    if (s.head == "transform")
        return setSection(scene.transform, transformFields(), s, value, path, place, transformFromJson, noCheck);
    if (s.head == "camera")
        return setSection(scene.camera, cameraFields(), s, value, path, place, cameraFromJson, checkCamera);
    if (s.head == "attenuation")
        return setSection(scene.attenuation, attenuationFields(), s, value, path, place, attenuationFromJson, noCheck);
    // A field's set() reads the value before it assigns: on error the scene is as it was.
    if (const Field<Scene>* f = findField(sceneFields(), s.head); f && !s.hasRest) return f->set(scene, value, place, f->spec);
    unknown(path, place);
}

void checkPropertyValue(std::string_view path, const Json& value, const Place& place) {
    Scene scratch = defaultScene();
    const Segments s = split(path);
    if (s.head == "model") {
        // Fields only an OBJ model has (crease_deg) are checked against one; no file is read here.
        scratch.model.objPath = "scratch.obj";
        const Segments field = split(s.rest);
        if (field.head == "assign" && field.hasRest && value.is_string()) {
            const std::string id = value.get<std::string>();
            if (isValidMaterialId(id)) scratch.materials.emplace(id, Material{});
        }
    } else if (s.head == "lights" && s.hasRest) {
        const std::string id(split(s.rest).head);
        if (isValidLightId(id) && !scratch.findLight(id)) scratch.lights.push_back(PointLight{id});
    } else if (s.head == "materials" && s.hasRest) {
        // The id is the rest, or the rest up to a last dot followed by a field's name.
        const auto dot = s.rest.rfind('.');
        const bool field = dot != std::string_view::npos && findField(materialFields(), s.rest.substr(dot + 1));
        const std::string id(field ? s.rest.substr(0, dot) : s.rest);
        if (isValidMaterialId(id)) scratch.materials.emplace(id, Material{});
    }
    setProperty(scratch, path, value, place);
}

bool isViewPath(std::string_view path) {
    // The one list of view settings (Blender's rule: looking around is not an edit).
    static constexpr std::string_view kViewSettings[] = {"camera", "view", "output"};
    const std::string_view top = path.substr(0, path.find('.'));
    for (std::string_view v : kViewSettings)
        if (top == v) return true;
    return false;
}

std::string materialPath(std::string_view id) { return "materials." + std::string(id); }
std::string materialPath(std::string_view id, std::string_view field) { return materialPath(id) + "." + std::string(field); }
std::string lightPath(std::string_view id) { return "lights." + std::string(id); }
std::string lightPath(std::string_view id, std::string_view field) { return lightPath(id) + "." + std::string(field); }
std::string assignPath(std::string_view part) { return "model.assign." + std::string(part); }
std::string sectionPath(std::string_view section, std::string_view field) {
    return std::string(section) + "." + std::string(field);
}

} // namespace phong
