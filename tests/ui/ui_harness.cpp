#include "ui_harness.h"

#include <cstdint>
#include <gtest/gtest.h>

namespace phong::test {

ImTextureID HeadlessServices::thumbnail(const Material& material) {
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(thumbnails.texture(material)));
}

std::string HeadlessServices::saveViewportScreenshot(const std::filesystem::path& path, int width, int height) {
    try {
        upload.sync(renderer, context->meshes, context->document.scene().model);
        Image image;
        renderToImage(renderer, context->document.scene(), width, height, 0, {}, image);
        writePng(path, image);
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

UiHarness::UiHarness(const TempDir& home) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // panels at their first-use places, every run alike
    io.DisplaySize = ImVec2(kWidth, kHeight);
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_Enter] = kEnter;
    io.KeyMap[ImGuiKey_Backspace] = kBackspace;
    io.KeyMap[ImGuiKey_A] = kA;
    io.KeyMap[ImGuiKey_Y] = kY;
    io.KeyMap[ImGuiKey_Z] = kZ;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // the atlas is built; nothing draws it here

    services_ = std::make_unique<HeadlessServices>();
    const AppPaths paths{home / "config", home / "data", home / "state"};
    ui_ = std::make_unique<EditorUi>(*services_, paths);
    services_->context = &ui_->context();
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
        ImGui::NewFrame();
        ui_->frame();
        ImGui::Render();
        ui_->autosave();
        ImGuiIO& io = ImGui::GetIO();
        io.MouseWheel = 0.0f;
    }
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

void UiHarness::click(const std::string& widget, bool ctrl) { clickAt(rect(widget).centre(), ctrl); }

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

Image UiHarness::viewport(int width, int height) {
    services_->upload.sync(services_->renderer, context().meshes, scene().model);
    Image image;
    renderToImage(services_->renderer, scene(), width, height, 0, {}, image);
    return image;
}

} // namespace phong::test
