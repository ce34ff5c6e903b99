// The window's main loop: glue between GLFW, the ImGui backends, the editor UI and the renderer.
// It waits on events when nothing changes, so an idle editor uses no CPU.
#include "editor_window.h"

#include "editor_ui.h"
#include "exit_codes.h"
#include "file_actions.h"
#include "gl_error_log.h"
#include "gpu_services.h"
#include "image.h"
#include "interactive_resolution.h"
#include "frame_output.h"
#include "frame_settling.h"
#include "workspace_file.h"
#include "model_upload.h"
#include "render_error.h"
#include "scene_file.h"

#include "phong/core/atomic_file.h"
#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <imgui_internal.h>
#include <string>
#include <vector>

namespace phong {
namespace {

// Per-window state the GLFW callbacks reach through the window's user pointer.
struct WindowInbox {
    std::vector<std::filesystem::path> dropped;
    std::string lastGlfwError;
    MouseButtonQueue mouseButtons;          // each press and release reaches ImGui in its own frame
    GLFWmousebuttonfun imguiMouseButton = nullptr; // the backend's callback, still told of every event
};

void onMouseButton(GLFWwindow* window, int button, int action, int mods) {
    auto* inbox = static_cast<WindowInbox*>(glfwGetWindowUserPointer(window));
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    if (action == GLFW_PRESS || action == GLFW_RELEASE)
        inbox->mouseButtons.push(button, action == GLFW_PRESS, ImVec2(static_cast<float>(x), static_cast<float>(y)));
    if (inbox->imguiMouseButton) inbox->imguiMouseButton(window, button, action, mods);
}

void onGlfwError(int, const char* description) {
    // GLFW's error callback has no user pointer; the message goes to stderr as it happens.
    std::fprintf(stderr, "phong-editor: GLFW: %s\n", description);
}

void onDrop(GLFWwindow* window, int count, const char** paths) {
    auto* inbox = static_cast<WindowInbox*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) inbox->dropped.emplace_back(paths[i]);
}

GLFWwindow* createWindow(int width, int height, std::ostream& err) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    // The viewport is drawn single-sampled and refined by jittered frames at rest
    // (viewport_renderer.h), so the window's own framebuffer needs no samples (and works on X
    // servers without MSAA visuals).
    glfwWindowHint(GLFW_SAMPLES, 0);
    GLFWwindow* window = glfwCreateWindow(width, height, "Phong material editor", nullptr, nullptr);
    if (!window) err << "phong-editor: cannot create an OpenGL 3.3 core window\n";
    return window;
}

class Loop {
public:
    Loop(GLFWwindow* window, const EditorWindowOptions& options, std::ostream& err)
        : window_(window), options_(options), err_(err), renderer_(shaderSource()), viewport_(shaderSource()),
          thumbnails_(96, shaderSource()), services_(renderer_, viewport_, thumbnails_, shaderSource()), ui_(services_, AppPaths::fromEnvironment()) {
        services_.attach(ui_.context());
        glfwSetWindowUserPointer(window_, &inbox_);
        glfwSetDropCallback(window_, onDrop);
        inbox_.imguiMouseButton = glfwSetMouseButtonCallback(window_, onMouseButton);
        EditorContext& c = ui_.context();
        if (options_.restoreLastScene && restoreLastScene(c)) c.post(Message::Level::Info, "Restored the last scene");
        if (options_.openFile) openFile(c, *options_.openFile);
    }

    int run() {
        int framesToDraw = 3;
        int frame = 0;
        const auto began = std::chrono::steady_clock::now();
        if (options_.frameLog) frameLog_.reserve(1 << 20); // no allocation in the loop for a long run
        for (;;) {
            // The window's close button asks as Quit does: the editor ends when the UI says so.
            if (glfwWindowShouldClose(window_)) {
                glfwSetWindowShouldClose(window_, GLFW_FALSE);
                ui_.context().requestQuit();
                framesToDraw = std::max(framesToDraw, 3);
            }
            // Idle: block until input comes. After it, draw a few frames, then on while each frame
            // still differs from the one before (settling), and only then block again.
            // A still view is refined frame by frame (viewport_renderer.h) until it converges.
            const bool busy = framesToDraw > 0 || unsettled_ || ui_.animating() || inbox_.mouseButtons.pending() ||
                              viewport_.refining() || options_.quitAfterFrames > 0;
            // A frame drawn only to settle is not timed: its graph would change the next frame.
            const bool timed = framesToDraw > 0 || ui_.animating() || inbox_.mouseButtons.pending();
            if (busy) {
                glfwPollEvents();
            } else {
                glfwWaitEvents();
                framesToDraw = 3;
            }
            const auto start = std::chrono::steady_clock::now();
            if (!inbox_.dropped.empty()) {
                // An image dropped on a map row of the Material panel goes to that map: the
                // cursor is where the drop was (GLFW reports no motion during a drag from outside).
                double x = 0.0, y = 0.0;
                glfwGetCursorPos(window_, &x, &y);
                ui_.context().hoveredMapSlot = ui_.context().mapSlotAt(ImVec2(static_cast<float>(x), static_cast<float>(y)));
            }
            for (const auto& path : inbox_.dropped) openFile(ui_.context(), path);
            if (!inbox_.dropped.empty()) framesToDraw = 3;
            inbox_.dropped.clear();

            if (drawFrameReportingErrors()) break;
            ++frame;
            --framesToDraw;
            if (ui_.animating()) framesToDraw = std::max(framesToDraw, 1);
            if (options_.screenshot && frame == 3) writeScreenshot(*options_.screenshot);
            glfwSwapBuffers(window_);
            ui_.autosave();
            const auto end = std::chrono::steady_clock::now();
            const float ms = std::chrono::duration<float, std::milli>(end - start).count();
            if (timed) ui_.recordFrameTime(ms);
            resolution_.recordFrame(drawScale_, ms);
            if (options_.frameLog && frameLog_.size() < frameLog_.capacity())
                frameLog_.push_back({std::chrono::duration<float>(start - began).count(),
                                     std::chrono::duration<float, std::milli>(end - start).count()});
            if (options_.quitAfterFrames > 0 && frame >= options_.quitAfterFrames) break;
        }
        ui_.autosave();
        if (options_.frameLog) writeFrameLog(*options_.frameLog);
        return exit_code::kOk;
    }

    void writeFrameLog(const std::filesystem::path& path) {
        std::string csv = "t_s,ms\n";
        char line[64];
        for (const auto& [t, ms] : frameLog_) {
            std::snprintf(line, sizeof line, "%.4f,%.3f\n", t, ms);
            csv += line;
        }
        try {
            writeFileAtomically(path, csv);
        } catch (const InputError& e) {
            err_ << "phong-editor: " << e.what() << "\n";
        }
    }

    void restoreWorkspace(const WorkspaceState& state) {
        ui_.context().workspace = state;
    }
    void report(const std::string& warning) { ui_.context().post(Message::Level::Warning, warning); }
    void saveWorkspaceTo(const std::filesystem::path& path) {
        SavedWorkspace w{ui_.context().workspace, {}};
        glfwGetWindowPos(window_, &w.window.x, &w.window.y);
        glfwGetWindowSize(window_, &w.window.width, &w.window.height);
        w.window.placed = true;
        try {
            saveWorkspace(path, w);
        } catch (const InputError& e) {
            err_ << "phong-editor: " << printable(e.what()) << "\n";
        }
    }

private:
    std::string shownTitle_; // what the window's title bar says
    ShaderSource shaderSource() const {
        if (options_.shaderDir) return ShaderSource(*options_.shaderDir);
        return ShaderSource();
    }

    // drawFrame(), with whatever it throws shown in the message bar instead of ending the editor:
    // ImGui's half-built frame is closed and the scene is as the last command left it.
    bool drawFrameReportingErrors() {
        try {
            const bool quit = drawFrame();
            for (const std::string& error : glErrors_.take()) ui_.context().post(Message::Level::Error, "GL error: " + error);
            return quit;
        } catch (const std::exception& e) {
            ImGui::ErrorCheckEndFrameRecover(nullptr);
            if (ImGui::GetCurrentContext()->WithinFrameScope) ImGui::EndFrame();
            ui_.context().post(Message::Level::Error, std::string("unexpected error while drawing: ") + e.what());
            return false;
        }
    }

    // Returns true when the user asked to quit.
    bool drawFrame() {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        inbox_.mouseButtons.apply(ImGui::GetIO());
        ImGui::NewFrame();
        const FrameRequests requests = ui_.frame();
        ImGui::Render();
        // The scene file's name and its modified mark; set only when it changes.
        if (const std::string& title = windowTitle(ui_.context()); title != shownTitle_) {
            glfwSetWindowTitle(window_, title.c_str());
            shownTitle_ = title;
        }
        // A frame unlike the last may have more to show: draw until two in a row are the same.
        unsettled_ = settling_.unsettled(*ImGui::GetDrawData());

        EditorContext& c = ui_.context();
        try {
            upload_.sync(renderer_, c.meshes, c.document.scene().model);
        } catch (const InputError& e) {
            c.post(Message::Level::Error, e.what()); // the old mesh stays on screen
        }
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        if (width > 0 && height > 0) {
            // The viewport's rectangle in framebuffer pixels (origin bottom left): the scene is
            // drawn there, at its size and aspect, and nowhere under a panel.
            const ImGuiIO& io = ImGui::GetIO();
            const UiRect& r = c.viewportRect;
            const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
            const int x = static_cast<int>(r.x * sx), w = std::max(1, static_cast<int>(r.w * sx));
            const int h = std::max(1, static_cast<int>(r.h * sy)), y = std::max(0, height - static_cast<int>((r.y + r.h) * sy));
            clearWindow(width, height);
            drawScale_ = resolution_.scaleFor(ui_.interacting(), c.viewport.reduceWhileDragging);
            viewport_.setRefinement(c.viewport.refineAtRest);
            DrawOptions options = GpuServices::drawOptionsFor(c);
            options.interactive = ui_.interacting(); // a large model's simplified copy while dragging
            viewport_.draw(renderer_, c.document.scene(), options, RenderTarget{0, x, y, w, h, 0}, drawScale_,
                           GpuServices::compareFor(c));
            c.viewport.refinementSamples = viewport_.samplesAccumulated();
            c.viewport.refinementGoal = viewport_.samplesGoal();
            c.viewport.refiningRadiance = viewport_.convergingRadiance();
            // A reduced frame is followed by a full one, even if the drag ended unseen between frames.
            if (drawScale_ < 1.0f) unsettled_ = true;
            bindWindowFramebuffer(width, height);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        }
        return requests.quit;
    }

    void writeScreenshot(const std::filesystem::path& path) {
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        try {
            Image image;
            readWindowPixels(width, height, image);
            writePng(path, image);
            err_ << "phong-editor: wrote " << path.string() << "\n";
        } catch (const InputError& e) {
            err_ << "phong-editor: " << e.what() << "\n";
        }
    }

    GLFWwindow* window_;
    GlErrorLog glErrors_; // GL errors become messages in the window, not silence
    const EditorWindowOptions& options_;
    std::ostream& err_;
    WindowInbox inbox_;
    PhongRenderer renderer_;
    ViewportRenderer viewport_; // the window's viewport: the plain frame, refined at rest
    ThumbnailCache thumbnails_;
    GpuServices services_;
    EditorUi ui_;
    ModelUpload upload_{/*simplifyLargeModels=*/true};
    std::vector<std::pair<float, float>> frameLog_; // --frame-log: start (s) and duration (ms) of each frame
    FrameSettling settling_;
    bool unsettled_ = true;
    InteractiveResolution resolution_; // the viewport's scale while the user drags
    float drawScale_ = 1.0f;            // the scale the last frame's viewport was drawn at
};

// ImGui's context and backends for the window's lifetime, and the ini file under XDG_CONFIG_HOME.
class ImGuiSession {
public:
    explicit ImGuiSession(GLFWwindow* window) : iniPath_(AppPaths::fromEnvironment().imguiIni().string()) {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(iniPath_).parent_path(), ec);
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        // ImGui's own file functions would block on a FIFO and write through anything: its
        // settings go through the program's file rules instead (regular files only, capped,
        // written atomically), and a file that cannot be read is said and left alone.
        io.IniFilename = nullptr;
        try {
            if (std::filesystem::exists(std::filesystem::symlink_status(iniPath_, ec))) {
                const std::string ini = readInputFile(iniPath_, InputKind::UiSettings);
                ImGui::LoadIniSettingsFromMemory(ini.data(), ini.size());
            }
        } catch (const InputError& e) {
            iniProblem_ = std::string(e.what()) + " (ImGui's window places are not restored or kept)";
        }
        float scaleX = 1.0f, scaleY = 1.0f;
        glfwGetWindowContentScale(window, &scaleX, &scaleY);
        // High-DPI: the font is rasterized at the scaled size (sharp, unlike a scaled 13 px font)
        // and every style size grows with it.
        const float scale = std::max(1.0f, std::max(scaleX, scaleY));
        ImFontConfig font;
        font.SizePixels = 13.0f * scale;
        io.Fonts->AddFontDefault(&font);
        ImGui::StyleColorsDark();
        // Opaque panels: the dark style's are 94 %, so the scene showed through their text.
        ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 1.0f;
        ImGui::GetStyle().ScaleAllSizes(scale);
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
    }
    ~ImGuiSession() {
        saveSettings();
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }

    // Writes ImGui's settings at the end (they are window places: no file access while drawing).
    void saveSettings() {
        ImGuiIO& io = ImGui::GetIO();
        if (!iniProblem_.empty()) return; // a path that could not be read is not written over either
        try {
            std::size_t size = 0;
            const char* ini = ImGui::SaveIniSettingsToMemory(&size);
            writeFileAtomically(iniPath_, std::string_view(ini, size));
        } catch (const InputError&) {
            // Window places are a convenience: an unwritable file costs nothing else.
        }
        io.WantSaveIniSettings = false;
    }
    const std::string& problem() const { return iniProblem_; }

private:
    std::string iniPath_;
    std::string iniProblem_; // why the settings file could not be read, for the message bar
};

} // namespace

int runEditorWindow(const EditorWindowOptions& options, std::ostream& err) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland)) return exit_code::kNoContext;
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) return exit_code::kNoContext;
    // The workspace as it was left: the window's place and size, the panels. A file that cannot be
    // read is reported in the window, and the defaults stand.
    const AppPaths paths = AppPaths::fromEnvironment();
    std::optional<SavedWorkspace> saved;
    std::string workspaceProblem;
    try {
        saved = loadWorkspace(paths.workspace());
    } catch (const InputError& e) {
        workspaceProblem = std::string(e.what()) + " (the default layout is used)";
    }
    const int width = saved && !options.sizeGiven ? saved->window.width : options.width;
    const int height = saved && !options.sizeGiven ? saved->window.height : options.height;
    GLFWwindow* window = createWindow(width, height, err);
    if (!window) {
        glfwTerminate();
        return exit_code::kNoContext;
    }
    if (saved && saved->window.placed) glfwSetWindowPos(window, saved->window.x, saved->window.y);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    int result = exit_code::kOk;
    try {
        const ImGuiSession imgui(window);
        Loop loop(window, options, err);
        if (saved) loop.restoreWorkspace(saved->state);
        if (!workspaceProblem.empty()) loop.report(workspaceProblem);
        if (!imgui.problem().empty()) loop.report(imgui.problem());
        result = loop.run();
        loop.saveWorkspaceTo(paths.workspace());
    } catch (const RenderError& e) {
        err << "phong-editor: cannot render: " << printable(e.what()) << "\n";
        result = exit_code::kNoContext;
    } catch (const std::exception& e) {
        err << "phong-editor: internal error: " << printable(e.what()) << "\n";
        result = exit_code::kInternalError;
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return result;
}

} // namespace phong
