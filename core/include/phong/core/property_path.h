#pragma once
// Scene properties named by path, as session "set" events and the editor's widgets name them:
//   a scene key ("material", "shading", "background"), a field of one ("material.kd",
//   "camera.eye", "attenuation.Fatt"), a light by id ("lights.key") or a light's field
//   ("lights.key.position", "lights.key.enabled"). A light's id cannot be set: ids are stable.
#include "phong/core/json_place.h"
#include "phong/core/scene.h"

#include <string_view>

namespace phong {

// The current value at `path`; InputError at `place` for an unknown path or light.
Json getProperty(const Scene& scene, std::string_view path, const Place& place);

// Sets `path` to `value`, validated and clamped as the file readers do. On error the scene is
// left as it was.
void setProperty(Scene& scene, std::string_view path, const Json& value, const Place& place);

} // namespace phong
