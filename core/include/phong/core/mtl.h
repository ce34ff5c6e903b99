#pragma once
// Import and export of a material as a Wavefront .mtl file (Ka = ka Oa, Kd = kd Od, Ks = ks Os, Ns = n).
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

std::string materialToMtl(const Material& material);
void saveMtl(const std::filesystem::path& path, const Material& material); // atomic
// Every material in the file; InputError when the file is missing or holds none.
std::vector<Material> loadMtl(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
// The same for MTL text in memory; `file` names it in messages.
std::vector<Material> parseMtl(std::string_view text, const std::string& file, Diagnostics* diagnostics = nullptr);

} // namespace phong
