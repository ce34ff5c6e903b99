#pragma once
// Point lights and the attenuation Fatt of the seed's equations (5) and (7).
#include <glm/vec3.hpp>
#include <string>
#include <string_view>

namespace phong {

// The most point lights a scene holds; the renderer's uniform buffer is sized for it.
inline constexpr int kMaxLights = 64;

// The editor's light markers, spheres of these world-space radii: the renderer draws them and the
// viewport picks within them.
inline constexpr float kLightMarkerRadius = 0.06f;
inline constexpr float kLightMarkerEmphasisedRadius = 0.09f; // selected or under the mouse

struct PointLight {
    std::string id;                    // stable, unique in the scene: [A-Za-z0-9_-], 1..32 characters
    glm::vec3 position{2.0f, 2.0f, 2.0f}; // world space
    glm::vec3 ld{1.0f, 1.0f, 1.0f};    // diffuse intensity (RGB, >= 0)
    glm::vec3 ls{1.0f, 1.0f, 1.0f};    // specular intensity (RGB, >= 0)
    bool enabled = true;

    bool operator==(const PointLight&) const = default;
};

// True for ids a light may have; ids name lights in session paths such as lights.key.position.
bool isValidLightId(std::string_view id);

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

} // namespace phong
