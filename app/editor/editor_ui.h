#pragma once
// The editor's user interface for one frame: the menu bar, the panels, the shortcuts and the
// viewport's mouse handling, all over an EditorContext. Knows nothing of GL or GLFW: the window
// (or a UI test) runs ImGui's frame around it and draws the scene behind.
#include "editor_context.h"
#include "viewport_input.h"

#include <optional>

namespace phong {

struct FrameRequests {
    bool quit = false;
};

class EditorUi {
public:
    EditorUi(EditorServices& services, AppPaths paths);

    // Call between ImGui::NewFrame() and ImGui::Render().
    FrameRequests frame();
    // The time the last frame took, for the View panel's graph.
    void recordFrameTime(float milliseconds);

    EditorContext& context() { return context_; }
    const Scene& scene() const { return context_.document.scene(); }
    // Something is moving (a playing session, a fit's progress): the window should keep drawing instead of waiting.
    bool animating() const { return context_.playback.playing || context_.fit.running || context_.loading.active(); }
    // A drag is in progress (a widget held, or the viewport's camera, model or light): the window
    // may draw the viewport at a reduced resolution meanwhile.
    bool interacting() const;

    // Keeps the last scene on disk when it has changed and no drag is in progress.
    void autosave();

private:
    void menuBar();
    void shortcuts();
    void frameModel();

    void applyUiScale();

    EditorContext context_;
    ViewportInput viewport_;
    std::uint64_t savedRevision_ = 0;
    // The style as the window set it up (at the monitor's scale), and the UI scale applied on top.
    std::optional<ImGuiStyle> baseStyle_;
    float styledScale_ = 1.0f;
};

} // namespace phong
