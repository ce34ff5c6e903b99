#pragma once
// The JSON form of the scene and its parts, shared by presets, sessions and property edits.
// Readers take every key as optional (the documented default stands in), ignore unknown keys
// with a warning, clamp finite out-of-range values with a warning and throw InputError for
// anything else. See docs/file-formats.md.
#include "phong/core/json_place.h"
#include "phong/core/scene.h"

#include <filesystem>

namespace phong {

Json toJson(const Material& material);
Material materialFromJson(const Json& value, const Place& place, const Material& defaults = {});

Json toJson(const PointLight& light);
PointLight lightFromJson(const Json& value, const Place& place);

Json toJson(const Attenuation& attenuation);
Attenuation attenuationFromJson(const Json& value, const Place& place, const Attenuation& defaults = {});

Json toJson(const Transform& transform);
Transform transformFromJson(const Json& value, const Place& place, const Transform& defaults = {});

Json toJson(const Camera& camera);
Camera cameraFromJson(const Json& value, const Place& place, const Camera& defaults = {});

// OBJ paths are written relative to `baseDir` and read relative to the context's baseDir.
Json toJson(const ModelSource& model, const std::filesystem::path& baseDir);
ModelSource modelFromJson(const Json& value, const Place& place);

Json toJson(const Scene& scene, const std::filesystem::path& baseDir);
// Keys missing from `value` keep the value they have in `defaults`.
Scene sceneFromJson(const Json& value, const Place& place, const Scene& defaults = defaultScene());

} // namespace phong
