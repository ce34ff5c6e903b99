#pragma once
// What the panels ask of the GPU side, which they cannot touch themselves (no GL in UI code).
// The window implements it; the UI tests implement it over a headless context.
#include "phong/core/environment_lighting.h"
#include "phong/core/material.h"
#include "phong/core/material_fit.h"
#include "phong/core/measured_library.h"
#include "phong/core/scene.h"
#include "phong/core/texture_image.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <glm/vec2.hpp>
#include <optional>
#include <vector>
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
    // material under that key changes. Lit with `shading` and, with `normalizeEnergy`, the lobes
    // normalised: how a preset fitted to a measured material is meant to be seen.
    virtual ImTextureID thumbnail(std::string_view key, const Material& material, ShadingModel shading = ShadingModel::Phong,
                                  bool normalizeEnergy = false) = 0;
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
        std::optional<TexCoordSets> texcoords; // where the part's maps are drawn: both sets
        std::optional<glm::vec3> vertexColour; // where the model has vertex colours
    };
    // The images of the maps as the renderer reads them, for the inspector's reference.
    virtual TextureLibrary& textureLibrary() = 0;
    // The scene's environment as the renderer draws it, for the inspector (null without one).
    virtual std::shared_ptr<const EnvironmentLighting> environmentLighting(const Scene& scene) = 0;
    // The measured BRDFs as the renderer reads them (a table made once serves both).
    virtual MeasuredLibrary& measuredLibrary() = 0;
    virtual SurfaceSample probeViewport(int x, int y, int width, int height) = 0;
    // The 8-bit pixel the last viewport frame drew at (x, y), before antialiasing; false when
    // there is none of that size yet.
    virtual bool drawnViewportPixel(int x, int y, int width, int height, std::uint8_t rgb[3]) = 0;
    // Fitting the material `materialId` to a reference image (the Fit panel; material_fit.h): the
    // scene as it is now, drawn at the reference's size with the current camera, lights and
    // shading. startFit() reads the files and the surfaces and starts the fit in the background,
    // or returns why it cannot (an unreadable PNG, a mask of another size, no pixel of that
    // material); fitStatus() is polled once a frame.
    struct FitRequest {
        std::filesystem::path reference;
        std::filesystem::path mask; // empty: every covered pixel
        std::string materialId;
    };
    struct FitStatus {
        bool running = false;
        float progress = 0.0f;
        std::uint64_t finished = 0; // counts the fits that have finished: a new value has a new result
        FitResult result;
        double ms = 0.0;
        std::size_t pixels = 0;
        std::string materialId;
        std::string warning; // why the result may not be the reference's material (fitTrustWarning), or ""
        ImTextureID reference = nullptr, difference = nullptr; // shown in the panel; null until read
        int width = 0, height = 0;
    };
    virtual std::string startFit(const FitRequest& request) = 0;
    virtual const FitStatus& fitStatus() = 0;
    virtual void cancelFit() = 0;
    // Renders the viewport alone (no panels) at width x height to a PNG. Returns an error message, or "".
    virtual std::string saveViewportScreenshot(const std::filesystem::path& path, int width, int height) = 0;
    // Reads the GLSL files again (developer option). Returns an error message, or "".
    virtual std::string reloadShaders() = 0;
    // A preview of the PNG file at `path` for the file browser, read once per path (the last one
    // asked for is kept), or null when it cannot be read. `width` and `height` get its size.
    virtual ImTextureID imagePreview(const std::filesystem::path& path, int& width, int& height) = 0;
    // The same for a panorama (.hdr, .png, .jpg) as the environment browser shows it
    // (panorama_thumbnail.h): read and made once per path, the last one kept; `width` and
    // `height` get the panorama's own size.
    virtual ImTextureID panoramaPreview(const std::filesystem::path& path, int& width, int& height) = 0;
    // A texture map's image as the viewport draws it, once it has been drawn (null before, or when
    // it cannot be read: then `problem` says why, as the message bar did).
    struct MapImage {
        ImTextureID texture = nullptr;
        int width = 0, height = 0;
        std::string problem;
        bool normalMap = false; // the image holds a normal map (normal_maps.h): a map_Bump is drawn as norm
    };
    virtual MapImage mapImage(const std::string& path, bool colour) = 0;
    // Whether the viewport's draws found any map of `material` unusable (missing, unreadable, past
    // the texture memory cap): the materials list marks it. No allocation.
    virtual bool anyMapUnavailable(const Material& material) const = 0;
    // Problems the renderer found since the last call (a texture map that cannot be read, the
    // texture memory cap), each once: the UI posts them to the message bar every frame.
    virtual std::vector<std::string> takeRenderProblems() = 0;
    // What the renderer decided that is no problem (a map_Bump drawn as a normal map), each once:
    // posted as information.
    virtual std::vector<std::string> takeRenderNotes() = 0;
};

} // namespace phong
