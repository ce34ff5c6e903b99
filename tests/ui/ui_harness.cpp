#include "ui_harness.h"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <imgui_internal.h>

namespace phong::test {

UiHarness::UiHarness(const TempDir& home) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // panels at their first-use places, every run alike
    io.DisplaySize = ImVec2(kWidth, kHeight);
    // As the GLFW backend says: it shows resize cursors, which ImGui needs to resize from edges.
    io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_Enter] = kEnter;
    io.KeyMap[ImGuiKey_Escape] = kEscape;
    io.KeyMap[ImGuiKey_Backspace] = kBackspace;
    io.KeyMap[ImGuiKey_A] = kA;
    io.KeyMap[ImGuiKey_Y] = kY;
    io.KeyMap[ImGuiKey_Z] = kZ;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // the atlas is built; nothing draws it here

    gpu_ = std::make_unique<OffscreenEditorGpu>();
    const AppPaths paths{home / "config", home / "data", home / "state"};
    ui_ = std::make_unique<EditorUi>(gpu_->services, paths);
    gpu_->services.attach(ui_->context());
    ui_->context().widgetRects = &rects_;
    frame(2);
}

UiHarness::~UiHarness() {
    ui_.reset();
    ImGui::DestroyContext();
}

WidgetRect UiHarness::rect(const std::string& name) const {
    const auto it = rects_.find(name);
    EXPECT_NE(it, rects_.end()) << "widget \"" << name << "\" was not drawn";
    return it == rects_.end() ? WidgetRect{} : it->second;
}

void UiHarness::frame(int count) {
    for (int i = 0; i < count; ++i) {
        rects_.clear(); // what this frame does not draw has no rectangle
        // As the window does before drawing the viewport: the scene's mesh is on the GPU.
        gpu_->upload.sync(gpu_->renderer, context().meshes, scene().model);
        ImGui::NewFrame();
        ui_->frame();
        ImGui::Render();
        ui_->autosave();
        ImGuiIO& io = ImGui::GetIO();
        io.MouseWheel = 0.0f;
    }
}

int UiHarness::frameUntilSettled(int limit) {
    for (int drawn = 1; drawn <= limit; ++drawn) {
        frame();
        if (!settling_.unsettled(*ImGui::GetDrawData())) return drawn;
    }
    return limit;
}

void UiHarness::moveTo(ImVec2 position) {
    ImGui::GetIO().MousePos = position;
    frame();
}

void UiHarness::press(int button) {
    ImGui::GetIO().MouseDown[button] = true;
    frame();
}

void UiHarness::release(int button) {
    ImGui::GetIO().MouseDown[button] = false;
    frame();
}

void UiHarness::clickAt(ImVec2 position, bool ctrl) {
    ImGuiIO& io = ImGui::GetIO();
    moveTo(position);
    io.KeyCtrl = ctrl;
    press();
    release();
    io.KeyCtrl = false;
    frame();
}

void UiHarness::scrollIntoView(const std::string& widget) {
    const WidgetRect whole = rect(widget);
    const ImVec2 centre = whole.centre();
    // The innermost scrolling window whose content holds the widget, when its view does not:
    // scroll it as a user would, until the widget is in the middle.
    ImGuiWindow* best = nullptr;
    for (ImGuiWindow* window : GImGui->Windows) {
        if (!window->WasActive || window->Hidden || window->ScrollMax.y <= 0.0f) continue;
        const ImRect view = window->InnerClipRect;
        const float contentTop = window->InnerRect.Min.y - window->Scroll.y;
        const float contentBottom = contentTop + window->ContentSize.y + window->WindowPadding.y * 2.0f;
        if (centre.x < view.Min.x || centre.x > view.Max.x || centre.y < contentTop || centre.y > contentBottom) continue;
        if (view.Contains(ImRect(whole.min, whole.max))) return; // wholly in view already
        if (!best || window->InnerClipRect.GetArea() < best->InnerClipRect.GetArea()) best = window;
    }
    if (!best) return;
    ImGui::SetScrollY(best, std::clamp(best->Scroll.y + centre.y - best->InnerClipRect.GetCenter().y, 0.0f, best->ScrollMax.y));
    frame(2);
}

void UiHarness::resize(ImVec2 size) {
    ImGui::GetIO().DisplaySize = size;
    frame(2);
}

void UiHarness::show(PanelId panel) {
    context().workspace.reveal(panel);
    frame(2); // the tab is selected in one frame and drawn in the next
}

void UiHarness::click(const std::string& widget, bool ctrl) {
    scrollIntoView(widget);
    clickAt(rect(widget).centre(), ctrl);
}

void UiHarness::clickFileMenu(const std::string& item) {
    clickAt(ImVec2(20.0f, 8.0f)); // File
    frame();
    click(item);
}

void UiHarness::rightClick(const std::string& widget) {
    scrollIntoView(widget);
    moveTo(rect(widget).centre());
    press(1);
    release(1);
    frame();
}

void UiHarness::doubleClick(const std::string& widget) {
    scrollIntoView(widget);
    const ImVec2 at = rect(widget).centre();
    moveTo(at);
    press();
    release();
    press(); // a few frames of 1/60 s later: well within io.MouseDoubleClickTime
    release();
    frame();
}

void UiHarness::drag(ImVec2 from, ImVec2 to, int steps) {
    moveTo(from);
    press();
    for (int i = 1; i <= steps; ++i) {
        const float t = static_cast<float>(i) / static_cast<float>(steps);
        moveTo(ImVec2(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t));
    }
    release();
    frame();
}

void UiHarness::dragAcross(const std::string& widget, float from, float to) {
    scrollIntoView(widget);
    const WidgetRect r = rect(widget);
    const float y = (r.min.y + r.max.y) * 0.5f;
    drag(ImVec2(r.min.x + (r.max.x - r.min.x) * from, y), ImVec2(r.min.x + (r.max.x - r.min.x) * to, y));
}

void UiHarness::key(int index, bool ctrl, bool shift) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    io.KeysDown[index] = true;
    frame();
    io.KeysDown[index] = false;
    io.KeyCtrl = io.KeyShift = false;
    frame();
}

void UiHarness::type(const std::string& text) {
    ImGui::GetIO().AddInputCharactersUTF8(text.c_str());
    frame();
}

void UiHarness::replaceText(const std::string& widget, const std::string& text) {
    click(widget);
    key(kA, true); // select all
    type(text);
    key(kEnter);
}

bool UiHarness::coveredByAPanel(ImVec2 point) const {
    for (const ImGuiWindow* window : GImGui->Windows) {
        if (!window->WasActive || window->Hidden) continue;
        if (window->Rect().Contains(point)) return true;
    }
    return false;
}

ImVec2 UiHarness::openViewportPoint(ImVec2 near) const {
    ImVec2 best(-1.0f, -1.0f);
    float bestDistance = 1e30f;
    for (float y = 5.0f; y < kHeight; y += 10.0f) {
        for (float x = 5.0f; x < kWidth; x += 10.0f) {
            const float d = (x - near.x) * (x - near.x) + (y - near.y) * (y - near.y);
            // A margin of 20 px: a drag from here must not start on a panel's edge.
            if (d >= bestDistance || coveredByAPanel(ImVec2(x, y)) || coveredByAPanel(ImVec2(x - 20, y - 20)) ||
                coveredByAPanel(ImVec2(x + 20, y + 20)))
                continue;
            best = ImVec2(x, y);
            bestDistance = d;
        }
    }
    EXPECT_GE(best.x, 0.0f) << "the panels cover the whole viewport";
    return best;
}

Image UiHarness::viewport(int width, int height) {
    gpu_->upload.sync(gpu_->renderer, context().meshes, scene().model);
    Image image;
    renderToImage(gpu_->renderer, scene(), width, height, 0, {}, image);
    return image;
}

Image UiHarness::drawViewportAsWindow() {
    gpu_->upload.sync(gpu_->renderer, context().meshes, scene().model);
    const UiRect& r = context().viewportRect;
    const OffscreenTarget target(static_cast<int>(r.w), static_cast<int>(r.h), 0);
    gpu_->viewport.draw(gpu_->renderer, scene(), GpuServices::drawOptionsFor(context()), target.renderTarget(), 1.0f,
                        GpuServices::compareFor(context()));
    Image image;
    target.read(image);
    return image;
}

void UiHarness::renderScene(int width, int height, int samples, const DrawOptions& options, Image& image) {
    gpu_->upload.sync(gpu_->renderer, context().meshes, scene().model);
    renderToImage(gpu_->renderer, scene(), width, height, samples, options, image);
}

} // namespace phong::test
