#include "phong/core/field_schema.h"

#include "phong/core/scene_json.h"

namespace phong {

float readNumberField(const Json& value, const Place& place, const FieldSpec& spec) {
    return spec.bounded() ? readClamped(value, place, spec.min, spec.max) : readNumber(value, place);
}

glm::vec3 readVec3Field(const Json& value, const Place& place, const FieldSpec& spec) {
    return spec.bounded() ? readVec3Clamped(value, place, spec.min, spec.max) : readVec3(value, place);
}

namespace {

template <typename Enum>
Enum readChoice(const Json& value, const Place& place, std::optional<Enum> (*parse)(std::string_view),
                const FieldSpec& spec) {
    const std::string name = readString(value, place);
    if (const std::optional<Enum> e = parse(name)) return *e;
    place.fail(quote(name) + " is not one of " + std::string(spec.choices));
}

Json text(std::string_view s) { return std::string(s); }

// Ranges shared by several tables. (A spec's `{}` would be 0, not unbounded: say it.)
constexpr float kMaxIntensity = 1000.0f;
constexpr float kNoMin = -std::numeric_limits<float>::infinity();
constexpr float kNoMax = std::numeric_limits<float>::infinity();

const Field<Material> kMaterialFields[] = {
    {{"name", FieldKind::Text, kNoMin, kNoMax, {}, "shown in lists; a preset file's name"},
     [](const Material& m) { return toJsonText(m.name); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec&) { m.name = readText(v, p); }},
    {{"Oa", FieldKind::Vec3, 0.0f, 1.0f, {}, "ambient colour, linear RGB"},
     [](const Material& m) { return toJson(m.Oa); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Oa = readVec3Field(v, p, s); }},
    {{"Od", FieldKind::Vec3, 0.0f, 1.0f, {}, "diffuse colour, linear RGB"},
     [](const Material& m) { return toJson(m.Od); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Od = readVec3Field(v, p, s); }},
    {{"Os", FieldKind::Vec3, 0.0f, 1.0f, {}, "specular colour, linear RGB"},
     [](const Material& m) { return toJson(m.Os); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Os = readVec3Field(v, p, s); }},
    {{"ka", FieldKind::Number, 0.0f, 1.0f, {}, "ambient coefficient"},
     [](const Material& m) { return Json(m.ka); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.ka = readNumberField(v, p, s); }},
    {{"kd", FieldKind::Number, 0.0f, 1.0f, {}, "diffuse coefficient"},
     [](const Material& m) { return Json(m.kd); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.kd = readNumberField(v, p, s); }},
    {{"ks", FieldKind::Number, 0.0f, 1.0f, {}, "specular coefficient"},
     [](const Material& m) { return Json(m.ks); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.ks = readNumberField(v, p, s); }},
    {{"n", FieldKind::Number, kShininessMin, kShininessMax, {}, "shininess, the exponent of (R.V)"},
     [](const Material& m) { return Json(m.n); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.n = readNumberField(v, p, s); }},
};

const Field<PointLight> kLightFields[] = {
    {{"position", FieldKind::Vec3, kNoMin, kNoMax, {}, "world space"},
     [](const PointLight& l) { return toJson(l.position); },
     [](PointLight& l, const Json& v, const Place& p, const FieldSpec& s) { l.position = readVec3Field(v, p, s); }},
    {{"ld", FieldKind::Vec3, 0.0f, kMaxIntensity, {}, "diffuse intensity, RGB"},
     [](const PointLight& l) { return toJson(l.ld); },
     [](PointLight& l, const Json& v, const Place& p, const FieldSpec& s) { l.ld = readVec3Field(v, p, s); }},
    {{"ls", FieldKind::Vec3, 0.0f, kMaxIntensity, {}, "specular intensity, RGB"},
     [](const PointLight& l) { return toJson(l.ls); },
     [](PointLight& l, const Json& v, const Place& p, const FieldSpec& s) { l.ls = readVec3Field(v, p, s); }},
    {{"enabled", FieldKind::Bool, kNoMin, kNoMax, {}, "a disabled light adds nothing"},
     [](const PointLight& l) { return Json(l.enabled); },
     [](PointLight& l, const Json& v, const Place& p, const FieldSpec&) { l.enabled = readBool(v, p); }},
};

const Field<Attenuation> kAttenuationFields[] = {
    {{"mode", FieldKind::Choice, kNoMin, kNoMax, "none, constant, distance", "which Fatt the lights get"},
     [](const Attenuation& a) { return text(toString(a.mode)); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) {
         a.mode = readChoice<AttenuationMode>(v, p, attenuationModeFromString, s);
     }},
    {{"Fatt", FieldKind::Number, 0.0f, 1.0f, {}, "the constant factor (mode constant)"},
     [](const Attenuation& a) { return Json(a.Fatt); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.Fatt = readNumberField(v, p, s); }},
    {{"c0", FieldKind::Number, 0.0f, 1e6f, {}, "constant term of 1 / (c0 + c1 d + c2 d^2) (mode distance)"},
     [](const Attenuation& a) { return Json(a.c0); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.c0 = readNumberField(v, p, s); }},
    {{"c1", FieldKind::Number, 0.0f, 1e6f, {}, "linear term"},
     [](const Attenuation& a) { return Json(a.c1); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.c1 = readNumberField(v, p, s); }},
    {{"c2", FieldKind::Number, 0.0f, 1e6f, {}, "quadratic term"},
     [](const Attenuation& a) { return Json(a.c2); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.c2 = readNumberField(v, p, s); }},
};

const Field<Transform> kTransformFields[] = {
    {{"translate", FieldKind::Vec3, kNoMin, kNoMax, {}, "applied last"},
     [](const Transform& t) { return toJson(t.translate); },
     [](Transform& t, const Json& v, const Place& p, const FieldSpec& s) { t.translate = readVec3Field(v, p, s); }},
    {{"rotate_deg", FieldKind::Vec3, kNoMin, kNoMax, {}, "about X, then Y, then Z, in degrees"},
     [](const Transform& t) { return toJson(t.rotateDeg); },
     [](Transform& t, const Json& v, const Place& p, const FieldSpec& s) { t.rotateDeg = readVec3Field(v, p, s); }},
    {{"scale", FieldKind::Number, 1e-4f, 1e4f, {}, "uniform, applied first"},
     [](const Transform& t) { return Json(t.scale); },
     [](Transform& t, const Json& v, const Place& p, const FieldSpec& s) { t.scale = readNumberField(v, p, s); }},
};

const Field<Camera> kCameraFields[] = {
    {{"eye", FieldKind::Vec3, kNoMin, kNoMax, {}, "world space; not the target"},
     [](const Camera& c) { return toJson(c.eye); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.eye = readVec3Field(v, p, s); }},
    {{"target", FieldKind::Vec3, kNoMin, kNoMax, {}, "the point looked at"},
     [](const Camera& c) { return toJson(c.target); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.target = readVec3Field(v, p, s); }},
    {{"up", FieldKind::Vec3, kNoMin, kNoMax, {}, "not zero; along the view, another axis is used"},
     [](const Camera& c) { return toJson(c.up); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.up = readVec3Field(v, p, s); }},
    {{"fov_y_deg", FieldKind::Number, 1.0f, 170.0f, {}, "vertical field of view"},
     [](const Camera& c) { return Json(c.fovYDeg); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.fovYDeg = readNumberField(v, p, s); }},
    {{"near", FieldKind::Number, kNoMin, kNoMax, {}, "> 0"},
     [](const Camera& c) { return Json(c.near); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.near = readNumberField(v, p, s); }},
    {{"far", FieldKind::Number, kNoMin, kNoMax, {}, "> near"},
     [](const Camera& c) { return Json(c.far); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.far = readNumberField(v, p, s); }},
};

const Field<Scene> kSceneFields[] = {
    {{"ambient", FieldKind::Vec3, 0.0f, kMaxIntensity, {}, "la, the ambient intensity"},
     [](const Scene& sc) { return toJson(sc.ambient); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) { sc.ambient = readVec3Field(v, p, s); }},
    {{"shading", FieldKind::Choice, kNoMin, kNoMax, "phong, blinn-phong, gouraud", "per fragment, half vector, per vertex"},
     [](const Scene& sc) { return text(toString(sc.shading)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.shading = readChoice<ShadingModel>(v, p, shadingFromString, s);
     }},
    {{"view", FieldKind::Choice, kNoMin, kNoMax, "full, ambient, diffuse, specular, normals", "which terms are shown"},
     [](const Scene& sc) { return text(toString(sc.view)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.view = readChoice<DebugView>(v, p, viewFromString, s);
     }},
    {{"output", FieldKind::Choice, kNoMin, kNoMax, "linear, srgb", "how I_p is written"},
     [](const Scene& sc) { return text(toString(sc.output)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.output = readChoice<OutputEncoding>(v, p, outputFromString, s);
     }},
    {{"background", FieldKind::Vec3, 0.0f, 1.0f, {}, "linear RGB where no model is"},
     [](const Scene& sc) { return toJson(sc.background); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) { sc.background = readVec3Field(v, p, s); }},
};

template <typename T>
FieldSection section(std::string_view name, std::span<const Field<T>> fields, const T& defaults) {
    FieldSection s{name, {}, {}};
    for (const Field<T>& f : fields) {
        s.specs.push_back(f.spec);
        s.defaults.push_back(f.get(defaults));
    }
    return s;
}

} // namespace

std::span<const Field<Material>> materialFields() { return kMaterialFields; }
std::span<const Field<PointLight>> lightFields() { return kLightFields; }
std::span<const Field<Attenuation>> attenuationFields() { return kAttenuationFields; }
std::span<const Field<Transform>> transformFields() { return kTransformFields; }
std::span<const Field<Camera>> cameraFields() { return kCameraFields; }
std::span<const Field<Scene>> sceneFields() { return kSceneFields; }

std::vector<FieldSection> allFieldSections() {
    const Scene defaults = defaultScene();
    return {section("scene", sceneFields(), defaults),
            section("materials.<id>", materialFields(), Material{}),
            section("lights[]", lightFields(), PointLight{}),
            section("attenuation", attenuationFields(), Attenuation{}),
            section("transform", transformFields(), Transform{}),
            section("camera", cameraFields(), Camera{})};
}

} // namespace phong
