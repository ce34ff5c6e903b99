#pragma once
// The scene's model as a Wavefront OBJ with its MTL file beside it: positions and normals as the
// scene draws them (its transform after the normalisation into the unit sphere), texture
// coordinates, one "o" per part with "usemtl" of its material; the MTL holds those materials as
// mtl.h writes them. assimp and tinyobjloader read both back in the test command.
#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <array>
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
// What an OBJ export does with the maps' image files.
enum class MapFiles {
    CopyBeside, // each image copied beside the MTL (the default): the folder is whole, it moves and mails as one
    Reference,  // each image named where it is, relative to the MTL's folder ("../../textures/wood.png")
};
inline constexpr std::array<std::pair<MapFiles, std::string_view>, 2> kMapFilesNames{{{MapFiles::CopyBeside, "copy"},
                                                                                     {MapFiles::Reference, "reference"}}};

// The MTL file an OBJ export at `obj` writes beside it: the OBJ's name as one token (spaces and
// control characters '_', as mtllib needs) and .mtl.
std::filesystem::path objMtlPath(const std::filesystem::path& obj);

// `mtlName` is the MTL file's name the OBJ's mtllib names; maps are written relative to `folder`.
// With CopyBeside, a map's image not already in `folder` is copied there, byte for byte, as
// `<MTL's stem>-<its name>` (numbered when two images share a name), and is in `images`. A map
// whose image is inside a glTF file names `<MTL's stem>-<glTF's stem>-image<N>.png` (or .jpg) in
// `folder` whatever `maps` says, with a note; one whose image cannot be read is left out, with a note.
ObjExport exportObj(const Scene& scene, const MeshData& mesh, const std::string& mtlName, const std::filesystem::path& folder,
                    MapFiles maps = MapFiles::CopyBeside);
// exportObj written to `path`, the .mtl and the images beside it, atomically each. Returns the notes.
std::vector<std::string> writeObj(const Scene& scene, const MeshData& mesh, const std::filesystem::path& path,
                                  MapFiles maps = MapFiles::CopyBeside);

} // namespace phong
