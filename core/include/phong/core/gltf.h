#pragma once
// glTF 2.0 in and out (docs/file-formats.md, "glTF"). Reading goes through tinygltf, with every
// file it touches read by readInputFile (regular files only, the glTF cap); writing is our own,
// so each field written is one this file's table of conversions names.
//
// A glTF file becomes the model of a scene: every triangle primitive of every node of its scene,
// with the node transforms applied, is a part named "<node>/<mesh>"; its materials become the
// scene's by the conversion of gltf_materials.h; KHR_lights_punctual lights become lights.
#include "phong/core/diagnostics.h"
#include "phong/core/light.h"
#include "phong/core/material.h"
#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// ".gltf" or ".glb", in any case: the files the model loaders send here.
bool isGltfFile(const std::filesystem::path& path);

// An image held inside a glTF file (a data URI, or a GLB's buffer view) is named by the file's
// path and this fragment with its index, "model.glb#/images/2", wherever a map names an image:
// the texture library reads it back out of the file (readGltfEmbeddedImage).
inline constexpr std::string_view kGltfImageFragment = "#/images/";
// The container and image index of such a name; nullopt for any other path (or one that exists
// as a file of its own).
struct GltfImageReference {
    std::filesystem::path container;
    int index = 0;
};
std::optional<GltfImageReference> gltfImageReference(const std::string& path);
// The encoded bytes (PNG, JPEG) of image `index` of `container`. InputError naming the file and
// the image when it has none there.
std::string readGltfEmbeddedImage(const GltfImageReference& image);
// The files a .gltf or .glb names beside itself: its buffers' and images' URIs (data: URIs are
// inside it), decoded and from its folder. InputError as reading it gives.
std::vector<std::filesystem::path> gltfExternalFiles(const std::filesystem::path& path);
// The extension an encoded image's signature says it has: ".png", ".jpg", or "" for anything
// else (PNG and JPEG are the only images glTF holds without extensions).
std::string encodedImageExtension(std::string_view bytes);

struct GltfModel {
    MeshData mesh;            // in the file's units, node transforms applied
    MaterialMap materials;    // by id, from the materials the parts use (none: the default)
    std::vector<Light> lights; // KHR_lights_punctual, in the file's units (world space of the scene)
    std::size_t skippedPrimitives = 0; // points and lines
};

// Loads `path` (.gltf with its .bin and images, or data URIs, or .glb). InputError
// "FILE: /meshes/0/primitives/1/indices: accessor 7 reads past the end of buffer view 2" for what
// cannot be read; warnings (what has no Phong meaning, each named once; points and lines skipped)
// go to `diagnostics`.
// `warnings` picks which of them go to `diagnostics`: the mesh loader and the materials' reader
// each read the file, and each says its own once.
enum class GltfWarnings { All, Mesh, Materials };
GltfModel loadGltf(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr, GltfWarnings warnings = GltfWarnings::All);
// The same for the file's bytes in memory; `path` names it in messages, says by its extension
// whether it is a GLB, and locates its buffers and images.
GltfModel parseGltf(const std::string& bytes, const std::filesystem::path& path, Diagnostics* diagnostics = nullptr,
                    GltfWarnings warnings = GltfWarnings::All);

// What export writes: the JSON text, and the binary buffer (vertices, indices, for .glb also the
// images) that the .bin file or the GLB's second chunk holds.
enum class GltfContainer { Separate, Binary }; // .gltf + .bin + images beside, or one .glb
struct GltfExport {
    std::string json;
    std::string bin;
    std::vector<std::string> notes; // what the conversion left out, each said once
};
// The scene as glTF: its model (every part, with its material), the lights, the camera.
// `binName` is the .bin file's name the JSON refers to (Separate only); image files are
// referenced by a path relative to `outputFolder`, or copied into the GLB.
GltfExport exportGltf(const Scene& scene, const MeshData& mesh, GltfContainer container, const std::string& binName,
                      const std::filesystem::path& outputFolder);
// A Binary export as the bytes of one .glb: the 12-byte header, the JSON chunk padded with
// spaces, the BIN chunk with zeros.
std::string glbBytes(const GltfExport& exported);
// exportGltf written to `path` (by its extension: .gltf and a .bin beside it, or .glb),
// atomically. Returns the notes.
std::vector<std::string> writeGltf(const Scene& scene, const MeshData& mesh, const std::filesystem::path& path);

} // namespace phong
