#include "phong/core/framing.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace phong {

std::optional<CameraView> cameraViewFromString(std::string_view name) {
    for (const CameraViewInfo& info : kCameraViews)
        if (info.name == name) return info.view;
    return std::nullopt;
}

glm::vec3 viewDirection(CameraView view) {
    for (const CameraViewInfo& info : kCameraViews) {
        if (info.view != view) continue;
        const float azimuth = glm::radians(info.azimuthDeg), elevation = glm::radians(info.elevationDeg);
        return {std::cos(elevation) * std::sin(azimuth), std::sin(elevation), std::cos(elevation) * std::cos(azimuth)};
    }
    return {0.0f, 0.0f, 1.0f};
}

BoundingSphere modelSphere(const Scene& scene, const MeshData& mesh) {
    const glm::mat4 toScene = scene.transform.matrix() * modelNormalization(scene.model, mesh.bounds);
    const glm::vec3 centre = glm::vec3(toScene * glm::vec4(mesh.bounds.center(), 1.0f));
    // The radius in double: a model at 1e30 (or 1e-30) overflows (underflows) it in float.
    const glm::dvec3 a = glm::dvec3(toScene * glm::vec4(mesh.bounds.max, 1.0f)),
                     b = glm::dvec3(toScene * glm::vec4(mesh.bounds.min, 1.0f));
    return {centre, std::max(static_cast<float>(glm::length(a - b) * 0.5), 1e-3f)};
}

Camera framingCamera(const Scene& scene, const MeshData& mesh, glm::vec3 direction, float aspect) {
    Camera camera = scene.camera;
    const BoundingSphere sphere = modelSphere(scene, mesh);
    const float halfY = glm::radians(camera.fovYDeg) * 0.5f;
    const float halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-3f));
    const float distance = sphere.radius / std::sin(std::min(halfX, halfY)) * 1.05f;
    direction = glm::length(direction) > 0.0f ? glm::normalize(direction) : glm::vec3(0, 0, 1);
    camera.target = sphere.centre;
    camera.eye = sphere.centre + direction * distance;
    // From straight above, +Y is along the view: -Z is up on screen, as in a plan drawing.
    camera.up = std::abs(direction.y) > 0.999f ? glm::vec3(0.0f, 0.0f, -direction.y) : glm::vec3(0.0f, 1.0f, 0.0f);
    camera.near = std::max(distance * 0.01f, 1e-3f);
    camera.far = distance * 10.0f + 10.0f;
    return camera;
}

} // namespace phong
