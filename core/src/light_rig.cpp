#include "phong/core/light_rig.h"

#include "phong/core/atomic_file.h"
#include "phong/core/scene_json.h"

namespace phong {
namespace {

Light pointLight(std::string id, glm::vec3 position, glm::vec3 ld, glm::vec3 ls) { return Light(std::move(id), position, ld, ls); }

std::vector<LightRig> makeBuiltinRigs() {
    std::vector<LightRig> rigs;
    // The editor's new scene (starterScene): what a user starts with.
    const Scene starter = starterScene();
    rigs.push_back({"default", starter.ambient, starter.lights});
    // The photographer's three-point lighting: a key 45 degrees up and to the side, a dimmer fill
    // on the other side, a rim behind the model to separate it from the background.
    rigs.push_back({"three-point",
                    glm::vec3(0.08f),
                    {pointLight("key", {2.5f, 2.5f, 3.0f}, glm::vec3(1.0f), glm::vec3(1.0f)),
                     pointLight("fill", {-3.0f, 0.5f, 2.5f}, glm::vec3(0.35f), glm::vec3(0.15f)),
                     pointLight("rim", {0.5f, 2.0f, -3.5f}, glm::vec3(0.7f), glm::vec3(0.9f))}});
    // A studio: a large soft key from above (a wide spot, its edge soft) and a low, cool fill.
    Light top = pointLight("softbox", {0.3f, 4.0f, 1.5f}, glm::vec3(1.0f), glm::vec3(0.8f));
    top.kind = LightKind::Spot;
    top.direction = {-0.07f, -1.0f, -0.37f};
    top.innerDeg = 25.0f;
    top.outerDeg = 55.0f;
    rigs.push_back({"studio", glm::vec3(0.12f), {top, pointLight("fill", {-2.5f, -0.5f, 3.0f}, {0.2f, 0.22f, 0.28f}, glm::vec3(0.1f))}});
    // Outdoors: a warm sun high to one side and a blue sky as the ambient.
    Light sun = pointLight("sun", {0.0f, 0.0f, 0.0f}, {1.0f, 0.95f, 0.85f}, {1.0f, 0.95f, 0.85f});
    sun.kind = LightKind::Directional;
    sun.direction = {-0.5f, -0.8f, -0.35f};
    rigs.push_back({"sun-and-sky", {0.18f, 0.22f, 0.3f}, {sun}});
    // A model viewer's headlight: a point at the eye, following the camera.
    Light head = pointLight("headlight", {0.0f, 0.0f, 0.0f}, glm::vec3(1.0f), glm::vec3(1.0f));
    head.headlight = true;
    rigs.push_back({"headlight", glm::vec3(0.1f), {head}});
    // No light at all and no ambient: the environment alone, as Blender's Material Preview and
    // the three.js editor show a material (--lights-rig none).
    rigs.push_back({kNoLightsRigName, glm::vec3(0.0f), {}});
    return rigs;
}

} // namespace

const std::vector<LightRig>& builtinLightRigs() {
    static const std::vector<LightRig> rigs = makeBuiltinRigs(); // immutable once made
    return rigs;
}

std::string builtinLightRigNames() {
    std::string names;
    for (const LightRig& r : builtinLightRigs()) names += (names.empty() ? "" : ", ") + r.name;
    return names;
}

const LightRig* findBuiltinLightRig(std::string_view name) {
    for (const LightRig& r : builtinLightRigs())
        if (r.name == name) return &r;
    return nullptr;
}

LightRig loadLightRig(const std::filesystem::path& path, Diagnostics* diagnostics) {
    const Json root = readJsonFile(path);
    const JsonContext context{path.string(), path.parent_path(), diagnostics};
    const Place place(context, "");
    checkFormatHeader(root, "phong-lights", kLightRigVersion, place);
    LightRig rig;
    rig.name = path.stem().string();
    if (const Json* name = member(root, "name")) rig.name = readString(*name, place / "name");
    if (const Json* ambient = member(root, "ambient")) {
        rig.ambient = readVec3(*ambient, place / "ambient");
        if (rig.ambient.r < 0.0f || rig.ambient.g < 0.0f || rig.ambient.b < 0.0f) (place / "ambient").fail("the ambient cannot be negative");
    }
    const Json* lights = member(root, "lights");
    if (!lights) place.fail("a phong-lights file needs \"lights\"");
    rig.lights = lightsFromJson(*lights, place / "lights");
    return rig;
}

void saveLightRig(const std::filesystem::path& path, const LightRig& rig) {
    const Json j{{"format", "phong-lights"}, {"version", kLightRigVersion}, {"name", rig.name}, {"ambient", toJson(rig.ambient)},
                 {"lights", toJson(rig.lights)}};
    writeFileAtomically(path, jsonFileText(j, path.string()));
}

LightRig lightRigFromOption(const std::string& option, Diagnostics* diagnostics) {
    const std::filesystem::path path(option);
    std::error_code ec;
    const bool looksLikeAFile = path.has_parent_path() || path.has_extension();
    if (!looksLikeAFile && std::filesystem::symlink_status(path, ec).type() == std::filesystem::file_type::not_found) {
        if (const LightRig* rig = findBuiltinLightRig(option)) return *rig;
        throw InputError(located(option, "no such file, nor a built-in light rig (" + builtinLightRigNames() + ")"));
    }
    return loadLightRig(path, diagnostics);
}

LightRig lightRigOf(const Scene& scene, std::string name) {
    LightRig rig{std::move(name), scene.ambient, scene.lights};
    for (Light& light : rig.lights) light.fromModel = false; // saved as a rig, they are the user's
    return rig;
}

std::unique_ptr<Command> makeApplyLightRig(const LightRig& rig) {
    std::vector<std::unique_ptr<Command>> edits;
    edits.push_back(std::make_unique<SetPropertyCommand>("lights", toJson(rig.lights)));
    edits.push_back(std::make_unique<SetPropertyCommand>("ambient", toJson(rig.ambient)));
    return std::make_unique<CompositeCommand>("Light rig " + rig.name, std::move(edits));
}

} // namespace phong
