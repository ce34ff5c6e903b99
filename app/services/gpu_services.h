#pragma once
// EditorServices over the window's GL context: thumbnails, viewport screenshots, shader reload.
// The GL work itself is in the renderer target; this only wires it to the panels.
#include "editor_context.h"
#include "editor_services.h"
#include "phong_renderer.h"
#include "fit_job.h"
#include "frame_output.h"
#include "image_texture.h"
#include "thumbnail_cache.h"
#include "viewport_renderer.h"

namespace phong {

class GpuServices final : public EditorServices {
public:
    GpuServices(PhongRenderer& renderer, ViewportRenderer& viewport, ThumbnailCache& thumbnails, ShaderSource source)
        : renderer_(renderer), viewport_(viewport), thumbnails_(thumbnails), source_(std::move(source)) {
        // A measured material's table is made once for the viewport and its thumbnail alike.
        thumbnails_.renderer().useMeasuredLibrary(renderer_.sharedMeasuredLibrary());
        thumbnails_.renderer().useEnvironmentLibrary(renderer_.sharedEnvironmentLibrary());
    }
    void attach(const EditorContext& context) { context_ = &context; }

    ImTextureID thumbnail(std::string_view key, const Material& material, ShadingModel shading, bool normalizeEnergy) override;
    int pickPart(int x, int y, int width, int height) override;
    SurfaceSample probeViewport(int x, int y, int width, int height) override;
    bool drawnViewportPixel(int x, int y, int width, int height, std::uint8_t rgb[3]) override;
    std::string startFit(const FitRequest& request) override;
    const FitStatus& fitStatus() override;
    ImTextureID imagePreview(const std::filesystem::path& path, int& width, int& height) override;
    ImTextureID panoramaPreview(const std::filesystem::path& path, int& width, int& height) override;
    MapImage mapImage(const std::string& path, bool colour) override;
    bool anyMapUnavailable(const Material& material) const override;
    TextureLibrary& textureLibrary() override { return renderer_.textures(); }
    std::shared_ptr<const EnvironmentLighting> environmentLighting(const Scene& scene) override { return renderer_.environmentLighting(scene); }
    MeasuredLibrary& measuredLibrary() override { return renderer_.measuredLibrary(); }
    std::vector<std::string> takeRenderProblems() override;
    std::vector<std::string> takeRenderNotes() override;
    void cancelFit() override { fitJob_.cancel(); }
    std::string saveViewportScreenshot(const std::filesystem::path& path, int width, int height) override;
    std::string reloadShaders() override;

    // What the viewport shows besides the scene: the markers, the wireframe, the selected part's
    // outline, a light solo.
    static DrawOptions drawOptionsFor(const EditorContext& context);
    // The A/B compare as the viewport draws it this frame (held: null when none is held).
    static ViewportCompare compareFor(const EditorContext& context);

private:
    PhongRenderer& renderer_;
    ViewportRenderer& viewport_;
    ThumbnailCache& thumbnails_;
    ShaderSource source_; // where F5 reads the viewport's programs from
    const EditorContext* context_ = nullptr;
    FitJob fitJob_;
    FitStatus fitStatus_;
    // The running fit's surfaces, scene and images, for the trust check when it finishes.
    struct FitCheck {
        std::vector<PhongRenderer::SurfacePixel> surfaces;
        Scene scene;
        Image reference, mask;
    };
    FitCheck fitCheck_;
    ImageTexture referenceTexture_, differenceTexture_, previewTexture_;
    std::filesystem::path previewPath_; // the file previewTexture_ shows (empty: none)
    bool previewOk_ = false;
    bool previewPanorama_ = false;      // previewTexture_ holds previewPath_ as a panorama's thumbnail
    int panoramaWidth_ = 0, panoramaHeight_ = 0; // that panorama's own size
};

} // namespace phong
