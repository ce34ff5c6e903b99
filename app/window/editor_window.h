#pragma once
// The editor in a real window: GLFW 3.3, OpenGL 3.3 core, Dear ImGui's GLFW and OpenGL3 backends.
#include <filesystem>
#include <optional>
#include <ostream>

namespace phong {

struct EditorWindowOptions {
    std::optional<std::filesystem::path> openFile;   // an OBJ, preset, session or .mtl to open at start
    std::optional<std::filesystem::path> screenshot; // write the whole window here once the first frames are drawn
    int quitAfterFrames = 0;                         // 0: run until closed
    int width = 1320, height = 820;                  // --window-size: the window's size in screen coordinates
    bool sizeGiven = false;                          // --window-size was given: it wins over the saved size
    bool restoreLastScene = true;
    std::optional<std::filesystem::path> shaderDir;
    // --frame-log: every drawn frame's time, written as CSV (t_s,ms) when the editor ends, for
    // benchmarks that drive the window (tests/bench/window_drag.sh).
    std::optional<std::filesystem::path> frameLog;
};

// Returns an exit code (headless/exit_codes.h); kNoContext when no window can be opened.
int runEditorWindow(const EditorWindowOptions& options, std::ostream& err);

} // namespace phong
