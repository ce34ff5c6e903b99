#pragma once
// The GPU side every headless command shares: an EGL context, the renderer and an offscreen
// target of the requested size. Made in that order, destroyed in reverse.
#include "egl_context.h"
#include "gl_error_log.h"
#include "headless.h"
#include "model_upload.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "viewport_renderer.h"

#include "phong/core/json_place.h"
#include "phong/core/shadows.h"

#include <memory>

namespace phong {

class HeadlessGpu {
public:
    // RenderError when no context can be made or the renderer cannot start; InputError naming
    // the limit when the context cannot hold common.size with common.samples.
    explicit HeadlessGpu(const HeadlessCommon& common);

    // Draws `scene` (uploading its mesh when the model changed) and reads the image back.
    // InputError when the scene's model cannot be loaded; RenderError for any GL error.
    void render(const Scene& scene, Image& image);
    // Draws without reading back, for the benchmark.
    void draw(const Scene& scene);
    // Draws as the window's viewport does into the target: with `refine` off every call is the
    // interactive (plain) frame; on, the calls after the first with the same scene refine it
    // (viewport_renderer.h) until viewportRefining() says false.
    void drawAsViewport(const Scene& scene, bool refine = false);
    bool viewportRefining() const { return viewport_ && viewport_->refining(); }
    // The viewport's image at rest, converged (viewport_renderer.h): the plain frame and every
    // refining one into a single-sampled target of the size, then read back. With
    // `sampleEnvironment` the converged environment view; without, what the viewport converges
    // to anyway (the 16 jittered frames, or a measured material's sampled environment).
    void renderConverged(const Scene& scene, Image& image, bool sampleEnvironment);

    // The pixel inspector's JSON (inspection.h) for pixel column x, row y from the top, of
    // `image`, the last render() of `scene`: the surface there from the renderer's probe, the
    // terms from the CPU reference, and the image's own pixel.
    Json inspect(const Scene& scene, const Image& image, int x, int y);

    // Every covered pixel's surface (PhongRenderer::readSurfaces) at the target's size, the
    // scene's mesh uploaded first.
    std::vector<PhongRenderer::SurfacePixel> readSurfaces(const Scene& scene);

    PhongRenderer& renderer() { return renderer_; }
    DrawOptions& drawOptions() { return drawOptions_; }
    MeshCache& meshes() { return meshes_; }
    const EglContext& context() const { return context_; }

private:
    EglContext context_;
    GlErrorLog errors_;
    bool targetFits_; // checked before the renderer and the target allocate anything
    PhongRenderer renderer_;
    OffscreenTarget target_;
    std::unique_ptr<ViewportRenderer> viewport_; // made on first use: only --bench --viewport needs it
    std::unique_ptr<OffscreenTarget> singleSampled_; // renderConverged's, when target_ is multisampled
    ShaderSource shaderSource_;
    DrawOptions drawOptions_;
    MeshCache meshes_;
    ShadowRaysCache shadowRays_; // the inspector's reference shadows
    ModelUpload upload_;
};

} // namespace phong
