#pragma once
// The file browser's recent files and folders, newest first: the phong-recent format, version 1,
// in $XDG_STATE_HOME/phong-editor/recent.json (docs/file-formats.md).
#include "phong/core/diagnostics.h"

#include <filesystem>
#include <vector>

namespace phong {

inline constexpr int kRecentVersion = 1;

struct RecentFiles {
    static constexpr std::size_t kLimit = 10;
    std::vector<std::filesystem::path> files, folders; // absolute

    // Puts `file` (and its folder) first, once each, keeping the newest kLimit.
    void add(const std::filesystem::path& file);
};

// A missing file is an empty list; a broken one throws InputError naming it.
RecentFiles loadRecentFiles(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
void saveRecentFiles(const std::filesystem::path& path, const RecentFiles& recent); // atomic

} // namespace phong
