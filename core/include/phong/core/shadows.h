#pragma once
// Shadows: which lights cast them, and the CPU reference's visibility of a light from a surface
// point by a ray cast against the model (the sharp shadow the renderer's shadow maps approximate;
// docs/rendering.md, "Shadows"). In equation (7) a shadowed light's term is f_l * visibility * (...).
#include "phong/core/mesh.h"
#include "phong/core/mesh_cache.h"
#include "phong/core/scene.h"

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

namespace phong {

// The shadow slot (0 .. kMaxShadowedLights - 1) of scene.lights[light], or -1 when it casts none:
// enabled lights with "shadows" take the slots in the scene's order; those past the last slot are
// drawn unshadowed.
int shadowSlot(const Scene& scene, std::size_t light);
// Lights that ask for shadows and get none (past the last slot), for the renderer's note.
int shadowedLightsLeftOut(const Scene& scene);

// The model's triangles in the world, each ray tested against every one (no acceleration
// structure: the reference answers for one pixel of the inspector, or a test's small scene).
class ShadowRays {
public:
    ShadowRays() = default;
    // `modelToWorld`: the model's normalization then the scene's model transform.
    ShadowRays(const MeshData& mesh, const glm::mat4& modelToWorld);

    // 1 when no triangle lies between world point P (normal N, used to leave the surface) and
    // scene.lights[light], else 0; 1 for a light that casts no shadow (shadowSlot -1).
    float visibility(const Scene& scene, std::size_t light, glm::vec3 P, glm::vec3 N) const;
    // True when the ray origin + t direction (direction unit) hits a triangle for some t in
    // (0, maxDistance).
    bool occluded(glm::vec3 origin, glm::vec3 direction, float maxDistance) const;
    // The nearest hit's t along the ray, or a negative number for none (the tests' camera rays).
    float nearestHit(glm::vec3 origin, glm::vec3 direction) const;

private:
    std::vector<glm::vec3> corners_; // three per triangle, world space
    float scale_ = 1.0f;             // the model's extent, for the offset that leaves the surface
};

// The reference's rays for the scene's model, made again only when the mesh or the model's
// transform changes: for the pixel inspector, which answers for one pixel at a time.
class ShadowRaysCache {
public:
    // Null when no light of `scene` casts a shadow (the reference then needs no rays), or when
    // its model cannot be loaded (the caller has said why already: the old mesh is on screen).
    const ShadowRays* forScene(const Scene& scene, MeshCache& meshes);

private:
    std::shared_ptr<const MeshData> mesh_;
    glm::mat4 modelToWorld_{0.0f};
    ShadowRays rays_;
};

} // namespace phong
