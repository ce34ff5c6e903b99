#pragma once
// A glTF file's bytes with its JSON replaced, for the passes that mend what tinygltf would refuse
// before it reads the file (gltf_meshopt.h's fallback buffers, gltf_draco.h's index accessors).
#include <string>

namespace phong {

// The .gltf's new text, or the GLB again: its header, `json` as its JSON chunk (padded with
// spaces to 4 bytes), then every chunk after the old JSON chunk as it was. `bytes` is a GLB whose
// header was checked (jsonTextOf) where `binary`.
std::string withJsonReplaced(const std::string& bytes, bool binary, std::string json);

} // namespace phong
