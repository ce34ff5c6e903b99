#include "phong/core/shadows.h"

#include "phong/core/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace phong {

int shadowSlot(const Scene& scene, std::size_t light) {
    if (light >= scene.lights.size() || !scene.lights[light].enabled || !scene.lights[light].shadows) return -1;
    int slot = 0;
    for (std::size_t i = 0; i < light; ++i)
        if (scene.lights[i].enabled && scene.lights[i].shadows) ++slot;
    return slot < kMaxShadowedLights ? slot : -1;
}

int shadowedLightsLeftOut(const Scene& scene) {
    const auto asking = std::count_if(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.enabled && l.shadows; });
    return std::max(0, static_cast<int>(asking) - kMaxShadowedLights);
}

ShadowRays::ShadowRays(const MeshData& mesh, const glm::mat4& modelToWorld) {
    corners_.reserve(mesh.indices.size());
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const std::uint32_t index : mesh.indices) {
        const glm::vec3 p = glm::vec3(modelToWorld * glm::vec4(mesh.vertices[index].position, 1.0f));
        corners_.push_back(p);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    if (!corners_.empty()) scale_ = std::max(glm::length(hi - lo), 1e-6f);
}

namespace {

// Moller-Trumbore: t of the hit with triangle (a, b, c), or a negative number.
float hitOf(glm::vec3 origin, glm::vec3 direction, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 e1 = b - a, e2 = c - a;
    const glm::vec3 p = glm::cross(direction, e2);
    const float determinant = glm::dot(e1, p);
    if (std::abs(determinant) < 1e-12f) return -1.0f; // parallel to the triangle
    const float inverse = 1.0f / determinant;
    const glm::vec3 s = origin - a;
    const float u = glm::dot(s, p) * inverse;
    if (u < 0.0f || u > 1.0f) return -1.0f;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(direction, q) * inverse;
    if (v < 0.0f || u + v > 1.0f) return -1.0f;
    return glm::dot(e2, q) * inverse;
}

} // namespace

bool ShadowRays::occluded(glm::vec3 origin, glm::vec3 direction, float maxDistance) const {
    for (std::size_t i = 0; i + 2 < corners_.size(); i += 3) {
        const float t = hitOf(origin, direction, corners_[i], corners_[i + 1], corners_[i + 2]);
        if (t > 0.0f && t < maxDistance) return true;
    }
    return false;
}

float ShadowRays::nearestHit(glm::vec3 origin, glm::vec3 direction) const {
    float nearest = -1.0f;
    for (std::size_t i = 0; i + 2 < corners_.size(); i += 3) {
        const float t = hitOf(origin, direction, corners_[i], corners_[i + 1], corners_[i + 2]);
        if (t > 0.0f && (nearest < 0.0f || t < nearest)) nearest = t;
    }
    return nearest;
}

float ShadowRays::visibility(const Scene& scene, std::size_t light, glm::vec3 P, glm::vec3 N) const {
    if (shadowSlot(scene, light) < 0) return 1.0f;
    const Light& l = scene.lights[light];
    // Leave the surface by a hair of the model's size, toward the light's side, so the surface
    // the point lies on never shadows it.
    glm::vec3 toLight;
    float distance = std::numeric_limits<float>::infinity();
    if (l.kind == LightKind::Directional) {
        toLight = -lightWorldDirection(l, scene.camera);
    } else {
        const glm::vec3 d = lightWorldPosition(l, scene.camera) - P;
        distance = glm::length(d);
        if (distance <= 0.0f) return 1.0f;
        toLight = d / distance;
    }
    const float lengthN = glm::length(N);
    glm::vec3 unitN = lengthN > 0.0f ? N / lengthN : glm::vec3(0.0f);
    if (glm::dot(unitN, toLight) < 0.0f) unitN = -unitN;
    const float offset = 1e-4f * scale_;
    const glm::vec3 origin = P + unitN * offset + toLight * offset;
    return occluded(origin, toLight, distance - 2.0f * offset) ? 0.0f : 1.0f;
}

const ShadowRays* ShadowRaysCache::forScene(const Scene& scene, MeshCache& meshes) {
    bool anyShadow = false;
    for (std::size_t i = 0; i < scene.lights.size() && !anyShadow; ++i) anyShadow = shadowSlot(scene, i) >= 0;
    if (!anyShadow) return nullptr;
    std::shared_ptr<const MeshData> mesh;
    try {
        mesh = meshes.get(scene.model);
    } catch (const InputError&) {
        return nullptr;
    }
    const glm::mat4 modelToWorld = scene.transform.matrix() * modelNormalization(scene.model, mesh->bounds);
    if (mesh != mesh_ || modelToWorld != modelToWorld_) {
        rays_ = ShadowRays(*mesh, modelToWorld);
        mesh_ = mesh;
        modelToWorld_ = modelToWorld;
    }
    return &rays_;
}

} // namespace phong
