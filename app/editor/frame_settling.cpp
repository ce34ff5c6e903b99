#include "frame_settling.h"

#include <imgui_internal.h>

namespace phong {

void MouseButtonQueue::push(int button, bool pressed, ImVec2 position) {
    if (button < 0 || button >= 5) return;
    events_.push_back(Event{button, pressed, position});
}

void MouseButtonQueue::apply(ImGuiIO& io) {
    if (!events_.empty()) {
        const Event e = events_.front();
        events_.pop_front();
        down_[e.button] = e.pressed;
        io.MousePos = e.position;
    }
    for (int b = 0; b < 5; ++b) io.MouseDown[b] = down_[b];
}

namespace {

// FNV-1a, 64-bit: fast and good enough to tell two frames apart.
struct Hash {
    std::uint64_t value = 1469598103934665603ull;
    void add(const void* data, std::size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) value = (value ^ bytes[i]) * 1099511628211ull;
    }
    template <typename T>
    void add(const T& v) {
        add(&v, sizeof v);
    }
};

} // namespace

bool anyWindowAppearing() {
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    for (const ImGuiWindow* w : g.Windows)
        if (w->Active && (w->Appearing || w->HiddenFramesCanSkipItems > 0 || w->HiddenFramesCannotSkipItems > 0)) return true;
    return false;
}

std::uint64_t drawDataSignature(const ImDrawData& data) {
    Hash h;
    h.add(data.CmdListsCount);
    for (int i = 0; i < data.CmdListsCount; ++i) {
        const ImDrawList& list = *data.CmdLists[i];
        h.add(list.VtxBuffer.Data, static_cast<std::size_t>(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        h.add(list.IdxBuffer.Data, static_cast<std::size_t>(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            h.add(cmd.ClipRect);
            h.add(cmd.TextureId);
            h.add(cmd.ElemCount);
        }
    }
    return h.value;
}

} // namespace phong
