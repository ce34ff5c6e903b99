#include "phong/core/shadow_catcher.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <limits>

namespace phong {

float groundHeight(const Bounds& bounds, const glm::mat4& worldFromModel) {
    float lowest = std::numeric_limits<float>::max();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p{corner & 1 ? bounds.max.x : bounds.min.x, corner & 2 ? bounds.max.y : bounds.min.y,
                          corner & 4 ? bounds.max.z : bounds.min.z};
        lowest = std::min(lowest, (worldFromModel * glm::vec4(p, 1.0f)).y);
    }
    return lowest;
}

glm::vec3 shadowCatcherShare(const Scene& scene, glm::vec3 P, const ShadowRays* shadows, const EnvironmentShading* environment) {
    // White and matte: only the ambient and diffuse terms, each light's f_l ld (L.N).
    Material ground;
    ground.Oa = ground.Od = ground.Os = glm::vec3(1.0f);
    ground.ka = ground.kd = 1.0f;
    ground.ks = 0.0f;
    const glm::vec3 up{0.0f, 1.0f, 0.0f};
    const glm::vec3 eye = P + up; // above: the ground faces it (its lighting is only diffuse)
    const glm::vec3 lit = evaluateLighting(scene, ground, P, up, eye, nullptr, environment).sum();
    const glm::vec3 shadowed = evaluateLighting(scene, ground, P, up, eye, shadows, environment).sum();
    glm::vec3 share{1.0f};
    for (int c = 0; c < 3; ++c)
        if (lit[c] > 0.0f) share[c] = std::clamp(shadowed[c] / lit[c], 0.0f, 1.0f);
    return share;
}

} // namespace phong
