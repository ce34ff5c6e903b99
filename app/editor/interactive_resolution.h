#pragma once
// While the user drags (a slider, the camera, a light, the model), the viewport may draw at a
// reduced resolution so the window keeps 30 frames a second on a heavy model or a slow
// rasterizer; the frame after the drag is full quality again (viewport_renderer.h). The decision
// is by measurement: only when the last full-resolution frame missed the budget.
namespace phong {

class InteractiveResolution {
public:
    static constexpr float kFrameBudgetMs = 1000.0f / 30.0f;
    // Half the width and height: a quarter of the pixels to light.
    static constexpr float kReducedScale = 0.5f;

    // The viewport's scale for this frame. `allowed` is the user's choice (View panel).
    float scaleFor(bool interacting, bool allowed) const {
        return interacting && allowed && lastFullFrameMs_ > kFrameBudgetMs ? kReducedScale : 1.0f;
    }
    // After each frame: how long it took, drawn at `scale`. Only full frames say what a full
    // frame costs (reduced ones would make the next drag flip back to full).
    void recordFrame(float scale, float milliseconds) {
        if (scale >= 1.0f) lastFullFrameMs_ = milliseconds;
    }

private:
    float lastFullFrameMs_ = 0.0f;
};

} // namespace phong
