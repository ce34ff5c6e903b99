#include "phong/core/light.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>

namespace phong {

bool isValidLightId(std::string_view id) {
    if (id.empty() || id.size() > 32) return false;
    return std::all_of(id.begin(), id.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

float Attenuation::factor(float distance) const {
    switch (mode) {
    case AttenuationMode::None: return 1.0f;
    case AttenuationMode::Constant: return Fatt;
    case AttenuationMode::Distance: {
        // min(1, 1/x) == 1/max(1, x) for x > 0, and the right side also covers x == 0.
        const float denominator = c0 + c1 * distance + c2 * distance * distance;
        return 1.0f / std::max(1.0f, denominator);
    }
    }
    return 1.0f;
}

Attenuation attenuationOf(const Light& light, const Attenuation& scene) {
    if (light.kind == LightKind::Directional) return Attenuation{};
    if (light.attenuation == LightAttenuation::Scene) return scene;
    Attenuation a = light.own;
    a.mode = light.attenuation == LightAttenuation::None       ? AttenuationMode::None
             : light.attenuation == LightAttenuation::Constant ? AttenuationMode::Constant
                                                               : AttenuationMode::Distance;
    return a;
}

glm::vec3 unitDirection(glm::vec3 direction) {
    const float length = glm::length(direction);
    return length > 0.0f && std::isfinite(length) ? direction / length : glm::vec3(0.0f, -1.0f, 0.0f);
}

SpotCone spotCone(const Light& light) {
    if (light.kind != LightKind::Spot) return {0.0f, 1.0f};
    constexpr float kDegrees = 3.14159265358979f / 180.0f;
    const float inner = std::clamp(light.innerDeg, 0.0f, 90.0f);
    const float outer = std::max(inner, std::clamp(light.outerDeg, 0.0f, 90.0f));
    const float cosInner = std::cos(inner * kDegrees), cosOuter = std::cos(outer * kDegrees);
    // t = cos a * scale + offset; a cone whose edges coincide steps at them (a tiny width).
    const float scale = 1.0f / std::max(cosInner - cosOuter, 1e-4f);
    return {scale, -cosOuter * scale};
}

float spotFactor(const Light& light, glm::vec3 axis, glm::vec3 travel) {
    const SpotCone cone = spotCone(light);
    const float t = std::clamp(glm::dot(axis, travel) * cone.scale + cone.offset, 0.0f, 1.0f);
    return t * t;
}

} // namespace phong
