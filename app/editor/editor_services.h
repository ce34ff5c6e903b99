#pragma once
// What the panels ask of the GPU side, which they cannot touch themselves (no GL in UI code).
// The window implements it; the UI tests implement it over a headless context.
#include "phong/core/material.h"

#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <imgui.h>
#include <string>
#include <string_view>

namespace phong {

class EditorServices {
public:
    virtual ~EditorServices() = default;
    // A small rendered sphere in `material`, for the preset and material lists; null while
    // unavailable. One per `key` (a preset's or a scene material's), rendered again only when the
    // material under that key changes.
    virtual ImTextureID thumbnail(std::string_view key, const Material& material) = 0;
    // The index of the model's part (MeshData::parts) seen at pixel (x, y) of the viewport, whose
    // framebuffer is width x height (origin bottom left); -1 where none is.
    virtual int pickPart(int x, int y, int width, int height) = 0;
    // The surface at pixel (x, y) of the viewport (as pickPart): the world-space point from the
    // depth buffer, the interpolated normal and the part, as the lighting pass sees them; `hit`
    // false where the pixel shows background. For the pixel inspector.
    struct SurfaceSample {
        bool hit = false;
        glm::vec3 position{0.0f};
        glm::vec3 normal{0.0f};
        int part = -1;
    };
    virtual SurfaceSample probeViewport(int x, int y, int width, int height) = 0;
    // The 8-bit pixel the last viewport frame drew at (x, y), before antialiasing; false when
    // there is none of that size yet.
    virtual bool drawnViewportPixel(int x, int y, int width, int height, std::uint8_t rgb[3]) = 0;
    // Renders the viewport alone (no panels) at width x height to a PNG. Returns an error message, or "".
    virtual std::string saveViewportScreenshot(const std::filesystem::path& path, int width, int height) = 0;
    // Reads the GLSL files again (developer option). Returns an error message, or "".
    virtual std::string reloadShaders() = 0;
};

} // namespace phong
