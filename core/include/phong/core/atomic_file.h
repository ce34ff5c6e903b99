#pragma once
#include <filesystem>
#include <string_view>

namespace phong {

// Writes `contents` to a temporary file in the target's folder, flushes it to disk, then renames
// it over `path`, so a crash or a full disk never leaves a half-written file: the target holds
// either its old contents or the new ones. Throws InputError naming the file on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

} // namespace phong
