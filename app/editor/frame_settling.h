#pragma once
// What keeps the window drawing until the UI has settled, and no input is lost under load.
//
// Dear ImGui 1.86 reads the mouse once a frame, so a press and a release between two frames (a
// busy machine) can reach it as nothing at all. MouseButtonQueue keeps the button events and hands
// ImGui one per frame, each with the cursor where it happened. And a frame that differs from the
// one before may have more to show (a closed popup, a panel showing new values): drawDataSignature
// tells the window to draw again until two frames in a row are the same, and only then to block.
#include <cstdint>
#include <deque>
#include <imgui.h>

namespace phong {

class MouseButtonQueue {
public:
    void push(int button, bool pressed, ImVec2 position);
    // Call after the platform backend's NewFrame: sets io.MouseDown (and io.MousePos for a queued
    // event) from the next event, or from the buttons' state once the queue is empty.
    void apply(ImGuiIO& io);
    bool pending() const { return !events_.empty(); }

private:
    struct Event {
        int button;
        bool pressed;
        ImVec2 position;
    };
    std::deque<Event> events_;
    bool down_[5] = {false, false, false, false, false};
};

// A hash of everything the frame draws (vertices, indices, clip rectangles, textures).
std::uint64_t drawDataSignature(const ImDrawData& data);

// Whether ImGui holds a window back this frame to measure it (a new popup, combo list or
// auto-sized dialog is hidden for its first frame): the next frame shows it, though this one
// looks just like the last.
bool anyWindowAppearing();

// The window's rule for drawing again: call after ImGui::Render(). True while a frame differs
// from the one before it, or a window is still appearing; the window blocks on events only once
// this says false.
class FrameSettling {
public:
    bool unsettled(const ImDrawData& data) {
        const std::uint64_t signature = drawDataSignature(data);
        const bool changed = signature != last_;
        last_ = signature;
        return changed || anyWindowAppearing();
    }

private:
    std::uint64_t last_ = 0;
};

} // namespace phong
