#pragma once
// Lights (point, directional, spot) and the attenuation Fatt of the seed's equations (5) and (7).
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <utility>

namespace phong {

// The most lights a scene holds; the renderer's uniform buffer is sized for it.
inline constexpr int kMaxLights = 64;

// The most lights that cast shadows at once: a shadow map each (six faces for a point light).
// Lights past it that ask for shadows are drawn unshadowed, and the renderer says so once.
inline constexpr int kMaxShadowedLights = 4;

// The editor's light markers, spheres of these world-space radii: the renderer draws them and the
// viewport picks within them.
inline constexpr float kLightMarkerRadius = 0.06f;
inline constexpr float kLightMarkerEmphasisedRadius = 0.09f; // selected or under the mouse

enum class AttenuationMode {
    None,     // f = 1
    Constant, // f = Fatt, the seed's single uniform
    Distance, // f = min(1, 1 / (c0 + c1 d + c2 d^2)), per light; c = (0, 0, 1) is the seed's 1/d^2
};

struct Attenuation {
    AttenuationMode mode = AttenuationMode::None;
    float Fatt = 1.0f; // in [0,1], used by Constant
    float c0 = 0.0f;   // >= 0, used by Distance
    float c1 = 0.0f;   // >= 0
    float c2 = 1.0f;   // >= 0

    // The factor for a light at distance d from the surface point. Never NaN or inf:
    // a denominator <= 1 (including 0) gives 1.
    float factor(float distance) const;

    bool operator==(const Attenuation&) const = default;
};

// What kind of light (docs/file-formats.md, "Lights"). Equation (7) is the same for each: the
// kind only changes L, the light's direction at the point, and its factor f_l.
enum class LightKind {
    Point,       // at `position`, in every direction (what a light without "kind" is)
    Directional, // from infinitely far: every point is lit along `direction`; no distance falloff (GL's w = 0)
    Spot,        // at `position`, into a cone around `direction` (half-angles inner_deg, outer_deg)
};

// Which attenuation a light has: the scene's (what a light without "attenuation" has), or its own.
enum class LightAttenuation { Scene, None, Constant, Distance };

struct Light {
    Light() = default;
    explicit Light(std::string id_, glm::vec3 position_ = {2.0f, 2.0f, 2.0f}, glm::vec3 ld_ = glm::vec3(1.0f),
                   glm::vec3 ls_ = glm::vec3(1.0f), bool enabled_ = true)
        : id(std::move(id_)), position(position_), ld(ld_), ls(ls_), enabled(enabled_) {}

    std::string id;                    // stable, unique in the scene: [A-Za-z0-9_-], 1..32 characters
    LightKind kind = LightKind::Point;
    glm::vec3 position{2.0f, 2.0f, 2.0f}; // world space (headlight: the camera's frame); not for directional
    // The way the light travels, from the light into the scene (world space; headlight: the
    // camera's frame); directional and spot. Need not be unit length; a zero vector is -Y.
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
    float innerDeg = 20.0f; // spot: full intensity within this half-angle of `direction`
    float outerDeg = 30.0f; // spot: none beyond this one (an outer below the inner is the inner)
    glm::vec3 ld{1.0f, 1.0f, 1.0f};    // diffuse intensity (RGB, >= 0)
    glm::vec3 ls{1.0f, 1.0f, 1.0f};    // specular intensity (RGB, >= 0)
    bool enabled = true;
    // Position and direction are in the camera's frame (x right, y up, looking down -z) and
    // follow the camera, as a model viewer's headlight does.
    bool headlight = false;
    // Casts shadows: equation (7)'s term for this light is multiplied by its visibility at the
    // point (shadow maps in the renderer, a ray cast in the reference). Off by default.
    bool shadows = false;
    LightAttenuation attenuation = LightAttenuation::Scene;
    Attenuation own; // its Fatt, c0, c1, c2, used when `attenuation` is not Scene (own.mode follows it)
    // Brought by the model file on screen (a glTF file's punctual lights), not added by the user:
    // opening another model takes it away (LoadModelCommand). "from_model" in files; a rig saved
    // from the scene's lights is the user's and drops it.
    bool fromModel = false;

    bool operator==(const Light&) const = default;
};

// The attenuation light `light` gets in a scene whose attenuation is `scene`: its own, or the
// scene's; a directional light has none (f = 1: no distance to fall off with).
Attenuation attenuationOf(const Light& light, const Attenuation& scene);
// The spot factor at a point the light reaches along unit direction `travel` (from the light to
// the point), `axis` the light's unit direction in the same frame: 1 for point and directional
// lights; for a spot, t^2 with t = clamp((cos a - cos outer) / (cos inner - cos outer), 0, 1), a
// the angle to the spot's axis: the smooth falloff KHR_lights_punctual's specification
// recommends (and Filament uses).
float spotFactor(const Light& light, glm::vec3 axis, glm::vec3 travel);
// The same cone as t = clamp(cos a scale + offset, 0, 1): what the shaders are given (for a
// point or directional light scale 0, offset 1: t = 1).
struct SpotCone {
    float scale, offset;
};
SpotCone spotCone(const Light& light);
// A direction made unit length; a zero (or not finite) one is -Y.
glm::vec3 unitDirection(glm::vec3 direction);

// True for ids a light may have; ids name lights in session paths such as lights.key.position.
bool isValidLightId(std::string_view id);

} // namespace phong
