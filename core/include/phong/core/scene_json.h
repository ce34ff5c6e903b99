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
// A texture map as files hold it: {"file": path, then only the options that differ from the
// defaults: "offset": [u, v], "scale": [u, v], "clamp": true, "imfchan": "r", "mm": [base, gain],
// "bm": x}. Read from that, or from a bare file name; a relative file is taken from the file's
// folder (the context's baseDir).
Json toJson(const TextureMap& map);
TextureMap textureMapFromJson(const Json& value, const Place& place);
// Every map file of the materials in `materials` (a "materials" object, or one material's)
// rewritten relative to `baseDir` where it can be: for a file saved there.
void makeMapFilesRelative(Json& materials, const std::filesystem::path& baseDir, bool oneMaterial);
Material materialFromJson(const Json& value, const Place& place, const Material& defaults = {});

Json toJson(const MaterialMap& materials);
// Each id of `value` read over the material `defaults` has under it (or Material{}); the other
// ids of `defaults` stay. At least one and at most kMaxMaterials materials.
MaterialMap materialsFromJson(const Json& value, const Place& place, const MaterialMap& defaults = {});

Json toJson(const Light& light);
Light lightFromJson(const Json& value, const Place& place);
std::string readLightId(const Json& value, const Place& place);
Json toJson(const std::vector<Light>& lights);
std::vector<Light> lightsFromJson(const Json& value, const Place& place); // ids unique, at most kMaxLights

Json toJson(const Attenuation& attenuation);
// An environment that is on as an object, none as null. Its file is written relative to baseDir.
Json toJson(const Environment& environment, const std::filesystem::path& baseDir = {});
// null is none; an object is read over `defaults`.
Environment environmentFromJson(const Json& value, const Place& place, const Environment& defaults = {});
Attenuation attenuationFromJson(const Json& value, const Place& place, const Attenuation& defaults = {});

Json toJson(const Transform& transform);
Transform transformFromJson(const Json& value, const Place& place, const Transform& defaults = {});

Json toJson(const Camera& camera);
Camera cameraFromJson(const Json& value, const Place& place, const Camera& defaults = {});
// What a camera must be as a whole (near > 0, far > near, eye not the target, up not zero); an
// up along the view is replaced, with a warning.
void checkCamera(Camera& camera, const Place& place);

// OBJ paths are written relative to `baseDir` and read relative to the context's baseDir.
Json toJson(const ModelSource& model, const std::filesystem::path& baseDir);
// (A model object may hold "assign", which is the scene's: see sceneFromJson.)
ModelSource modelFromJson(const Json& value, const Place& place);

Json toJson(const PartAssignment& assign);
PartAssignment assignmentFromJson(const Json& value, const Place& place);

// Whether the file being read means one material for the whole model (a version-1 session).
bool readsOneMaterial(const Place& place);

Json toJson(const Scene& scene, const std::filesystem::path& baseDir);
// Keys missing from `value` keep the value they have in `defaults`. `modelMaterials` are the
// materials the scene's model brings (modelMaterials()): they join the scene's, and the file's
// values for their ids are read over them. A version-1 file (see readsOneMaterial) has one
// "material", the default one, and no "materials".
Scene sceneFromJson(const Json& value, const Place& place, const Scene& defaults = defaultScene(),
                    const MaterialMap& modelMaterials = {});

} // namespace phong
