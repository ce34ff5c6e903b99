#pragma once
// The part of glTF reading the importer and the texture library share: tinygltf set up so every
// file it reads comes through readInputFile, and the materials' conversion with their maps.
#include "phong/core/diagnostics.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace phong {

struct LoadedGltf {
    tinygltf::Model model;
    std::string embeddedImage; // the bytes of the image asked for (readGltfFile's `wantedImage`)
};

// Parses `path` (.gltf or .glb by its extension) with its buffers. Images are not decoded here:
// their names are kept (gltf.h, kGltfImageFragment), and the one numbered `wantedImage`, when it
// is held inside the file, comes back in `embeddedImage`. InputError naming the file and
// tinygltf's message; a required extension this program does not read is refused.
LoadedGltf readGltfFile(const std::filesystem::path& path, Diagnostics* diagnostics, int wantedImage = -1);
// The same for the file's bytes already read (`path` names it and locates its buffers).
LoadedGltf readGltfBytes(const std::string& bytes, const std::filesystem::path& path, Diagnostics* diagnostics,
                         int wantedImage = -1);

// The first three numbers of the array `key` of a JSON object (a colour; RGBA gives its RGB), or
// nullopt when it is missing, shorter, or not three finite numbers: materials' factors and the
// lights' extras read colours this one way.
std::optional<glm::vec3> colourOf(const tinygltf::Value& object, const char* key);
// A URI reference's %XX escapes decoded (glTF's URIs are URI-encoded: "My%20Box.bin").
std::string decodeUri(std::string_view uri);

struct GltfMaterials {
    MaterialMap byId;
    std::vector<std::string> idOfIndex; // the id of the file's material i
};
// Every material of the file by gltf_materials.h's conversion, with the maps it can carry
// (baseColorTexture as map_Kd, specularColorTexture as map_Ks, normalTexture as norm, the
// transforms of KHR_texture_transform); what has no Phong meaning is named in one warning.
GltfMaterials gltfMaterials(const tinygltf::Model& model, const std::filesystem::path& path, Diagnostics* diagnostics);

} // namespace phong
