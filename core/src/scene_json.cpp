#include "phong/core/scene_json.h"

#include <set>

namespace phong {
namespace {

template <typename Enum>
Enum readEnum(const Json& value, const Place& place, std::optional<Enum> (*parse)(std::string_view),
              std::string_view choices) {
    const std::string name = readString(value, place);
    if (const std::optional<Enum> e = parse(name)) return *e;
    place.fail(quote(name) + " is not one of " + std::string(choices));
}

// Reads `object[key]` with `read` when present.
template <typename T, typename Read>
void readOptional(const Json& object, std::string_view key, const Place& place, T& target, Read read) {
    if (const Json* v = member(object, key)) target = read(*v, place / key);
}

glm::vec3 readColour(const Json& v, const Place& p) { return readVec3Clamped(v, p, 0.0f, 1.0f); }
glm::vec3 readIntensity(const Json& v, const Place& p) { return readVec3Clamped(v, p, 0.0f, 1000.0f); }
float readUnit(const Json& v, const Place& p) { return readClamped(v, p, 0.0f, 1.0f); }

} // namespace

Json toJson(const Material& m) {
    return Json{{"name", toJsonText(m.name)}, {"Oa", toJson(m.Oa)}, {"Od", toJson(m.Od)}, {"Os", toJson(m.Os)},
                {"ka", m.ka},     {"kd", m.kd},         {"ks", m.ks},         {"n", m.n}};
}

Material materialFromJson(const Json& value, const Place& place, const Material& defaults) {
    requireObject(value, place);
    warnUnknownKeys(value, {"name", "Oa", "Od", "Os", "ka", "kd", "ks", "n", "format", "version"}, place);
    Material m = defaults;
    readOptional(value, "name", place, m.name, readText);
    readOptional(value, "Oa", place, m.Oa, readColour);
    readOptional(value, "Od", place, m.Od, readColour);
    readOptional(value, "Os", place, m.Os, readColour);
    readOptional(value, "ka", place, m.ka, readUnit);
    readOptional(value, "kd", place, m.kd, readUnit);
    readOptional(value, "ks", place, m.ks, readUnit);
    readOptional(value, "n", place, m.n,
                 [](const Json& v, const Place& p) { return readClamped(v, p, kShininessMin, kShininessMax); });
    return m;
}

Json toJson(const PointLight& light) {
    return Json{{"id", light.id},
                {"position", toJson(light.position)},
                {"ld", toJson(light.ld)},
                {"ls", toJson(light.ls)},
                {"enabled", light.enabled}};
}

PointLight lightFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    warnUnknownKeys(value, {"id", "position", "ld", "ls", "enabled"}, place);
    PointLight light;
    const Json* id = member(value, "id");
    if (!id) place.fail("a light needs an \"id\"");
    light.id = readString(*id, place / "id");
    if (!isValidLightId(light.id))
        (place / "id").fail(quote(light.id) + " is not a valid light id (1 to 32 of A-Z a-z 0-9 _ -)");
    readOptional(value, "position", place, light.position, readVec3);
    readOptional(value, "ld", place, light.ld, readIntensity);
    readOptional(value, "ls", place, light.ls, readIntensity);
    readOptional(value, "enabled", place, light.enabled, readBool);
    return light;
}

Json toJson(const Attenuation& a) {
    // Every field is written whatever the mode, so switching modes back keeps the user's values.
    return Json{{"mode", std::string(toString(a.mode))}, {"Fatt", a.Fatt}, {"c0", a.c0}, {"c1", a.c1}, {"c2", a.c2}};
}

Attenuation attenuationFromJson(const Json& value, const Place& place, const Attenuation& defaults) {
    requireObject(value, place);
    warnUnknownKeys(value, {"mode", "Fatt", "c0", "c1", "c2"}, place);
    Attenuation a = defaults;
    readOptional(value, "mode", place, a.mode, [](const Json& v, const Place& p) {
        return readEnum<AttenuationMode>(v, p, attenuationModeFromString, "none, constant, distance");
    });
    readOptional(value, "Fatt", place, a.Fatt, readUnit);
    const auto readCoefficient = [](const Json& v, const Place& p) { return readClamped(v, p, 0.0f, 1e6f); };
    readOptional(value, "c0", place, a.c0, readCoefficient);
    readOptional(value, "c1", place, a.c1, readCoefficient);
    readOptional(value, "c2", place, a.c2, readCoefficient);
    return a;
}

Json toJson(const Transform& t) {
    return Json{{"translate", toJson(t.translate)}, {"rotate_deg", toJson(t.rotateDeg)}, {"scale", t.scale}};
}

Transform transformFromJson(const Json& value, const Place& place, const Transform& defaults) {
    requireObject(value, place);
    warnUnknownKeys(value, {"translate", "rotate_deg", "scale"}, place);
    Transform t = defaults;
    readOptional(value, "translate", place, t.translate, readVec3);
    readOptional(value, "rotate_deg", place, t.rotateDeg, readVec3);
    readOptional(value, "scale", place, t.scale,
                 [](const Json& v, const Place& p) { return readClamped(v, p, 1e-4f, 1e4f); });
    return t;
}

Json toJson(const Camera& c) {
    return Json{{"eye", toJson(c.eye)},   {"target", toJson(c.target)}, {"up", toJson(c.up)},
                {"fov_y_deg", c.fovYDeg}, {"near", c.near},             {"far", c.far}};
}

Camera cameraFromJson(const Json& value, const Place& place, const Camera& defaults) {
    requireObject(value, place);
    warnUnknownKeys(value, {"eye", "target", "up", "fov_y_deg", "near", "far"}, place);
    Camera c = defaults;
    readOptional(value, "eye", place, c.eye, readVec3);
    readOptional(value, "target", place, c.target, readVec3);
    readOptional(value, "up", place, c.up, readVec3);
    readOptional(value, "fov_y_deg", place, c.fovYDeg,
                 [](const Json& v, const Place& p) { return readClamped(v, p, 1.0f, 170.0f); });
    readOptional(value, "near", place, c.near, readNumber);
    readOptional(value, "far", place, c.far, readNumber);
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
    return c;
}

Json toJson(const ModelSource& model, const std::filesystem::path& baseDir) {
    if (!model.isObj()) return Json{{"primitive", std::string(toString(model.primitive))}};
    std::filesystem::path path = model.objPath;
    if (!baseDir.empty() && path.is_absolute()) {
        std::error_code ec;
        const std::filesystem::path relative = std::filesystem::relative(path, baseDir, ec);
        if (!ec && !relative.empty()) path = relative;
    }
    return Json{{"obj", toJsonText(path.generic_string())}, {"crease_deg", model.creaseDeg}};
}

ModelSource modelFromJson(const Json& value, const Place& place) {
    requireObject(value, place);
    warnUnknownKeys(value, {"primitive", "obj", "crease_deg"}, place);
    const Json* primitive = member(value, "primitive");
    const Json* obj = member(value, "obj");
    if ((primitive != nullptr) == (obj != nullptr)) place.fail("needs exactly one of \"primitive\" or \"obj\"");
    ModelSource model;
    if (primitive) {
        model.primitive = readEnum<Primitive>(*primitive, place / "primitive", primitiveFromString,
                                              "sphere, cube, plane, torus");
        return model;
    }
    const std::string path = readText(*obj, place / "obj");
    if (path.empty()) (place / "obj").fail("the path is empty");
    std::filesystem::path resolved = path;
    if (resolved.is_relative() && !place.context().baseDir.empty()) resolved = place.context().baseDir / resolved;
    model.objPath = resolved.lexically_normal().string();
    // Files from before crease_deg smoothed generated normals across every edge: absent, it keeps
    // that meaning. The editor always writes it.
    model.creaseDeg = kLegacyCreaseDeg;
    readOptional(value, "crease_deg", place, model.creaseDeg,
                 [](const Json& v, const Place& p) { return readClamped(v, p, 0.0f, 180.0f); });
    return model;
}

Json toJson(const Scene& s, const std::filesystem::path& baseDir) {
    Json lights = Json::array();
    for (const PointLight& light : s.lights) lights.push_back(toJson(light));
    return Json{{"model", toJson(s.model, baseDir)},
                {"transform", toJson(s.transform)},
                {"camera", toJson(s.camera)},
                {"material", toJson(s.material)},
                {"ambient", toJson(s.ambient)},
                {"attenuation", toJson(s.attenuation)},
                {"lights", lights},
                {"shading", std::string(toString(s.shading))},
                {"view", std::string(toString(s.view))},
                {"output", std::string(toString(s.output))},
                {"background", toJson(s.background)}};
}

Scene sceneFromJson(const Json& value, const Place& place, const Scene& defaults) {
    requireObject(value, place);
    warnUnknownKeys(value,
                    {"model", "transform", "camera", "material", "ambient", "attenuation", "lights", "shading",
                     "view", "output", "background"},
                    place);
    Scene s = defaults;
    readOptional(value, "model", place, s.model, modelFromJson);
    readOptional(value, "transform", place, s.transform,
                 [&](const Json& v, const Place& p) { return transformFromJson(v, p, defaults.transform); });
    readOptional(value, "camera", place, s.camera,
                 [&](const Json& v, const Place& p) { return cameraFromJson(v, p, defaults.camera); });
    readOptional(value, "material", place, s.material,
                 [&](const Json& v, const Place& p) { return materialFromJson(v, p, defaults.material); });
    readOptional(value, "ambient", place, s.ambient, readIntensity);
    readOptional(value, "attenuation", place, s.attenuation,
                 [&](const Json& v, const Place& p) { return attenuationFromJson(v, p, defaults.attenuation); });
    if (const Json* lights = member(value, "lights")) {
        const Place lightsPlace = place / "lights";
        requireArray(*lights, lightsPlace);
        if (lights->size() > static_cast<std::size_t>(kMaxLights))
            lightsPlace.fail(std::to_string(lights->size()) + " lights, more than the maximum of " +
                             std::to_string(kMaxLights));
        s.lights.clear();
        std::set<std::string> ids;
        for (std::size_t i = 0; i < lights->size(); ++i) {
            PointLight light = lightFromJson((*lights)[i], lightsPlace[i]);
            if (!ids.insert(light.id).second) (lightsPlace[i] / "id").fail("duplicate light id " + quote(light.id));
            s.lights.push_back(std::move(light));
        }
    }
    readOptional(value, "shading", place, s.shading, [](const Json& v, const Place& p) {
        return readEnum<ShadingModel>(v, p, shadingFromString, "phong, blinn-phong, gouraud");
    });
    readOptional(value, "view", place, s.view, [](const Json& v, const Place& p) {
        return readEnum<DebugView>(v, p, viewFromString, "full, ambient, diffuse, specular, normals");
    });
    readOptional(value, "output", place, s.output, [](const Json& v, const Place& p) {
        return readEnum<OutputEncoding>(v, p, outputFromString, "linear, srgb");
    });
    readOptional(value, "background", place, s.background, readColour);
    return s;
}

} // namespace phong
