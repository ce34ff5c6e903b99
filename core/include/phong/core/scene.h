#pragma once
// The scene the editor edits and the renderer draws: one model, its material, the lights,
// the camera and the view settings. A plain value type: copy it to get a scratch scene.
#include "phong/core/environment.h"
#include "phong/core/light.h"
#include "phong/core/material.h"

#include <functional>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

enum class Primitive { Sphere, Cube, Plane, Torus };

// Generated OBJ normals are smooth across edges whose faces meet at less than this, hard beyond.
inline constexpr float kDefaultCreaseDeg = 60.0f;
// What a model in a file without "crease_deg" means: smooth across every edge, as before it existed.
inline constexpr float kLegacyCreaseDeg = 180.0f;

// What is drawn: a built-in primitive or an OBJ file.
struct ModelSource {
    Primitive primitive = Primitive::Sphere;
    // When not empty, the model is this file (absolute, or relative to the working folder): OBJ,
    // or glTF 2.0 (.gltf, .glb) by its extension.
    std::string filePath;
    float creaseDeg = kDefaultCreaseDeg; // OBJ files: the crease angle of generated normals, [0, 180]
    // OBJ files: each part takes the material its faces name ("usemtl"), when the scene has it.
    // False is a version-1 session's meaning: one material for the whole model.
    bool useMtl = true;

    bool isFile() const { return !filePath.empty(); }
    bool operator==(const ModelSource&) const = default;
};

// Model transform: scale, then rotate X, Y, Z (degrees), then translate.
struct Transform {
    glm::vec3 translate{0.0f};
    glm::vec3 rotateDeg{0.0f};
    float scale = 1.0f; // > 0

    glm::mat4 matrix() const;
    bool operator==(const Transform&) const = default;
};

// A right-handed view as glm::lookAt and glm::perspective build it.
struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 4.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDeg = 45.0f; // in [1, 170]
    float near = 0.1f;     // > 0
    float far = 100.0f;    // > near

    // With a smaller sine of its angle to the view direction, `up` cannot orient the view: lookAt's
    // cross product vanishes (or is all rounding) and the image comes out empty.
    static constexpr float kMinUpSine = 1e-5f;
    // `up`, or a world axis across the view when `up` is (nearly) along it.
    glm::vec3 safeUp() const;
    glm::mat4 view() const; // lookAt(eye, target, safeUp())
    glm::mat4 projection(float aspect) const;
    bool operator==(const Camera&) const = default;
};

// A light's position and unit direction in the world: as given, or, for a headlight, from the
// camera's frame (x right, y up, looking down -z) through the inverse of camera.view().
glm::vec3 lightWorldPosition(const Light& light, const Camera& camera);
glm::vec3 lightWorldDirection(const Light& light, const Camera& camera);
// The light turned into a headlight (or back) where it is now: its position and direction
// re-expressed in the camera's frame (or the world's), so it keeps its place in the world.
Light withHeadlight(Light light, bool headlight, const Camera& camera);
// Whether the viewport draws and picks the light's marker: a headlight has none (it sits at or
// near the eye, where a marker would fill the view); its panel row says where it is.
inline bool hasViewportMarker(const Light& light) { return !light.headlight; }

// Where the viewport draws and picks a light's marker, in the world: a point or spot light's
// position; for a directional light (which has none), the head of its arrow, kSunMarkerDistance
// from the camera's target against the way the light travels, so dragging it turns the light.
inline constexpr float kSunMarkerDistance = 2.0f;
glm::vec3 lightMarkerPosition(const Light& light, const Camera& camera);
// What dragging the marker to world point `p` changes: the position of a point or spot light, or
// the direction of a directional one (from `p` toward the target), in the light's own frame (the
// camera's, for a headlight). `field` is the light's field: "position" or "direction".
struct LightMarkerEdit {
    std::string_view field;
    glm::vec3 value;
};
LightMarkerEdit lightMarkerDraggedTo(const Light& light, const Camera& camera, glm::vec3 p);
// A spot light's second handle, its aim: kSpotAimDistance from its position along its direction,
// where its drawn cone ends. Dragging it to world point `p` turns the spot toward `p` (the
// "direction" field, in the light's own frame).
inline constexpr float kSpotAimDistance = 0.6f;
glm::vec3 spotAimPosition(const Light& light, const Camera& camera);
LightMarkerEdit spotAimDraggedTo(const Light& light, const Camera& camera, glm::vec3 p);
// The viewport's guide lines for a light, as pairs of world-space endpoints appended to `out`: a
// directional light's arrow (its head at the marker, pointing the way the light travels, the
// shaft behind it), a spot's cone (from its position to a circle at the aim handle, its outer
// half-angle, drawn at most 80 degrees wide) and its axis. None for a point light. At most
// kMaxGuideLineEnds ends per light.
inline constexpr std::size_t kMaxGuideLineEnds = 64;
void lightGuideLines(const Light& light, const Camera& camera, std::vector<glm::vec3>& out);

// The material every part falls back to, and the one a primitive and a version-1 scene use.
inline constexpr std::string_view kDefaultMaterialId = "default";

// Materials by id, in id order (the order files list them and the renderer indexes them).
using MaterialMap = std::map<std::string, Material, std::less<>>;
// Part name -> material id: the parts the user reassigned ("model.assign" in files).
using PartAssignment = std::map<std::string, std::string, std::less<>>;

enum class ShadingModel {
    Phong,      // the equation per fragment (the default)
    BlinnPhong, // per fragment, with the half vector H in place of R.V
    Gouraud,    // the equation per vertex, interpolated: what the seed's shaders really compute
};

// What the image shows: the equation's terms, the (bump- and normal-mapped) normal, or, to see
// why a textured part looks as it does, its texture coordinates or one of its maps alone
// (reference.h, mapViewColour, says what each shows). Names: kViewNames in scene.cpp.
enum class DebugView {
    Full,
    Ambient,
    Diffuse,
    Specular,
    Normals,
    TexCoords,
    MapKa,
    MapKd,
    MapKs,
    MapNs,
    MapD,
    MapBump,
    MapNorm,
    MapPm,
    MapPr,
    MapKe,
    MapOcclusion,
};
inline constexpr int kDebugViewCount = 17;
// The map a map view shows (MapSlot order), or nullopt for the other views.
std::optional<MapSlot> mapOfView(DebugView view);
// The views that read the texture coordinates (texcoords and the map views): no G-buffer keeps
// what they show, so every path draws them forward.
inline bool viewReadsTexcoords(DebugView v) { return static_cast<int>(v) >= static_cast<int>(DebugView::TexCoords); }

enum class OutputEncoding {
    Linear, // I_p written as is, clamped to [0,1], as the seed does
    Srgb,   // I_p clamped, then sRGB-encoded
};

// How radiance becomes a displayable value in [0,1], after the exposure (display.h has the
// formulas): None clamps, as the seed's equation does; the others compress highlights.
enum class ToneMap {
    None,    // clamp to [0,1]
    Neutral, // Khronos PBR Neutral (2024): colours kept up to 0.76, the highlights rolled off
    Aces,    // Narkowicz's 2015 fit of the ACES RRT+ODT curve, per channel, no pre-scale
    Agx,     // AgX, Wrensch's minimal fit of Sobotka's curve (the "default" look, no punch)
};

struct Scene {
    ModelSource model;
    Transform transform;
    Camera camera;
    MaterialMap materials{{std::string(kDefaultMaterialId), Material{}}}; // never empty
    PartAssignment assign;
    glm::vec3 ambient{0.2f, 0.2f, 0.2f}; // la, the ambient intensity (RGB, >= 0)
    Attenuation attenuation;
    std::vector<Light> lights;
    ShadingModel shading = ShadingModel::Phong;
    DebugView view = DebugView::Full;
    OutputEncoding output = OutputEncoding::Linear;
    // The display transform: I_p times 2^exposure (EV), tone-mapped, then encoded. A file
    // without them (every version before 4) means 0 and None: the image it always made.
    float exposure = 0.0f;
    ToneMap toneMap = ToneMap::None;
    // Light from an image of the world (environment.h); none unless a file says so.
    Environment environment;
    // Scales the lobes so the material conserves energy (reference.h, lobeScale). Off: the
    // seed's equation as printed, and what a file without the key means.
    bool normalizeEnergy = false;
    glm::vec3 background{0.1f, 0.1f, 0.12f};
    // An invisible ground under the model (at its lowest point) that shows only the shadows
    // falling on it, as Blender's shadow catcher and three.js's ShadowMaterial do: what is behind
    // it is darkened by the share of the ground's light that the shadows take (shadowCatcherShare).
    bool shadowCatcher = false;

    const Light* findLight(std::string_view id) const;
    Light* findLight(std::string_view id);
    // An id not yet used in this scene ("light1", "light2", ...).
    std::string unusedLightId() const;

    const Material* findMaterial(std::string_view id) const;
    Material* findMaterial(std::string_view id);
    // The material `id`; std::out_of_range when the scene has none by that id.
    Material& material(std::string_view id = kDefaultMaterialId);
    const Material& material(std::string_view id = kDefaultMaterialId) const;
    // `base`, or `base` with the first free number appended ("default 2").
    std::string unusedMaterialId(std::string_view base) const;
    // The id of the material a part is drawn with: its assignment, else (with model.useMtl) the
    // material its faces name, else "default", else the first. Every id returned is in `materials`.
    const std::string& materialIdForPart(std::string_view partName, std::string_view partMaterial) const;
    // The index of `id` in `materials` (the renderer's material index), or -1.
    int materialIndex(std::string_view id) const;

    bool operator==(const Scene&) const = default;
};

// The built-in default scene: a lit sphere, the classic material preview. It is also what a file
// leaves out means (a session without "lights" has these two), so it does not change.
Scene defaultScene();

// The scene the editor starts with, File > New makes and --render draws for a model or primitive
// before framing it (framing.h, frameScene): defaultScene() framed from three-quarters above,
// with its two lights where that view shows their markers (a key above right in front, a fill at
// the left), so a new user sees what there is to drag. Framing the sphere again changes nothing.
Scene starterScene();

// Names used in files and on the command line ("sphere", "blinn-phong", "srgb", ...).
std::string_view toString(Primitive);
std::string_view toString(ShadingModel);
std::string_view toString(DebugView);
std::string_view toString(OutputEncoding);
std::string_view toString(ToneMap);
std::string_view toString(AttenuationMode);
std::optional<Primitive> primitiveFromString(std::string_view);
std::optional<ShadingModel> shadingFromString(std::string_view);
std::optional<DebugView> viewFromString(std::string_view);
std::optional<OutputEncoding> outputFromString(std::string_view);
std::optional<ToneMap> toneMapFromString(std::string_view);
std::optional<AttenuationMode> attenuationModeFromString(std::string_view);
// Every name of an enum, ", "-separated, in its table's order: for messages and the docs.
std::string primitiveNames();
std::string shadingNames();
std::string viewNames();
std::string outputNames();
std::string toneMapNames();
std::string attenuationModeNames();
// Every name of an enum, in its table's order, each a null-terminated literal: for the panels'
// choices, read from the same table as toString.
std::span<const std::string_view> shadingNameList();
std::span<const std::string_view> viewNameList();
std::span<const std::string_view> outputNameList();
std::span<const std::string_view> toneMapNameList();
std::span<const std::string_view> attenuationModeNameList();
std::span<const std::string_view> lightKindNameList();
std::span<const std::string_view> lightAttenuationNameList();
std::string lightKindNames();
std::string lightAttenuationNames();
std::string_view toString(LightKind);
std::string_view toString(LightAttenuation);
std::optional<LightKind> lightKindFromString(std::string_view);
std::optional<LightAttenuation> lightAttenuationFromString(std::string_view);

} // namespace phong
