#include "phong/core/field_schema.h"

#include "phong/core/measured_library.h"
#include "phong/core/scene_json.h"

#include <cstdio>
#include <cmath>
#include <functional>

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
    place.fail(quote(name) + " is not one of " + spec.choices());
}

Json text(std::string_view s) { return std::string(s); }

// Ranges shared by several tables. (A spec's `{}` would be 0, not unbounded: say it.)
constexpr float kMaxIntensity = 1000.0f;
constexpr float kNoMin = -std::numeric_limits<float>::infinity();
constexpr float kNoMax = std::numeric_limits<float>::infinity();

// One material field per map slot (kMapSlots): read and written as scene_json.h's TextureMap
// JSON, null when the material has none (and null, set, removes it).
template <MapSlot S>
Json mapField(const Material& m) {
    return m.maps[S] ? toJson(*m.maps[S]) : Json();
}
template <MapSlot S>
void setMapField(Material& m, const Json& v, const Place& p, const FieldSpec&) {
    if (v.is_null()) {
        m.maps[S].reset();
    } else {
        m.maps[S] = textureMapFromJson(v, p);
    }
}
template <MapSlot S>
constexpr Field<Material> mapFieldOf(std::string_view meaning) {
    return {{mapSlotInfo(S).key, FieldKind::Map, kNoMin, kNoMax, nullptr, meaning}, mapField<S>, setMapField<S>};
}

// A material's measured BRDF: a shipped name as it is, a MERL file's path taken from the file's
// folder when relative (as a map's is), so a session moved with its .binary still finds it.
std::string measuredSource(const Json& v, const Place& p) {
    std::string source = readText(v, p);
    if (source.empty()) return source;
    if (!isValidUtf8(source) || source.find('\0') != std::string::npos) p.fail("not a name or a file name");
    const std::filesystem::path path(source);
    if (isMerlFile(source) && path.is_relative() && !p.context().baseDir.empty())
        source = (p.context().baseDir / path).lexically_normal().string();
    return source;
}

const Field<Material> kMaterialFields[] = {
    {{"name", FieldKind::Text, kNoMin, kNoMax, nullptr, "shown in lists; a preset file's name"},
     [](const Material& m) { return toJsonText(m.name); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec&) { m.name = readText(v, p); }},
    {{"Oa", FieldKind::Vec3, 0.0f, 1.0f, nullptr, "ambient colour, linear RGB", true},
     [](const Material& m) { return toJson(m.Oa); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Oa = readVec3Field(v, p, s); }},
    {{"Od", FieldKind::Vec3, 0.0f, 1.0f, nullptr, "diffuse colour, linear RGB", true},
     [](const Material& m) { return toJson(m.Od); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Od = readVec3Field(v, p, s); }},
    {{"Os", FieldKind::Vec3, 0.0f, 1.0f, nullptr, "specular colour, linear RGB", true},
     [](const Material& m) { return toJson(m.Os); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Os = readVec3Field(v, p, s); }},
    {{"ka", FieldKind::Number, 0.0f, 1.0f, nullptr, "ambient coefficient"},
     [](const Material& m) { return Json(m.ka); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.ka = readNumberField(v, p, s); }},
    {{"kd", FieldKind::Number, 0.0f, 1.0f, nullptr, "diffuse coefficient"},
     [](const Material& m) { return Json(m.kd); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.kd = readNumberField(v, p, s); }},
    {{"ks", FieldKind::Number, 0.0f, 1.0f, nullptr, "specular coefficient"},
     [](const Material& m) { return Json(m.ks); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.ks = readNumberField(v, p, s); }},
    {{"n", FieldKind::Number, kShininessMin, kShininessMax, nullptr, "shininess, the exponent of (R.V)"},
     [](const Material& m) { return Json(m.n); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.n = readNumberField(v, p, s); }},
    {{"d", FieldKind::Number, 0.0f, 1.0f, nullptr, "opacity (MTL d): below 1 the part is blended over what is behind"},
     [](const Material& m) { return Json(m.d); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.d = readNumberField(v, p, s); }},
    mapFieldOf<MapSlot::Ambient>("multiplies Oa (sRGB colour)"),
    mapFieldOf<MapSlot::Diffuse>("multiplies Od (sRGB colour)"),
    mapFieldOf<MapSlot::Specular>("multiplies Os (sRGB colour)"),
    mapFieldOf<MapSlot::Shininess>("multiplies n (linear, one channel)"),
    mapFieldOf<MapSlot::Dissolve>("a cut-out: under 0.5 is a hole (linear, one channel)"),
    mapFieldOf<MapSlot::Bump>("a height map, its slope per texel times bm tilting the normal"),
    mapFieldOf<MapSlot::Normal>("a tangent-space normal map (MikkTSpace), bm scaling x and y"),
    mapFieldOf<MapSlot::Metalness>("metalness per texel: ambient and diffuse times (1 - m), specular mix(ks Os, kd Od, m) (linear, one channel)"),
    mapFieldOf<MapSlot::Emission>("multiplies Ke (sRGB colour)"),
    mapFieldOf<MapSlot::Occlusion>("multiplies the ambient term and the environment's diffuse light, not the lights' (linear, one channel)"),
    mapFieldOf<MapSlot::Roughness>("roughness per texel, in place of n: n = 2 / r^4 - 2 (linear, one channel)"),
    {{"Ke", FieldKind::Vec3, 0.0f, kEmissionMax, nullptr, "emission, linear RGB: light of its own, added after the lights"},
     [](const Material& m) { return toJson(m.Ke); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.Ke = readVec3Field(v, p, s); }},
    {{"unlit", FieldKind::Bool, kNoMin, kNoMax, nullptr,
      "drawn with kd Od alone (times map_Kd and the vertex colour), lit by nothing (glTF KHR_materials_unlit, MTL illum 0)"},
     [](const Material& m) { return Json(m.unlit); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec&) { m.unlit = readBool(v, p); }},
    {{"alphaCutoff", FieldKind::Number, 0.0f, 1.0f, nullptr,
      "0: d blends; above 0 the part is opaque and not drawn where d map_d is below it (glTF alphaMode MASK, three.js alphaTest)"},
     [](const Material& m) { return Json(m.alphaCutoff); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec& s) { m.alphaCutoff = readNumberField(v, p, s); }},
    {{"measured", FieldKind::Text, kNoMin, kNoMax, nullptr,
      "a measured BRDF in place of the lobes: a shipped name (--list-measured) or a MERL .binary file"},
     [](const Material& m) { return m.measured.empty() ? Json(nullptr) : toJsonText(m.measured); },
     [](Material& m, const Json& v, const Place& p, const FieldSpec&) { m.measured = v.is_null() ? std::string() : measuredSource(v, p); }},
};

static_assert(kMaxShadowedLights == 4, "the shadows row's text names the limit");
const Field<Light> kLightFields[] = {
    {{"position", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "world space"},
     [](const Light& l) { return toJson(l.position); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.position = readVec3Field(v, p, s); }},
    {{"ld", FieldKind::Vec3, 0.0f, kMaxIntensity, nullptr, "diffuse intensity, RGB"},
     [](const Light& l) { return toJson(l.ld); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.ld = readVec3Field(v, p, s); }},
    {{"ls", FieldKind::Vec3, 0.0f, kMaxIntensity, nullptr, "specular intensity, RGB"},
     [](const Light& l) { return toJson(l.ls); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.ls = readVec3Field(v, p, s); }},
    {{"enabled", FieldKind::Bool, kNoMin, kNoMax, nullptr, "a disabled light adds nothing"},
     [](const Light& l) { return Json(l.enabled); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec&) { l.enabled = readBool(v, p); }},
    {{"kind", FieldKind::Choice, kNoMin, kNoMax, lightKindNames, "point: from position; directional: along direction; spot: a cone"},
     [](const Light& l) { return text(toString(l.kind)); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.kind = readChoice<LightKind>(v, p, lightKindFromString, s); }},
    {{"direction", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "the way a directional or spot light travels (zero: -Y)"},
     [](const Light& l) { return toJson(l.direction); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.direction = readVec3Field(v, p, s); }},
    {{"inner_deg", FieldKind::Number, 0.0f, 90.0f, nullptr, "spot: full intensity within this half-angle"},
     [](const Light& l) { return Json(l.innerDeg); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.innerDeg = readNumberField(v, p, s); }},
    {{"outer_deg", FieldKind::Number, 0.0f, 90.0f, nullptr, "spot: no light beyond this half-angle (at least inner_deg)"},
     [](const Light& l) { return Json(l.outerDeg); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.outerDeg = readNumberField(v, p, s); }},
    {{"headlight", FieldKind::Bool, kNoMin, kNoMax, nullptr, "position and direction in the camera's frame, following it"},
     [](const Light& l) { return Json(l.headlight); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec&) { l.headlight = readBool(v, p); }},
    {{"shadows", FieldKind::Bool, kNoMin, kNoMax, nullptr, "casts shadows (shadow maps; at most 4 lights at once)"},
     [](const Light& l) { return Json(l.shadows); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec&) { l.shadows = readBool(v, p); }},
    {{"attenuation", FieldKind::Choice, kNoMin, kNoMax, lightAttenuationNames, "scene: the scene's; else this light's own"},
     [](const Light& l) { return text(toString(l.attenuation)); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) {
         l.attenuation = readChoice<LightAttenuation>(v, p, lightAttenuationFromString, s);
     }},
    {{"Fatt", FieldKind::Number, 0.0f, 1.0f, nullptr, "its own constant factor (attenuation constant)"},
     [](const Light& l) { return Json(l.own.Fatt); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.own.Fatt = readNumberField(v, p, s); }},
    {{"c0", FieldKind::Number, 0.0f, 1e6f, nullptr, "its own 1 / (c0 + c1 d + c2 d^2) (attenuation distance)"},
     [](const Light& l) { return Json(l.own.c0); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.own.c0 = readNumberField(v, p, s); }},
    {{"c1", FieldKind::Number, 0.0f, 1e6f, nullptr, "its own linear term"},
     [](const Light& l) { return Json(l.own.c1); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.own.c1 = readNumberField(v, p, s); }},
    {{"c2", FieldKind::Number, 0.0f, 1e6f, nullptr, "its own quadratic term"},
     [](const Light& l) { return Json(l.own.c2); },
     [](Light& l, const Json& v, const Place& p, const FieldSpec& s) { l.own.c2 = readNumberField(v, p, s); }},
};

const Field<Attenuation> kAttenuationFields[] = {
    {{"mode", FieldKind::Choice, kNoMin, kNoMax, attenuationModeNames, "which Fatt the lights get"},
     [](const Attenuation& a) { return text(toString(a.mode)); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) {
         a.mode = readChoice<AttenuationMode>(v, p, attenuationModeFromString, s);
     }},
    {{"Fatt", FieldKind::Number, 0.0f, 1.0f, nullptr, "the constant factor (mode constant)"},
     [](const Attenuation& a) { return Json(a.Fatt); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.Fatt = readNumberField(v, p, s); }},
    {{"c0", FieldKind::Number, 0.0f, 1e6f, nullptr, "constant term of 1 / (c0 + c1 d + c2 d^2) (mode distance)"},
     [](const Attenuation& a) { return Json(a.c0); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.c0 = readNumberField(v, p, s); }},
    {{"c1", FieldKind::Number, 0.0f, 1e6f, nullptr, "linear term"},
     [](const Attenuation& a) { return Json(a.c1); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.c1 = readNumberField(v, p, s); }},
    {{"c2", FieldKind::Number, 0.0f, 1e6f, nullptr, "quadratic term"},
     [](const Attenuation& a) { return Json(a.c2); },
     [](Attenuation& a, const Json& v, const Place& p, const FieldSpec& s) { a.c2 = readNumberField(v, p, s); }},
};

// A built-in's name stays a name; a file is taken from the folder of the file naming it.
std::string environmentSource(const Json& v, const Place& p) {
    std::string source = readText(v, p);
    if (source.empty() || isBuiltinEnvironment(source)) return source;
    if (!isValidUtf8(source) || source.find('\0') != std::string::npos) p.fail("not a built-in environment's name or a file name");
    const std::filesystem::path path(source);
    if (path.is_relative() && !p.context().baseDir.empty()) source = (p.context().baseDir / path).lexically_normal().string();
    return source;
}

const Field<Environment> kEnvironmentFields[] = {
    {{"file", FieldKind::Text, kNoMin, kNoMax, nullptr, "studio or sky (built in), or an .hdr, .png or .jpg panorama"},
     [](const Environment& e) { return toJsonText(e.file); },
     [](Environment& e, const Json& v, const Place& p, const FieldSpec&) { e.file = environmentSource(v, p); }},
    {{"intensity", FieldKind::Number, 0.0f, 10000.0f, nullptr, "times every texel's radiance"},
     [](const Environment& e) { return Json(e.intensity); },
     [](Environment& e, const Json& v, const Place& p, const FieldSpec& s) { e.intensity = readNumberField(v, p, s); }},
    {{"rotation_deg", FieldKind::Number, -360.0f, 360.0f, nullptr, "about +Y, counter-clockwise seen from above"},
     [](const Environment& e) { return Json(e.rotationDeg); },
     [](Environment& e, const Json& v, const Place& p, const FieldSpec& s) { e.rotationDeg = readNumberField(v, p, s); }},
    {{"background", FieldKind::Choice, kNoMin, kNoMax, environmentBackgroundNames, "behind the model: the scene's colour, the image, or it blurred"},
     [](const Environment& e) { return text(toString(e.background)); },
     [](Environment& e, const Json& v, const Place& p, const FieldSpec& s) {
         e.background = readChoice<EnvironmentBackground>(v, p, environmentBackgroundFromString, s);
     }},
    {{"sun", FieldKind::Bool, kNoMin, kNoMax, nullptr, "its sun taken out, a directional light carrying it (Sun from the environment)"},
     [](const Environment& e) { return Json(e.sun); },
     [](Environment& e, const Json& v, const Place& p, const FieldSpec&) { e.sun = readBool(v, p); }},
};

const Field<Transform> kTransformFields[] = {
    {{"translate", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "applied last"},
     [](const Transform& t) { return toJson(t.translate); },
     [](Transform& t, const Json& v, const Place& p, const FieldSpec& s) { t.translate = readVec3Field(v, p, s); }},
    {{"rotate_deg", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "about X, then Y, then Z, in degrees"},
     [](const Transform& t) { return toJson(t.rotateDeg); },
     [](Transform& t, const Json& v, const Place& p, const FieldSpec& s) { t.rotateDeg = readVec3Field(v, p, s); }},
    {{"scale", FieldKind::Number, 1e-4f, 1e4f, nullptr, "uniform, applied first"},
     [](const Transform& t) { return Json(t.scale); },
     [](Transform& t, const Json& v, const Place& p, const FieldSpec& s) { t.scale = readNumberField(v, p, s); }},
};

const Field<Camera> kCameraFields[] = {
    {{"eye", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "world space; not the target"},
     [](const Camera& c) { return toJson(c.eye); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.eye = readVec3Field(v, p, s); }},
    {{"target", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "the point looked at"},
     [](const Camera& c) { return toJson(c.target); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.target = readVec3Field(v, p, s); }},
    {{"up", FieldKind::Vec3, kNoMin, kNoMax, nullptr, "not zero; along the view, another axis is used"},
     [](const Camera& c) { return toJson(c.up); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.up = readVec3Field(v, p, s); }},
    {{"fov_y_deg", FieldKind::Number, 1.0f, 170.0f, nullptr, "vertical field of view"},
     [](const Camera& c) { return Json(c.fovYDeg); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.fovYDeg = readNumberField(v, p, s); }},
    {{"near", FieldKind::Number, kNoMin, kNoMax, nullptr, "> 0"},
     [](const Camera& c) { return Json(c.near); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.near = readNumberField(v, p, s); }},
    {{"far", FieldKind::Number, kNoMin, kNoMax, nullptr, "> near"},
     [](const Camera& c) { return Json(c.far); },
     [](Camera& c, const Json& v, const Place& p, const FieldSpec& s) { c.far = readNumberField(v, p, s); }},
};

const Field<Scene> kSceneFields[] = {
    {{"ambient", FieldKind::Vec3, 0.0f, kMaxIntensity, nullptr, "la, the ambient intensity"},
     [](const Scene& sc) { return toJson(sc.ambient); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) { sc.ambient = readVec3Field(v, p, s); }},
    {{"shading", FieldKind::Choice, kNoMin, kNoMax, shadingNames, "per fragment, half vector, per vertex"},
     [](const Scene& sc) { return text(toString(sc.shading)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.shading = readChoice<ShadingModel>(v, p, shadingFromString, s);
     }},
    {{"view", FieldKind::Choice, kNoMin, kNoMax, viewNames, "which terms are shown"},
     [](const Scene& sc) { return text(toString(sc.view)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.view = readChoice<DebugView>(v, p, viewFromString, s);
     }},
    {{"output", FieldKind::Choice, kNoMin, kNoMax, outputNames, "how I_p is written"},
     [](const Scene& sc) { return text(toString(sc.output)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.output = readChoice<OutputEncoding>(v, p, outputFromString, s);
     }},
    {{"exposure", FieldKind::Number, -16.0f, 16.0f, nullptr, "EV: I_p times 2^exposure before the tone map"},
     [](const Scene& sc) { return Json(sc.exposure); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) { sc.exposure = readNumberField(v, p, s); }},
    {{"tone_map", FieldKind::Choice, kNoMin, kNoMax, toneMapNames, "radiance to [0,1]: clamp, or a highlight roll-off"},
     [](const Scene& sc) { return text(toString(sc.toneMap)); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) {
         sc.toneMap = readChoice<ToneMap>(v, p, toneMapFromString, s);
     }},
    {{"normalize_energy", FieldKind::Bool, kNoMin, kNoMax, nullptr,
      "lobes scaled to conserve energy: kd/pi, (n+2)/2pi Phong, (n+8)/8pi Blinn-Phong"},
     [](const Scene& sc) { return Json(sc.normalizeEnergy); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec&) { sc.normalizeEnergy = readBool(v, p); }},
    {{"background", FieldKind::Vec3, 0.0f, 1.0f, nullptr, "linear RGB where no model is", true},
     [](const Scene& sc) { return toJson(sc.background); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec& s) { sc.background = readVec3Field(v, p, s); }},
    {{"shadow_catcher", FieldKind::Bool, kNoMin, kNoMax, nullptr,
      "an invisible ground under the model that shows only the shadows falling on it"},
     [](const Scene& sc) { return Json(sc.shadowCatcher); },
     [](Scene& sc, const Json& v, const Place& p, const FieldSpec&) { sc.shadowCatcher = readBool(v, p); }},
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
std::span<const Field<Light>> lightFields() { return kLightFields; }
std::span<const Field<Attenuation>> attenuationFields() { return kAttenuationFields; }
std::span<const Field<Transform>> transformFields() { return kTransformFields; }
std::span<const Field<Camera>> cameraFields() { return kCameraFields; }
std::span<const Field<Environment>> environmentFields() { return kEnvironmentFields; }
std::span<const Field<Scene>> sceneFields() { return kSceneFields; }

std::string fieldDocsRow(std::string_view section, const FieldSpec& spec, const Json& defaultValue) {
    const std::string path = section == "scene" ? std::string(spec.key) : std::string(section) + "." + std::string(spec.key);
    std::string kind, range;
    // Numbers as people write them (0.2, 1e-04, 1000000), not as a float's exact double (0.20000000298023224).
    const auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, v == std::floor(v) && std::abs(v) < 1e12 ? "%.0f" : "%g", v);
        return std::string(text);
    };
    const std::function<std::string(const Json&)> value = [&](const Json& j) -> std::string {
        if (j.is_number()) return number(j.get<double>());
        if (!j.is_array()) return j.dump();
        std::string list;
        for (const Json& e : j) list += (list.empty() ? "" : ", ") + value(e);
        return "[" + list + "]";
    };
    switch (spec.kind) {
    case FieldKind::Number: kind = "number"; break;
    case FieldKind::Vec3: kind = "3 numbers"; break;
    case FieldKind::Bool: kind = "boolean"; break;
    case FieldKind::Text: kind = "text"; break;
    case FieldKind::Choice: kind = "one of " + spec.choices(); break;
    case FieldKind::Map: kind = "texture map or null"; break;
    }
    if (spec.kind == FieldKind::Number || spec.kind == FieldKind::Vec3)
        range = spec.bounded() ? number(spec.min) + " to " + number(spec.max) : "any";
    if (range.empty()) range = "-";
    return "| `" + path + "` | " + kind + " | " + range + " | `" + value(defaultValue) + "` | " + std::string(spec.meaning) + " |";
}

std::vector<FieldSection> allFieldSections() {
    const Scene defaults = defaultScene();
    return {section("scene", sceneFields(), defaults),
            section("materials.<id>", materialFields(), Material{}),
            section("lights[]", lightFields(), Light{}),
            section("attenuation", attenuationFields(), Attenuation{}),
            section("transform", transformFields(), Transform{}),
            section("camera", cameraFields(), Camera{}),
            section("environment", environmentFields(), Environment{})};
}

} // namespace phong
