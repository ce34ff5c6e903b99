#include "egl_context.h"

#include "render_error.h"

#include "gl_info.h"

#include <epoxy/egl.h> // epoxy's EGL header, matching the renderer's <epoxy/gl.h> on the Khronos types
#include <string>
#include <vector>

namespace phong {

struct EglContext::State {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    // What was current before, put back on destruction: a replay run inside a test or another
    // context must not leave its caller without one.
    EGLDisplay previousDisplay = EGL_NO_DISPLAY;
    EGLContext previousContext = EGL_NO_CONTEXT;
    EGLSurface previousDraw = EGL_NO_SURFACE;
    EGLSurface previousRead = EGL_NO_SURFACE;
};

namespace {

bool hasExtension(const char* list, const std::string& name) {
    if (!list) return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(" " + name + " ") != std::string::npos;
}

// Tries the surfaceless platform, then each EGL device. Returns the initialized display.
// Uses the EXT entry point of EGL_EXT_platform_base: it needs no EGL 1.5 display to be found.
EGLDisplay openDisplay(std::string& platform, std::string& why) {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_EXT_platform_base")) {
        why += "no EGL_EXT_platform_base; ";
        return EGL_NO_DISPLAY;
    }
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
            platform = "surfaceless";
            return d;
        }
        why += "the surfaceless platform did not initialize; ";
    } else {
        why += "no EGL_MESA_platform_surfaceless; ";
    }
    if (hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        EGLint count = 0;
        if (eglQueryDevicesEXT(0, nullptr, &count) && count > 0) {
            std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
            eglQueryDevicesEXT(count, devices.data(), &count);
            for (EGLDeviceEXT device : devices) {
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
                if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
                    platform = "device";
                    return d;
                }
            }
        }
        why += "no EGL device initialized; ";
    } else {
        why += "no EGL_EXT_platform_device; ";
    }
    return EGL_NO_DISPLAY;
}

} // namespace

EglContext::EglContext() : state_(std::make_unique<State>()) {
    state_->previousDisplay = eglGetCurrentDisplay();
    state_->previousContext = eglGetCurrentContext();
    state_->previousDraw = eglGetCurrentSurface(EGL_DRAW);
    state_->previousRead = eglGetCurrentSurface(EGL_READ);
    std::string platform, why;
    state_->display = openDisplay(platform, why);
    if (state_->display == EGL_NO_DISPLAY) throw RenderError("no EGL display: " + why.substr(0, why.size() - 2));

    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(state_->display);
        throw RenderError("EGL cannot bind the desktop OpenGL API");
    }
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                       EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(state_->display, configAttributes, &config, 1, &configs) || configs < 1) config = nullptr;
    if (!config && !hasExtension(eglQueryString(state_->display, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
        eglTerminate(state_->display);
        throw RenderError("no EGL config for desktop OpenGL");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    state_->context = eglCreateContext(state_->display, config, EGL_NO_CONTEXT, contextAttributes);
    if (state_->context == EGL_NO_CONTEXT) {
        eglTerminate(state_->display);
        throw RenderError("EGL cannot create an OpenGL 3.3 core context (error 0x" +
                          std::to_string(eglGetError()) + ")");
    }
    if (!eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context)) {
        eglDestroyContext(state_->display, state_->context);
        eglTerminate(state_->display);
        throw RenderError("EGL cannot make the context current without a surface");
    }
    description_ = platform + ", " + glContextDescription();
}

EglContext::~EglContext() {
    eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(state_->display, state_->context);
    if (state_->previousContext != EGL_NO_CONTEXT) {
        eglMakeCurrent(state_->previousDisplay, state_->previousDraw, state_->previousRead, state_->previousContext);
    } else {
        eglTerminate(state_->display); // the display is shared per platform: only the last user ends it
    }
}

} // namespace phong
