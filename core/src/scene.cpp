#include "phong/core/scene.h"

#include "phong/core/reference.h"

#include "phong/core/framing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <glm/geometric.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <utility>

namespace phong {

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    m = glm::rotate(m, glm::radians(rotateDeg.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotateDeg.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotateDeg.x), glm::vec3(1, 0, 0));
    return glm::scale(m, glm::vec3(scale));
}

glm::vec3 Camera::safeUp() const {
    const glm::vec3 forward = glm::normalize(target - eye);
    const glm::vec3 given = glm::normalize(up);
    if (glm::length(glm::cross(forward, given)) >= kMinUpSine) return up;
    // Looking along `up`: any up across the view works; take the world axis least along it.
    const glm::vec3 a = glm::abs(forward);
    return a.y < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : a.z < a.x ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, safeUp()); }

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(glm::radians(fovYDeg), aspect, near, far);
}

const Light* Scene::findLight(std::string_view id) const {
    for (const Light& light : lights)
        if (light.id == id) return &light;
    return nullptr;
}

Light* Scene::findLight(std::string_view id) {
    return const_cast<Light*>(std::as_const(*this).findLight(id));
}

std::string Scene::unusedLightId() const {
    for (int i = 1;; ++i) {
        std::string id = "light" + std::to_string(i);
        if (!findLight(id)) return id;
    }
}

const Material* Scene::findMaterial(std::string_view id) const {
    const auto it = materials.find(id);
    return it == materials.end() ? nullptr : &it->second;
}

Material* Scene::findMaterial(std::string_view id) {
    return const_cast<Material*>(std::as_const(*this).findMaterial(id));
}

const Material& Scene::material(std::string_view id) const {
    if (const Material* m = findMaterial(id)) return *m;
    throw std::out_of_range("no material with id " + std::string(id));
}

Material& Scene::material(std::string_view id) { return const_cast<Material&>(std::as_const(*this).material(id)); }

std::string Scene::unusedMaterialId(std::string_view base) const {
    std::string id(base.empty() ? "material" : base);
    if (!findMaterial(id)) return id;
    for (int i = 2;; ++i) {
        std::string numbered = id + " " + std::to_string(i);
        if (!findMaterial(numbered)) return numbered;
    }
}

const std::string& Scene::materialIdForPart(std::string_view partName, std::string_view partMaterial) const {
    if (const auto a = assign.find(partName); a != assign.end())
        if (const auto m = materials.find(a->second); m != materials.end()) return m->first;
    if (model.useMtl && !partMaterial.empty())
        if (const auto m = materials.find(partMaterial); m != materials.end()) return m->first;
    if (const auto m = materials.find(kDefaultMaterialId); m != materials.end()) return m->first;
    return materials.begin()->first;
}

int Scene::materialIndex(std::string_view id) const {
    const auto it = materials.find(id);
    return it == materials.end() ? -1 : static_cast<int>(std::distance(materials.begin(), it));
}

Scene defaultScene() {
    Scene scene;
    scene.lights.push_back(Light{"key", {3.0f, 3.0f, 4.0f}, {1.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}, true});
    scene.lights.push_back(Light{"fill", {-4.0f, 1.0f, 2.0f}, {0.3f, 0.3f, 0.4f}, {0.2f, 0.2f, 0.2f}, true});
    return scene;
}

Scene starterScene() {
    Scene scene = defaultScene();
    // The lights as a front view from 5 units sees them, in view for a viewport at least 0.9
    // times as wide as it is high (45 degrees; the smallest workspace's is about 1): the key's
    // marker up and right, close enough to be a large disc, the fill's at the left, low and in
    // front so it softens the key's terminator instead of drawing a second one.
    scene.camera.eye = {0.0f, 0.0f, 5.0f};
    scene.lights[0].position = {0.9f, 0.8f, 2.2f};
    scene.lights[1].position = {-1.2f, -0.3f, 1.5f};
    // Then framed as opening a model frames it (frameScene): the sphere's bounds (a cube of side
    // 2: a bounding sphere of radius sqrt 3) from three-quarters above, the lights moving with
    // the view, so File > New, the first start and --render --primitive sphere show one scene.
    const Camera front = scene.camera;
    scene.camera = framingCamera(front, BoundingSphere{glm::vec3(0.0f), std::sqrt(3.0f)},
                                 viewDirection(CameraView::ThreeQuarter), 1.0f);
    moveLightsWithView(scene.lights, front, scene.camera);
    // Displayed as every modern viewer displays: sRGB, highlights rolled off by PBR Neutral
    // (which leaves colours below 0.76 as they are). A file without these keys keeps its old
    // meaning (defaultScene's linear and none): this is the new scene's choice, not a default.
    scene.output = OutputEncoding::Srgb;
    scene.toneMap = ToneMap::Neutral;
    // And plausible: energy normalised (a material never reflects more than it receives), the
    // lights pi times brighter to match (a Lambertian kd Od / pi under pi is kd Od, as before),
    // the colours that looked right on a linear display given as the same sRGB colours, so the
    // red sphere stays red, not pink, and the background and the ambient light stay dark.
    scene.normalizeEnergy = true;
    for (Light& light : scene.lights) {
        light.ld *= std::numbers::pi_v<float>;
        light.ls *= std::numbers::pi_v<float>;
    }
    scene.background = decodeSrgb(scene.background);
    scene.ambient = glm::vec3(0.0f);
    scene.environment.file = "studio";
    scene.environment.intensity = 0.4f;
    Material& material = scene.material();
    material.Od = decodeSrgb(material.Od);
    return scene;
}

namespace {

template <typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<Primitive, 4> kPrimitiveNames{{
    {Primitive::Sphere, "sphere"}, {Primitive::Cube, "cube"}, {Primitive::Plane, "plane"}, {Primitive::Torus, "torus"}}};
constexpr NameTable<ShadingModel, 3> kShadingNames{{
    {ShadingModel::Phong, "phong"}, {ShadingModel::BlinnPhong, "blinn-phong"}, {ShadingModel::Gouraud, "gouraud"}}};
// The map views are named by their maps' MTL statements (kMapSlots).
constexpr NameTable<DebugView, kDebugViewCount> kViewNames{{{DebugView::Full, "full"},
                                                            {DebugView::Ambient, "ambient"},
                                                            {DebugView::Diffuse, "diffuse"},
                                                            {DebugView::Specular, "specular"},
                                                            {DebugView::Normals, "normals"},
                                                            {DebugView::TexCoords, "texcoords"},
                                                            {DebugView::MapKa, mapSlotInfo(MapSlot::Ambient).key},
                                                            {DebugView::MapKd, mapSlotInfo(MapSlot::Diffuse).key},
                                                            {DebugView::MapKs, mapSlotInfo(MapSlot::Specular).key},
                                                            {DebugView::MapNs, mapSlotInfo(MapSlot::Shininess).key},
                                                            {DebugView::MapD, mapSlotInfo(MapSlot::Dissolve).key},
                                                            {DebugView::MapBump, mapSlotInfo(MapSlot::Bump).key},
                                                            {DebugView::MapNorm, mapSlotInfo(MapSlot::Normal).key},
                                                            {DebugView::MapPm, mapSlotInfo(MapSlot::Metalness).key},
                                                            {DebugView::MapPr, mapSlotInfo(MapSlot::Roughness).key},
                                                            {DebugView::MapKe, mapSlotInfo(MapSlot::Emission).key},
                                                            {DebugView::MapOcclusion, mapSlotInfo(MapSlot::Occlusion).key}}};
static_assert(static_cast<int>(DebugView::MapOcclusion) - static_cast<int>(DebugView::MapKa) + 1 == static_cast<int>(kMapSlotCount),
              "one map view per map slot, in kMapSlots order");
constexpr NameTable<LightKind, 3> kLightKindNames{
    {{LightKind::Point, "point"}, {LightKind::Directional, "directional"}, {LightKind::Spot, "spot"}}};
constexpr NameTable<LightAttenuation, 4> kLightAttenuationNames{{{LightAttenuation::Scene, "scene"},
                                                                 {LightAttenuation::None, "none"},
                                                                 {LightAttenuation::Constant, "constant"},
                                                                 {LightAttenuation::Distance, "distance"}}};
constexpr NameTable<OutputEncoding, 2> kOutputNames{{{OutputEncoding::Linear, "linear"}, {OutputEncoding::Srgb, "srgb"}}};
constexpr NameTable<ToneMap, 4> kToneMapNames{
    {{ToneMap::None, "none"}, {ToneMap::Neutral, "neutral"}, {ToneMap::Aces, "aces"}, {ToneMap::Agx, "agx"}}};
constexpr NameTable<AttenuationMode, 3> kAttenuationNames{{{AttenuationMode::None, "none"},
                                                           {AttenuationMode::Constant, "constant"},
                                                           {AttenuationMode::Distance, "distance"}}};

template <typename Enum, std::size_t N>
std::string_view nameOf(const NameTable<Enum, N>& table, Enum value) {
    for (const auto& [e, name] : table)
        if (e == value) return name;
    return "?";
}

template <typename Enum, std::size_t N>
std::optional<Enum> valueOf(const NameTable<Enum, N>& table, std::string_view name) {
    for (const auto& [e, n] : table)
        if (n == name) return e;
    return std::nullopt;
}

// The names column of a table, as an array of its own (the panels' choices).
template <typename Enum, std::size_t N>
constexpr std::array<std::string_view, N> nameColumn(const NameTable<Enum, N>& table) {
    std::array<std::string_view, N> names{};
    for (std::size_t i = 0; i < N; ++i) names[i] = table[i].second;
    return names;
}
constexpr auto kShadingNameList = nameColumn(kShadingNames);
constexpr auto kViewNameList = nameColumn(kViewNames);
constexpr auto kOutputNameList = nameColumn(kOutputNames);
constexpr auto kToneMapNameList = nameColumn(kToneMapNames);
constexpr auto kAttenuationNameList = nameColumn(kAttenuationNames);
constexpr auto kLightKindNameList = nameColumn(kLightKindNames);
constexpr auto kLightAttenuationNameList = nameColumn(kLightAttenuationNames);

template <typename Enum, std::size_t N>
std::string namesOf(const NameTable<Enum, N>& table) {
    std::string names;
    for (const auto& [e, n] : table) names += (names.empty() ? "" : ", ") + std::string(n);
    return names;
}

} // namespace

std::string primitiveNames() { return namesOf(kPrimitiveNames); }
std::string shadingNames() { return namesOf(kShadingNames); }
std::string viewNames() { return namesOf(kViewNames); }
std::string outputNames() { return namesOf(kOutputNames); }
std::string toneMapNames() { return namesOf(kToneMapNames); }
std::string attenuationModeNames() { return namesOf(kAttenuationNames); }

std::span<const std::string_view> shadingNameList() { return kShadingNameList; }
std::span<const std::string_view> viewNameList() { return kViewNameList; }
std::span<const std::string_view> outputNameList() { return kOutputNameList; }
std::span<const std::string_view> toneMapNameList() { return kToneMapNameList; }
std::span<const std::string_view> attenuationModeNameList() { return kAttenuationNameList; }
std::span<const std::string_view> lightKindNameList() { return kLightKindNameList; }
std::span<const std::string_view> lightAttenuationNameList() { return kLightAttenuationNameList; }
std::string lightKindNames() { return namesOf(kLightKindNames); }
std::string lightAttenuationNames() { return namesOf(kLightAttenuationNames); }
std::string_view toString(LightKind v) { return nameOf(kLightKindNames, v); }
std::string_view toString(LightAttenuation v) { return nameOf(kLightAttenuationNames, v); }
std::optional<LightKind> lightKindFromString(std::string_view s) { return valueOf(kLightKindNames, s); }
std::optional<LightAttenuation> lightAttenuationFromString(std::string_view s) { return valueOf(kLightAttenuationNames, s); }

glm::vec3 lightWorldPosition(const Light& light, const Camera& camera) {
    if (!light.headlight) return light.position;
    return glm::vec3(glm::inverse(camera.view()) * glm::vec4(light.position, 1.0f));
}

glm::vec3 lightWorldDirection(const Light& light, const Camera& camera) {
    const glm::vec3 d = unitDirection(light.direction);
    if (!light.headlight) return d;
    return unitDirection(glm::vec3(glm::inverse(camera.view()) * glm::vec4(d, 0.0f)));
}

Light withHeadlight(Light light, bool headlight, const Camera& camera) {
    if (light.headlight == headlight) return light;
    const glm::vec3 position = lightWorldPosition(light, camera);
    // The same length as given (a zero vector means -Y in its frame: unit length from here on).
    const float length = glm::length(light.direction);
    const glm::vec3 direction = lightWorldDirection(light, camera) * (length > 0.0f ? length : 1.0f);
    light.headlight = headlight;
    if (headlight) {
        const glm::mat4 view = camera.view();
        light.position = glm::vec3(view * glm::vec4(position, 1.0f));
        light.direction = glm::vec3(view * glm::vec4(direction, 0.0f));
    } else {
        light.position = position;
        light.direction = direction;
    }
    return light;
}

glm::vec3 lightMarkerPosition(const Light& light, const Camera& camera) {
    if (light.kind != LightKind::Directional) return lightWorldPosition(light, camera);
    return camera.target - lightWorldDirection(light, camera) * kSunMarkerDistance;
}

LightMarkerEdit lightMarkerDraggedTo(const Light& light, const Camera& camera, glm::vec3 p) {
    const glm::mat4 view = camera.view();
    if (light.kind == LightKind::Directional) {
        glm::vec3 travel = camera.target - p;
        if (!(glm::length(travel) > 0.0f)) return {"direction", light.direction}; // on the target: no way to point
        travel = glm::normalize(travel);
        if (light.headlight) travel = glm::normalize(glm::vec3(view * glm::vec4(travel, 0.0f)));
        return {"direction", travel};
    }
    return {"position", light.headlight ? glm::vec3(view * glm::vec4(p, 1.0f)) : p};
}

glm::vec3 spotAimPosition(const Light& light, const Camera& camera) {
    return lightWorldPosition(light, camera) + lightWorldDirection(light, camera) * kSpotAimDistance;
}

LightMarkerEdit spotAimDraggedTo(const Light& light, const Camera& camera, glm::vec3 p) {
    glm::vec3 travel = p - lightWorldPosition(light, camera);
    if (!(glm::length(travel) > 0.0f)) return {"direction", light.direction}; // on the light: no way to point
    travel = glm::normalize(travel);
    if (light.headlight) travel = glm::normalize(glm::vec3(camera.view() * glm::vec4(travel, 0.0f)));
    return {"direction", travel};
}

void lightGuideLines(const Light& light, const Camera& camera, std::vector<glm::vec3>& out) {
    if (light.kind == LightKind::Point) return;
    const glm::vec3 axis = lightWorldDirection(light, camera);
    // Two unit vectors across the axis.
    const glm::vec3 side = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 across = glm::cross(axis, side);
    if (light.kind == LightKind::Directional) {
        constexpr float kShaft = 0.5f, kBarb = 0.08f;
        const glm::vec3 head = lightMarkerPosition(light, camera);
        out.insert(out.end(), {head - axis * kShaft, head});
        for (const glm::vec3 d : {side, -side, across, -across}) out.insert(out.end(), {head, head - axis * (kBarb * 1.5f) + d * kBarb});
        return;
    }
    constexpr float kDegrees = 3.14159265358979f / 180.0f;
    constexpr int kCircleSegments = 24;
    const glm::vec3 apex = lightWorldPosition(light, camera), centre = spotAimPosition(light, camera);
    const float outer = std::min(std::max(light.outerDeg, light.innerDeg), 80.0f) * kDegrees;
    const float radius = kSpotAimDistance * std::tan(outer);
    const auto rim = [&](int i) {
        const float a = 2.0f * 3.14159265358979f * static_cast<float>(i) / kCircleSegments;
        return centre + (side * std::cos(a) + across * std::sin(a)) * radius;
    };
    out.insert(out.end(), {apex, centre});
    for (int i = 0; i < 4; ++i) out.insert(out.end(), {apex, rim(i * kCircleSegments / 4)});
    for (int i = 0; i < kCircleSegments; ++i) out.insert(out.end(), {rim(i), rim(i + 1)});
}

std::optional<MapSlot> mapOfView(DebugView view) {
    const int i = static_cast<int>(view) - static_cast<int>(DebugView::MapKa);
    if (i < 0 || i >= static_cast<int>(kMapSlotCount)) return std::nullopt;
    return static_cast<MapSlot>(i);
}

std::string_view toString(Primitive v) { return nameOf(kPrimitiveNames, v); }
std::string_view toString(ShadingModel v) { return nameOf(kShadingNames, v); }
std::string_view toString(DebugView v) { return nameOf(kViewNames, v); }
std::string_view toString(OutputEncoding v) { return nameOf(kOutputNames, v); }
std::string_view toString(ToneMap v) { return nameOf(kToneMapNames, v); }
std::string_view toString(AttenuationMode v) { return nameOf(kAttenuationNames, v); }
std::optional<Primitive> primitiveFromString(std::string_view s) { return valueOf(kPrimitiveNames, s); }
std::optional<ShadingModel> shadingFromString(std::string_view s) { return valueOf(kShadingNames, s); }
std::optional<DebugView> viewFromString(std::string_view s) { return valueOf(kViewNames, s); }
std::optional<OutputEncoding> outputFromString(std::string_view s) { return valueOf(kOutputNames, s); }
std::optional<ToneMap> toneMapFromString(std::string_view s) { return valueOf(kToneMapNames, s); }
std::optional<AttenuationMode> attenuationModeFromString(std::string_view s) { return valueOf(kAttenuationNames, s); }

} // namespace phong
