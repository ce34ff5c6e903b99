#include "phong/core/framing.h"

#include "phong/core/gltf.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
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
    return framingCamera(scene.camera, modelSphere(scene, mesh), direction, aspect);
}

Camera framingCamera(const Camera& base, BoundingSphere sphere, glm::vec3 direction, float aspect) {
    Camera camera = base;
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

namespace {

// The camera's frame: right, up and back (towards the eye), orthonormal.
glm::mat3 viewFrame(const Camera& camera) {
    const glm::vec3 back = glm::normalize(camera.eye - camera.target);
    const glm::vec3 right = glm::normalize(glm::cross(camera.safeUp(), back));
    return glm::mat3(right, glm::cross(back, right), back);
}

} // namespace

glm::vec3 showingDirection(const Scene& scene, const MeshData& mesh) {
    const glm::vec3 threeQuarter = viewDirection(CameraView::ThreeQuarter);
    const glm::mat4 toScene = scene.transform.matrix() * modelNormalization(scene.model, mesh.bounds);
    constexpr int kDirections = 8;
    std::array<glm::vec3, kDirections> directions;
    for (int i = 0; i < kDirections; ++i) {
        const float turn = glm::radians(45.0f * static_cast<float>(i));
        directions[static_cast<std::size_t>(i)] = {threeQuarter.x * std::cos(turn) + threeQuarter.z * std::sin(turn), threeQuarter.y,
                                                   -threeQuarter.x * std::sin(turn) + threeQuarter.z * std::cos(turn)};
    }
    // A glTF file says which way is front: +Z faces the viewer (glTF 2.0, 3.4). Seen from the
    // three-quarter view on that side, whatever its shape.
    if (scene.model.isFile() && isGltfFile(scene.model.filePath)) return threeQuarter;
    // Toward and away from each direction: a closed model faces as much surface away from any
    // direction as toward it (both are its silhouette's area), an open one (the Cornell box,
    // a room, a terrain) has a side it is meant to be seen from.
    std::array<double, kDirections> facing{}, away{};
    std::array<double, kDirections> facingCount{}; // the same, each triangle counted once: detail

    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3 a = glm::vec3(toScene * glm::vec4(mesh.vertices[mesh.indices[t]].position, 1.0f));
        const glm::vec3 b = glm::vec3(toScene * glm::vec4(mesh.vertices[mesh.indices[t + 1]].position, 1.0f));
        const glm::vec3 c = glm::vec3(toScene * glm::vec4(mesh.vertices[mesh.indices[t + 2]].position, 1.0f));
        const glm::dvec3 areaNormal = 0.5 * glm::cross(glm::dvec3(b - a), glm::dvec3(c - a)); // length: the area
        if (!std::isfinite(areaNormal.x + areaNormal.y + areaNormal.z)) continue;
        for (int i = 0; i < kDirections; ++i) {
            const double cosineArea = glm::dot(areaNormal, glm::dvec3(directions[static_cast<std::size_t>(i)]));
            facing[static_cast<std::size_t>(i)] += std::max(0.0, cosineArea);
            away[static_cast<std::size_t>(i)] += std::max(0.0, -cosineArea);
            const double area = glm::length(areaNormal);
            if (area > 0.0) facingCount[static_cast<std::size_t>(i)] += std::max(0.0, cosineArea / area);
        }
    }
    // The side whose net facing area (toward minus away) is largest, when it beats the
    // three-quarter view's by over 15 % of what faces it: an elongated closed model (a cow, seen
    // broadside, faces more area but as much away) keeps the three-quarter view.
    const auto net = [&](std::size_t i) { return facing[i] - away[i]; };
    std::size_t best = 0;
    for (std::size_t i = 1; i < facing.size(); ++i)
        if (net(i) > net(best)) best = i;
    if (net(best) > std::max(net(0), 0.0) + 0.15 * facing[best]) return directions[best];
    // A closed model: the side showing the most detail, its triangles per unit of visible area
    // (a face, a head, a spout are finely made; a back or a flank is not), when that is over 15 %
    // more than the three-quarter view's. The cow is seen from its head, not its rump.
    const auto detail = [&](std::size_t i) { return facing[i] > 0.0 ? facingCount[i] / facing[i] : 0.0; };
    best = 0;
    for (std::size_t i = 1; i < facing.size(); ++i)
        if (detail(i) > detail(best)) best = i;
    return detail(best) > detail(0) * 1.15 ? directions[best] : threeQuarter;
}

void moveLightsWithView(std::vector<Light>& lights, const Camera& from, const Camera& to) {
    const float fromDistance = glm::length(from.eye - from.target), toDistance = glm::length(to.eye - to.target);
    if (!(fromDistance > 0.0f) || !(toDistance > 0.0f)) return;
    const glm::mat3 fromFrame = viewFrame(from), toFrame = viewFrame(to);
    const float scale = toDistance / fromDistance;
    for (Light& light : lights) {
        const glm::vec3 local = glm::transpose(fromFrame) * (light.position - from.target);
        light.position = to.target + toFrame * (local * scale);
    }
}

void frameScene(Scene& scene, const MeshData& mesh, float aspect, LightsFollow lights) {
    const Camera before = scene.camera;
    scene.camera = framingCamera(scene, mesh, showingDirection(scene, mesh), aspect);
    if (lights == LightsFollow::Yes) moveLightsWithView(scene.lights, before, scene.camera);
}

} // namespace phong
