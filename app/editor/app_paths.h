#pragma once
// Where the editor keeps its files, after the XDG base directory specification.
#include <filesystem>

namespace phong {

struct AppPaths {
    std::filesystem::path config; // imgui.ini: $XDG_CONFIG_HOME/phong-editor (~/.config/phong-editor)
    std::filesystem::path data;   // presets/: $XDG_DATA_HOME/phong-editor (~/.local/share/phong-editor)
    std::filesystem::path state;  // last-scene.json: $XDG_STATE_HOME/phong-editor (~/.local/state/phong-editor)

    std::filesystem::path imguiIni() const { return config / "imgui.ini"; }
    std::filesystem::path workspace() const { return config / "workspace.json"; }
    std::filesystem::path presets() const { return data / "presets"; }
    std::filesystem::path lightRigs() const { return data / "lights"; } // the user's phong-lights files
    std::filesystem::path lastScene() const { return state / "last-scene.json"; }
    std::filesystem::path recentFiles() const { return state / "recent.json"; } // the file browser's
    // F12's screenshots: $XDG_DATA_HOME/phong-editor/screenshots (~/.local/share/phong-editor/screenshots)
    std::filesystem::path screenshots() const { return data / "screenshots"; }

    // Read from the environment once, at start-up.
    static AppPaths fromEnvironment();
};

// `folder`/`stem`-0001`extension`, or the first number not taken: a new file that overwrites none.
std::filesystem::path firstFreeNumbered(const std::filesystem::path& folder, const std::string& stem,
                                        const std::string& extension);

} // namespace phong
