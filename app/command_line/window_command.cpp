// Without --headless: the editor window, opening the file named on the line; where no display
// (or no GL for it) is there, a still of the default scene instead.
#include "command_line.h"

#include "editor_window.h"
#include "exit_codes.h"

#include <cstdlib>
#include <iostream>

namespace phong {

void addWindowOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "The window";
    WindowArgs& w = c.window;
    app.add_option("file", w.file,
                   "A file to open: a scene or a session (.json), a model (.obj, .gltf, .glb), a material preset (.json), an .mtl")
        ->group(group);
    app.add_option("--window-size", w.windowSize, "Window: open at this size, WxH (default 1320x820)")->group(group);
    app.add_option("--screenshot", w.screenshot, "Window: write the whole window to this PNG once the first frames are drawn")->group(group);
    app.add_option("--frame-log", w.frameLog, "Window: write every frame's time to this CSV file (t_s,ms) when the editor ends")
        ->group(group);
    app.add_option("--quit-after-frames", w.quitAfterFrames, "Window: quit after this many frames")->group(group);
    app.add_flag("--fresh", w.fresh, "Window: start on the default scene instead of the last one")->group(group);
}

int runWindowOrStill(const CommandLine& c, const HeadlessCommon& common) {
    const WindowArgs& w = c.window;
    EditorWindowOptions window;
    if (!w.file.empty()) window.openFile = w.file;
    if (!w.screenshot.empty()) window.screenshot = w.screenshot;
    if (!w.frameLog.empty()) window.frameLog = w.frameLog;
    window.quitAfterFrames = w.quitAfterFrames;
    if (!w.windowSize.empty()) {
        const std::optional<ImageSize> windowSize = parseImageSize(w.windowSize);
        if (!windowSize) {
            std::cerr << "phong-editor: --window-size " << quote(w.windowSize) << ": expected WxH, each 1 to " << kMaxImageSide << "\n";
            return exit_code::kBadInput;
        }
        window.width = windowSize->width;
        window.height = windowSize->height;
        window.sizeGiven = true;
    }
    window.restoreLastScene = !w.fresh;
    if (!c.shaderDir.empty()) window.shaderDir = c.shaderDir;
    const int result = runEditorWindow(window, std::cerr);
    if (result != exit_code::kNoContext) return result;

    // No display (or no GL for it): say so plainly and still show the user something, in a folder
    // of the user's own (mkdtemp: 0700, a new name each time), so nobody can plant a link or a
    // file where the still is written, even in a shared temporary folder.
    std::string folder = (std::filesystem::temp_directory_path() / "phong-editor-XXXXXX").string();
    if (::mkdtemp(folder.data()) == nullptr) {
        std::cerr << "phong-editor: no display to open the window on (is DISPLAY set?), and no folder for a still in "
                  << std::filesystem::temp_directory_path().string() << "\n";
        return exit_code::kNoContext;
    }
    const std::filesystem::path still = std::filesystem::path(folder) / "default-scene.png";
    std::cerr << "phong-editor: no display to open the window on (is DISPLAY set?); rendering the default scene "
                 "headless instead\n";
    StillOptions o{common, std::nullopt, "sphere", {}, std::nullopt, still};
    const int stillResult = runStill(o, std::cout, std::cerr);
    return stillResult == exit_code::kOk ? exit_code::kNoContext : stillResult;
}

} // namespace phong
