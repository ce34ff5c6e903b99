#pragma once
// The texture statements of an MTL file (map_Kd, bump, norm, ...): their options and file names,
// and where the named image really is. tinyobjloader's own reading of them is not used: it cuts a
// file name at its first space and does not know every option's argument count.
#include "phong/core/diagnostics.h"
#include "phong/core/texture_map.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct MapStatement {
    TextureMap map;                     // map.path: the file name as written
    std::vector<std::string> notDrawn;  // options parsed but not applied: "-blendu", "-cc", ...
    std::string problem;                // non-empty: the statement means nothing (no file name, a bad option)
};

// `rest`: the statement after its keyword ("-s 1 1 1 -o 0 0 0 diffuse.png"). Options come first,
// each with its argument count (-o/-s/-t take one to three numbers); the rest of the line,
// spaces included, is the file name.
MapStatement parseMapStatement(std::string_view rest);

// Whether an MTL statement is a map the editor does not draw (map_Ke, disp, decal, refl, the PBR
// extension's map_Pr ...): named once in a warning.
bool isUndrawnMapStatement(std::string_view keyword);

// Where the image a map names is, for an MTL file in `folder`: as written; with Windows
// separators made '/'; an absolute Windows path's file name beside the MTL; a name whose case
// differs from the file on disk. `how` says which of these found it (empty: as written), for a
// warning. nullopt path when none did; then `path` is the name as written, joined to the folder.
struct ResolvedTexture {
    std::filesystem::path path;
    bool found = false;
    std::string how;
};
ResolvedTexture resolveTexturePath(const std::filesystem::path& folder, std::string_view written);

} // namespace phong
