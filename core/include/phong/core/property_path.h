#pragma once
// Scene properties named by path, as session "set" events and the editor's widgets name them.
// One resolver over the path's segments, with the collections keyed by id at any depth:
//
//   ambient | shading | view | output | background          a scene value
//   transform[.<field>] | camera[.<field>] | attenuation[.<field>]
//   materials[.<id>[.<field>]]                              "materials.leftWall.Od", materials["a.b"].Od
//   lights[.<id>[.<field>]]                                 "lights.key.position"
//   model[.<field>] | model.assign[.<part>]                 "model.assign.tall_block"
//
// Fields are those of field_schema.h. A material id or part name may hold dots ("Material.001"):
// written bare, a material path is resolved against the ids the scene has (the whole rest when
// that is an id, else the rest up to its last dot), which is what files written before brackets
// mean. Written in brackets as a JSON string it is exactly that id, whatever ids the scene holds:
// materials["a.kd"].kd, model.assign["tall.block"]. The editor writes an id that holds '.', '[',
// ']' or '"' bracketed (materialPath, assignPath), so every path it records addresses one thing.
// model.primitive and model.obj set the model to a primitive or a file, whichever it was; only an
// OBJ model has crease_deg and use_mtl. A light's id cannot be set: ids are
// stable. Setting model.assign.<part> to null removes the assignment. Every edit reads and
// writes the addressed value only; the rest of the scene is not touched.
#include "phong/core/json_place.h"
#include "phong/core/scene.h"

#include <optional>
#include <string>
#include <string_view>

namespace phong {

// The current value at `path`; InputError at `place` for an unknown path, light or material.
Json getProperty(const Scene& scene, std::string_view path, const Place& place);

// Sets `path` to `value`, validated and clamped as the file readers do. On error the scene is
// left as it was.
void setProperty(Scene& scene, std::string_view path, const Json& value, const Place& place);

// setProperty, saying whether a camera field is checked against the rest of the camera (near
// below far, eye apart from target). Unchecked is for checking a value without its scene.
enum class Combinations { Checked, Unchecked };
void setPropertyChecked(Scene& scene, std::string_view path, const Json& value, const Place& place, Combinations combinations);

// Checks `value` for `path` as setProperty would (type errors throw, clamps warn at `place`),
// without a scene: on a scratch one that has the light, material or part the path names. Whether
// those exist in the real scene is for setProperty to say.
void checkPropertyValue(std::string_view path, const Json& value, const Place& place);

// True for the paths that change how the scene is looked at rather than what it is: the camera,
// the debug view and the output encoding. Edits of them are recorded but are not undo steps.
bool isViewPath(std::string_view path);

// The id and the rest of a path under `collection` ("materials", "model.assign"), read as the
// newest version reads it (a bracketed id, or up to the first dot); nothing for another path.
struct IdPath {
    std::string id, rest;
};
std::optional<IdPath> splitIdPath(std::string_view path, std::string_view collection);

// Whether an id is written bracketed in a path (it holds '.', '[', ']' or '"', or is empty).
bool idNeedsBrackets(std::string_view id);

// Paths built from parts, for the editor's widgets: no string literals for ids there.
std::string materialPath(std::string_view id);
std::string materialPath(std::string_view id, std::string_view field);
std::string lightPath(std::string_view id);
std::string lightPath(std::string_view id, std::string_view field);
std::string assignPath(std::string_view part);
std::string sectionPath(std::string_view section, std::string_view field); // "camera.eye"

} // namespace phong
