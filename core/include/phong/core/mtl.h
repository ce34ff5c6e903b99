#pragma once
// Import and export of a material as a Wavefront .mtl file (Ka = ka Oa, Kd = kd Od, Ks = ks Os, Ns = n).
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"
#include "phong/core/scene.h"

#include <filesystem>
#include <span>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// The one-token MTL name a material is written under: `name` with spaces, tabs and '#' made '_'
// ("material" for an empty one), then "_2", "_3", ... until it is not in `taken`, which gets it.
std::string uniqueMtlName(const std::string& name, std::set<std::string>& taken);
// `text` safe to write on one line of OBJ or MTL: each control character (a line feed, a
// carriage return, a vertical tab, ESC) is '_', so a name cannot end its line and start another.
std::string oneLine(std::string_view text);
// The same, and one token where the format splits on whitespace (newmtl, usemtl, mtllib): each
// space and '#' is '_' too.
std::string oneToken(std::string_view text);

// Every material as one MTL file: each under a unique one-token name (spaces become '_', a
// repeated name gets "_2"), with enough digits that reading it back gives the same values, and
// its texture maps with their options, each file relative to `folder` (the MTL's) where it can be.
std::string materialsToMtl(std::span<const Material> materials, const std::filesystem::path& folder = {});
std::string materialToMtl(const Material& material, const std::filesystem::path& folder = {});
// A scene's materials, each under its id (which import gives back as the id).
std::string materialsToMtl(const MaterialMap& materials, const std::filesystem::path& folder = {});
void saveMtl(const std::filesystem::path& path, const Material& material); // atomic
void saveMtl(const std::filesystem::path& path, const MaterialMap& materials); // atomic
// Every material in the file; InputError when the file is missing or holds none. Ka/Kd/Ks are
// split into O and k; illum 0 (colour only) and 1 (no highlight) set ka and ks to 0; illum 3 and
// up have no Phong meaning and are warned about; d (or 1 - Tr) is the material's opacity. Texture maps are read
// with their options and found beside the file (mtl_maps.h); a map is never an error.
std::vector<Material> loadMtl(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
// The same for MTL text in memory; `file` names it in messages.
std::vector<Material> parseMtl(std::string_view text, const std::string& file, Diagnostics* diagnostics = nullptr);

} // namespace phong
