#pragma once
// The shadow catcher (Scene::shadowCatcher): an invisible ground under the model that shows only
// the shadows falling on it, as Blender's shadow catcher and three.js's ShadowMaterial do. The
// renderer draws it (app/render/background_pass.h, shaders/background.frag); this is its rule,
// which the tests hold the drawing to.
//
// The ground is the horizontal plane (world +Y up) through the model's lowest point. It is taken
// as a white surface of equation (7) (ka Oa = kd Od = 1, ks 0) and multiplies what is behind it
// (the background colour, or the environment's image) per channel by
//   share = I(with every light's visibility) / I(every light reaching it),
// so lit ground is invisible and a shadow darkens by the share of the ground's light it takes.
// The ambient term and the environment, which cast no shadow, make shadows lighter.
#include "phong/core/environment_lighting.h"
#include "phong/core/mesh.h"
#include "phong/core/scene.h"
#include "phong/core/shadows.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace phong {

// The ground's height: the lowest world y of the box `bounds` (model space) through worldFromModel.
float groundHeight(const Bounds& bounds, const glm::mat4& worldFromModel);

// The factor what is behind the ground at world point P (on it) is multiplied by, per channel,
// in [0, 1]; 1 where no light reaches the ground at all. `shadows` casts the rays (none: 1).
glm::vec3 shadowCatcherShare(const Scene& scene, glm::vec3 P, const ShadowRays* shadows,
                             const EnvironmentShading* environment = nullptr);

} // namespace phong
