#pragma once
// The scene's model as a Wavefront OBJ with its MTL file beside it: positions and normals as the
// scene draws them (its transform after the normalisation into the unit sphere), texture
// coordinates, one "o" per part with "usemtl" of its material; the MTL holds those materials as
// mtl.h writes them. assimp and tinyobjloader read both back in the test command.
#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phong {

// An image a map names that only a glTF file holds (a GLB's buffer view, a data URI): MTL can
// only name files, so the export writes it out as one beside the MTL.
struct ExportedImage {
    std::filesystem::path path; // beside the MTL
    std::string source;         // the map's path it was read from, "model.glb#/images/0"
    std::string bytes;          // PNG or JPEG (webImage)
};

struct ObjExport {
    std::string obj;
    std::string mtl;
    std::vector<ExportedImage> images;
    std::vector<std::string> notes;
};
// `mtlName` is the MTL file's name the OBJ's mtllib names; maps are written relative to `folder`.
// A map whose image is inside a glTF file names `<MTL's stem>-<glTF's stem>-image<N>.png` (or
// .jpg) in `folder` instead, and that image is in `images`, with a note; one whose image cannot
// be read is left out, with a note.
ObjExport exportObj(const Scene& scene, const MeshData& mesh, const std::string& mtlName, const std::filesystem::path& folder);
// exportObj written to `path`, the .mtl and the images beside it, atomically each. Returns the notes.
std::vector<std::string> writeObj(const Scene& scene, const MeshData& mesh, const std::filesystem::path& path);

} // namespace phong
