#pragma once
// How the window's viewport is drawn (and `--bench --viewport` measures): the scene single-sampled
// into an offscreen target of the viewport's size, so the renderer's deferred path lights each
// pixel once, then FXAA (shaders/fxaa.frag) smooths its edges: one pass marks them in a stencil
// buffer, a second blends only there, and the result is copied into the destination rectangle. It replaced 4x MSAA with forward shading, which lit every sample of a
// triangle's edge pixels: 2 to 6 times the cost on llvmpipe (README, Speed).
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "shader_program.h"
#include "shader_source.h"

#include <memory>

namespace phong {

// The A/B compare (View panel): a held state A drawn beside the current one, lit and seen
// identically. With `difference`, a heat map of the two images' difference instead.
struct ViewportCompare {
    const Scene* held = nullptr; // A; null: no compare
    float split = 0.5f;          // A left of this fraction of the width, the current state right of it
    bool difference = false;
    float gain = 8.0f;           // the difference view's white is a difference of 1/gain
};

// The divider between A and B: 2 pixels wide at the split, as the headless split draws it.
inline constexpr float kCompareDividerColour[3] = {1.0f, 1.0f, 1.0f};

class ViewportRenderer {
public:
    // RenderError when the FXAA program does not compile.
    explicit ViewportRenderer(const ShaderSource& source);

    // Draws `scene` at the destination's size and writes it, antialiased, into `destination`
    // (which must be single-sampled: the window's framebuffer or an offscreen target's). The
    // offscreen target is reallocated only when the size changes.
    //
    // With a `resolutionScale` under 1 (while the user drags: interactive_resolution.h) the scene
    // is drawn at that fraction of the size, without FXAA, and stretched (bilinear) over the
    // destination: the lighting cost falls with the pixel count. The full-scale targets are left
    // alone, so the next full-scale draw is the full-quality image, bit for bit.
    //
    // With `compare.held`, A is drawn the same way first (into a target of its own), then the
    // current scene, then the two are put together: A's columns left of the split, a divider, or
    // the difference view.
    void draw(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options, const RenderTarget& destination,
              float resolutionScale = 1.0f, const ViewportCompare& compare = {});

    // The last frame before antialiasing (for tests: FXAA leaves pixels away from edges alone).
    const OffscreenTarget* sceneTarget() const { return scene_.get(); }
    // Reads the FXAA program again (F5, with --shader-dir); on a compile error keeps the old one.
    void reloadShaders(const ShaderSource& source);

private:
    struct FxaaProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint scene = -1, destination = -1;
    };
    struct DifferenceProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint a = -1, b = -1, destination = -1, gain = -1;
    };
    static FxaaProgram buildFxaa(const ShaderSource& source, bool edgeMask);
    static DifferenceProgram buildDifference(const ShaderSource& source);
    void usePass(const FxaaProgram& p, int width, int height) const;
    // One scene through the path described above, into `destination`.
    void drawScene(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options, const RenderTarget& destination,
                   float resolutionScale);
    void compose(const ViewportCompare& compare, const RenderTarget& destination);

    FxaaProgram edgeMask_, fxaa_;
    DifferenceProgram difference_;
    std::unique_ptr<OffscreenTarget> scene_;  // single-sampled, the viewport's size: what the renderer draws
    std::unique_ptr<OffscreenTarget> output_; // the same size, with stencil: the antialiased image
    std::unique_ptr<OffscreenTarget> reduced_; // the reduced-resolution frame drawn during a drag
    std::unique_ptr<OffscreenTarget> heldImage_, currentImage_; // the compare's A and B, the viewport's size
    gl::VertexArray emptyVertexArray_;
};

} // namespace phong
