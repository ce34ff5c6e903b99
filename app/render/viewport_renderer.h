#pragma once
// How the window's viewport is drawn (and `--bench --viewport` measures).
//
// While anything changes (a drag, an edit, playback) each frame is the plain one: the scene
// single-sampled into an offscreen target of the viewport's size (so the renderer's deferred
// path lights each pixel once) and copied into the destination rectangle; it costs the scene and
// nothing else. Once a frame finds the view as the last one left it, the viewport refines it:
// each further frame draws the scene again with the camera shifted by a sub-pixel offset
// (jitter_pattern.h, 16 samples) and blends it into a running mean (accumulation_target.h),
// which is shown from the fourth sample on. After the sixteenth the image is a 4x4 supersampled
// one, and refining() says false: the window stops drawing until something happens. A frame
// that only redraws the panels shows the accumulated image again without drawing the scene.
//
// Under an environment the view can converge further (DrawOptions::sampleEnvironment, the View
// panel's "converge the environment"): at rest each further frame samples the environment
// (environment_sampling.h) instead of reading its prefiltered chain, writes radiance as it is into
// a float target, and the mean of kConvergedFrames such frames is shown through the display
// transform (show_radiance.frag), with the overlays drawn over it: the image converges to the
// environment's exact integral, the horizon clip and Blinn-Phong's lobe included. A scene with a
// measured material under an environment always converges this way: a measured BRDF has no
// lobe to prefilter, so its plain frame samples it a few times and the rest refines it.
//
// This replaced FXAA (an edge-detecting blur after every frame, about 10 ms of each at 1320x820
// on llvmpipe): the interactive frame pays nothing for antialiasing, and the image at rest has
// supersampled edges and thin highlights instead of a blur (docs/speed.md).
#include "accumulation_target.h"
#include "jitter_pattern.h"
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

// The converged environment view's frames: each kConvergedEnvironmentSets sample sets per pixel.
inline constexpr int kConvergedFrames = 256;

// The divider between A and B: 2 pixels wide at the split, as the headless split draws it.
inline constexpr float kCompareDividerColour[3] = {1.0f, 1.0f, 1.0f};

class ViewportRenderer {
public:
    // RenderError when the accumulation or difference program does not compile.
    explicit ViewportRenderer(const ShaderSource& source);

    // Draws `scene` at the destination's size into `destination` (single-sampled: the window's
    // framebuffer or an offscreen target's): the plain frame, or the next refinement step of an
    // unchanged view, as above. Targets are reallocated only when the size changes.
    //
    // With a `resolutionScale` under 1 (while the user drags: interactive_resolution.h) the scene
    // is drawn at that fraction of the size and stretched (bilinear) over the destination: the
    // lighting cost falls with the pixel count. The full-scale targets are left alone, so the next
    // full-scale draw is the plain full-size image, bit for bit.
    //
    // With `compare.held`, A is drawn the same way first (into a target of its own), then the
    // current scene, then the two are put together: A's columns left of the split, a divider, or
    // the difference view. Both are jittered alike, and the composed image is what accumulates.
    void draw(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options, const RenderTarget& destination,
              float resolutionScale = 1.0f, const ViewportCompare& compare = {});

    // True while the view is still and not yet converged: the next draw() of the same view adds a
    // sample. The window draws on while this holds and waits for events once it does not.
    bool refining() const { return refine_ && viewKnown_ && !interactive_ && samples_ < goal_; }
    // The jittered frames in the image shown (0: the plain frame), and how many the view takes.
    int samplesAccumulated() const { return samples_; }
    int samplesGoal() const { return goal_; }
    // Whether the view accumulates radiance (the converged environment view, as above).
    bool convergingRadiance() const { return radiance_; }
    // Off: every frame is the plain one (the View panel's switch; `--bench --viewport` measures the
    // interactive frame this way). Turning it on again starts over from the plain frame.
    void setRefinement(bool on);

    // The last plain frame of the current scene: what the pixel inspector reads (the reference
    // is evaluated at pixel centres, as the plain frame is drawn).
    const OffscreenTarget* sceneTarget() const { return scene_.get(); }
    // Reads the viewport's programs again (F5, with --shader-dir); on a compile error keeps the old ones.
    void reloadShaders(const ShaderSource& source);

private:
    struct AccumulateProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint frame = -1, origin = -1;
    };
    AccumulationTarget::CopyProgram copyProgram() const {
        return {accumulate_.program.get(), accumulate_.frame, accumulate_.origin, emptyVertexArray_.id()};
    }
    struct ShowProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint mean = -1, origin = -1, exposureScale = -1, toneMap = -1;
    };
    struct DifferenceProgram {
        std::unique_ptr<ShaderProgram> program;
        GLint a = -1, b = -1, destination = -1, gain = -1;
    };
    static AccumulateProgram buildAccumulate(const ShaderSource& source);
    static DifferenceProgram buildDifference(const ShaderSource& source);
    static ShowProgram buildShow(const ShaderSource& source, bool srgb);
    // Whether this view accumulates radiance: an environment, a view of the equation's terms, no
    // A/B compare, and the converged view asked for or a measured material drawn.
    static bool accumulatesRadiance(const Scene& scene, const DrawOptions& options, const ViewportCompare& compare);
    // The next radiance sample of a still view, and the mean shown (with the overlays) once it has enough.
    void refineRadiance(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options, const RenderTarget& destination);

    // Whether this draw sees the view the last full-scale one drew; remembers it for the next.
    bool unchangedSinceLast(const PhongRenderer& renderer, const Scene& scene, const DrawOptions& options, int width,
                            int height, const ViewportCompare& compare);
    void allocate(int width, int height, bool comparing);
    // The whole view (one scene, or A and B composed) with `jitter`: returns the target holding it.
    const OffscreenTarget& drawView(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                                    const ViewportCompare& compare, OffscreenTarget& current, OffscreenTarget* composed);
    void drawReduced(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                     const RenderTarget& destination, float resolutionScale, const ViewportCompare& compare);
    void compose(const ViewportCompare& compare, const OffscreenTarget& a, const OffscreenTarget& b,
                 const RenderTarget& destination);

    AccumulateProgram accumulate_;
    DifferenceProgram difference_;
    ShowProgram show_[2]; // by output: linear, sRGB
    // The viewport's size: the plain frame (B's, comparing), the jittered one, A's, the composed
    // plain and jittered frames (comparing only), and the running mean.
    std::unique_ptr<OffscreenTarget> scene_, sample_, held_, composedPlain_, composedSample_;
    std::unique_ptr<AccumulationTarget> accumulation_;
    // The converged view's radiance sample (RGBA32F) and the displayed mean with its overlays.
    std::unique_ptr<OffscreenTarget> radianceSample_, shown_;
    std::unique_ptr<OffscreenTarget> reduced_, reducedHeld_; // the reduced-resolution frames drawn during a drag
    gl::VertexArray emptyVertexArray_;

    // The view the last full-scale draw drew, to tell a still view from a changed one.
    bool refine_ = true;
    bool viewKnown_ = false;
    Scene lastScene_, lastHeld_;
    DrawOptions lastOptions_;
    bool lastComparing_ = false, lastDifference_ = false;
    float lastSplit_ = 0.0f, lastGain_ = 0.0f;
    int lastWidth_ = 0, lastHeight_ = 0;
    std::uint64_t lastContent_ = 0;
    int samples_ = 0; // jittered frames in the mean
    int goal_ = kAccumulationSamples; // and how many the view takes: kConvergedFrames for radiance
    bool radiance_ = false;           // the mean is of radiance (refineRadiance)
    bool interactive_ = false; // the last draw was a drag's (DrawOptions::interactive): nothing to refine yet
};

} // namespace phong
