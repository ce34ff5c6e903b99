#pragma once
// The workspace as it was left: the window's place and size, the columns' widths, the strip,
// which panels show. `phong-workspace` version 2 in $XDG_CONFIG_HOME/phong-editor/workspace.json
// (version 2: the sizes as shares of the window; version 1's pixels are read as shares of the
// window they were saved with),
// written atomically when the editor ends and read when it starts; a file that cannot be read
// leaves the defaults and says why (docs/file-formats.md).
#include "editor_context.h"

#include "phong/core/diagnostics.h"

#include <filesystem>
#include <optional>

namespace phong {

struct WindowPlacement {
    int x = 0, y = 0;              // screen coordinates of the window's top left
    int width = 1320, height = 820; // the window's size in screen coordinates
    bool placed = false;           // x and y were saved (a window manager may not say)
};

struct SavedWorkspace {
    WorkspaceState state;
    WindowPlacement window;
};

inline constexpr int kWorkspaceVersion = 2;

// The saved workspace, or nothing when there is no file; InputError naming the file when it cannot be read.
std::optional<SavedWorkspace> loadWorkspace(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
void saveWorkspace(const std::filesystem::path& path, const SavedWorkspace& workspace); // atomic

} // namespace phong
