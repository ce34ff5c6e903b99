#pragma once
// Drives the real editor panels with synthetic ImGui input (mouse position and buttons, keys,
// typed text) inside a headless EGL context: no X server, no window. The GPU services are the
// window's own (thumbnails, screenshots) over an offscreen renderer. Widget rectangles are those
// of the last frame drawn: a widget that frame did not draw has none.
#include "editor_ui.h"
#include "frame_settling.h"
#include "image.h"
#include "model_upload.h"
#include "offscreen_target.h"
#include "phong_renderer.h"
#include "frame_output.h"
#include "gpu_services.h"
#include "thumbnail_cache.h"
#include "render/gl_test.h"
#include "support/test_paths.h"

#include <memory>
#include <numbers>

namespace phong::test {

// The window's own GPU services (app/services) over an offscreen renderer: thumbnails and
// screenshots here are made by the same code as in the editor.
struct OffscreenEditorGpu {
    PhongRenderer renderer;
    ViewportRenderer viewport{ShaderSource()};
    ThumbnailCache thumbnails{48};
    ModelUpload upload;
    GpuServices services{renderer, viewport, thumbnails, ShaderSource()};
};

class UiHarness {
public:
    static constexpr float kWidth = 1320, kHeight = 820;
    // Key indices as GLFW numbers them, which is what the editor's ShortcutKeys expect.
    static constexpr int kEnter = 257, kEscape = 256, kBackspace = 259, kF = 'F', kA = 'A', kY = 'Y', kZ = 'Z', kF12 = 301;

    explicit UiHarness(const TempDir& home);
    ~UiHarness();

    EditorUi& ui() { return *ui_; }
    EditorContext& context() { return ui_->context(); }
    const Scene& scene() { return ui_->scene(); }
    const WidgetRects& rects() const { return rects_; }
    WidgetRect rect(const std::string& name) const; // fails the test when the widget was not drawn

    void frame(int count = 1);
    // Draws frames as the window does after input: on while FrameSettling says the next frame may
    // show more (at most `limit`). Returns how many were drawn.
    int frameUntilSettled(int limit = 20);
    void moveTo(ImVec2 position);
    void press(int button = 0);
    void release(int button = 0);
    // Scrolls the widget's window as a user would, when the widget is outside its view, then clicks it.
    void click(const std::string& widget, bool ctrl = false);
    void doubleClick(const std::string& widget); // two clicks within ImGui's double-click time
    void rightClick(const std::string& widget);  // what opens a context menu
    void scrollIntoView(const std::string& widget);
    // Brings a panel to the front of its column or strip (its tab selected), as a user's click on its tab would.
    void show(PanelId panel);
    // Resizes the display, as resizing the window would, and draws two frames.
    void resize(ImVec2 size);
    void clickAt(ImVec2 position, bool ctrl = false);
    // Opens the File menu (its title at the menu bar's left) and clicks `item` in it ("menu.file.new").
    void clickFileMenu(const std::string& item);
    // Presses at fraction `from` of the widget's width, moves to `to` in steps, releases.
    void dragAcross(const std::string& widget, float from, float to);
    void drag(ImVec2 from, ImVec2 to, int steps = 8);
    void key(int index, bool ctrl = false, bool shift = false);
    void type(const std::string& text);
    // Clicks a text field, selects what it holds and types `text` in its place.
    void replaceText(const std::string& widget, const std::string& text);

    // The point nearest `near` (the screen centre by default) that no panel covers, found from the
    // windows ImGui drew in the last frame: tests aim at the viewport wherever the panels are.
    ImVec2 openViewportPoint(ImVec2 near = ImVec2(kWidth * 0.5f, kHeight * 0.5f)) const;
    // Whether a panel covers `point`.
    bool coveredByAPanel(ImVec2 point) const;

    // The live viewport: the scene as the window draws it (markers off), at the given size.
    Image viewport(int width, int height);
    // The viewport exactly as the window draws it after this frame (its rectangle's size, the
    // window's draw options, the A/B compare), read back.
    Image drawViewportAsWindow();
    // The scene rendered directly, with these samples and options.
    void renderScene(int width, int height, int samples, const DrawOptions& options, Image& image);

private:
    std::unique_ptr<OffscreenEditorGpu> gpu_;
    std::unique_ptr<EditorUi> ui_;
    WidgetRects rects_;
    FrameSettling settling_;
};

// The fixture every UI test file starts from: an editor over a temporary home, in the shared EGL
// context (skipped where there is none).
class UiTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped()) return;
        harness = std::make_unique<UiHarness>(home);
    }
    void TearDown() override { harness.reset(); }
    UiHarness& h() { return *harness; }
    EditorContext& c() { return harness->context(); }
    // The new scene as the seed prints the equation: energy not normalised and the lights as
    // bright as that reading wants (starterScene's are pi times brighter, for normalised lobes).
    void startFromTheSeedsEquation() {
        Scene scene = h().scene();
        scene.normalizeEnergy = false;
        for (Light& light : scene.lights) {
            light.ld /= std::numbers::pi_v<float>;
            light.ls /= std::numbers::pi_v<float>;
        }
        c().document.reset(scene);
        h().frame();
    }

    TempDir home;
    std::unique_ptr<UiHarness> harness;
};

} // namespace phong::test
