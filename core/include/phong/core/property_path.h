#pragma once
// Scene properties named by path, as session "set" events and the editor's widgets name them.
// One resolver over the path's segments, with the collections keyed by id at any depth:
//
//   ambient | shading | view | output | background          a scene value
//   transform[.<field>] | camera[.<field>] | attenuation[.<field>]
//   materials[.<id>[.<field>]]                              "materials.leftWall.Od"
//   lights[.<id>[.<field>]]                                 "lights.key.position"
//   model[.<field>] | model.assign[.<part>]                 "model.assign.tall_block"
//
// Fields are those of field_schema.h. A material id or part name may hold dots ("Material.001"):
// a material path is resolved against the ids the scene has. A light's id cannot be set: ids are
// stable. Setting model.assign.<part> to null removes the assignment. Every edit reads and
// writes the addressed value only; the rest of the scene is not touched.
#include "phong/core/json_place.h"
#include "phong/core/scene.h"

#include <string>
#include <string_view>

namespace phong {

// The current value at `path`; InputError at `place` for an unknown path, light or material.
Json getProperty(const Scene& scene, std::string_view path, const Place& place);

// Sets `path` to `value`, validated and clamped as the file readers do. On error the scene is
// left as it was.
void setProperty(Scene& scene, std::string_view path, const Json& value, const Place& place);

// Checks `value` for `path` as setProperty would (type errors throw, clamps warn at `place`),
// without a scene: on a scratch one that has the light, material or part the path names. Whether
// those exist in the real scene is for setProperty to say.
void checkPropertyValue(std::string_view path, const Json& value, const Place& place);

// True for the paths that change how the scene is looked at rather than what it is: the camera,
// the debug view and the output encoding. Edits of them are recorded but are not undo steps.
bool isViewPath(std::string_view path);

// Paths built from parts, for the editor's widgets: no string literals for ids there.
std::string materialPath(std::string_view id);
std::string materialPath(std::string_view id, std::string_view field);
std::string lightPath(std::string_view id);
std::string lightPath(std::string_view id, std::string_view field);
std::string assignPath(std::string_view part);
std::string sectionPath(std::string_view section, std::string_view field); // "camera.eye"

} // namespace phong
