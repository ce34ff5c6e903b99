#pragma once
// What the panels ask of the GPU side, which they cannot touch themselves (no GL in UI code).
// The window implements it; the UI tests implement it over a headless context.
#include "phong/core/material.h"

#include <filesystem>
#include <imgui.h>
#include <string>

namespace phong {

class EditorServices {
public:
    virtual ~EditorServices() = default;
    // A small rendered sphere in `material`, for the preset list; null while unavailable.
    // Rendered once per distinct material and kept.
    virtual ImTextureID thumbnail(const Material& material) = 0;
    // Renders the viewport alone (no panels) at width x height to a PNG. Returns an error message, or "".
    virtual std::string saveViewportScreenshot(const std::filesystem::path& path, int width, int height) = 0;
    // Reads the GLSL files again (developer option). Returns an error message, or "".
    virtual std::string reloadShaders() = 0;
};

} // namespace phong
