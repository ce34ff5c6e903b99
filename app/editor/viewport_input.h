#pragma once
// Mouse and keyboard over the viewport (where no panel wants the input): orbit, pan, zoom and
// frame the camera; move, rotate and scale the model; pick and drag light markers; click a part
// to select it and its material; drag the A/B compare's split line. Every change of the scene is
// a command merged over the drag, like a slider's.
#include "editor_context.h"

namespace phong {

class ViewportInput {
public:
    void update(EditorContext& c);
    bool dragging() const { return drag_ != Drag::None; }

    // The camera that shows the whole model, keeping the view direction.
    // The model framed in a view of this aspect (width / height), from three-quarters above.
    static Camera framed(const Scene& scene, const MeshData& mesh, float aspect);

private:
    enum class Drag { None, Orbit, Pan, MoveModel, RotateModel, MoveLight, AimSpot, Split, TurnEnvironment };
    void begin(EditorContext& c, int button);
    void drag(EditorContext& c, ImVec2 delta);
    void end(EditorContext& c);
    void wheel(EditorContext& c, float amount);
    void pick(EditorContext& c);

    Drag drag_ = Drag::None;
    std::string lightId_;
    float lightDepth_ = 0.0f; // eye-space depth the dragged light keeps (Alt+drag changes it)
    ImVec2 lightOffset_{0, 0}; // where the light is on screen relative to the mouse (Alt+drag holds it still)
    bool wheelOpen_ = false;  // consecutive wheel ticks merge into one step
    ImVec2 pressedAt_{0, 0};  // where the button went down
    bool moved_ = false;      // whether the press has moved past the click slop
};

} // namespace phong
