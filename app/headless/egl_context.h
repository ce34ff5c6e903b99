#pragma once
// A windowless OpenGL 3.3 core context through EGL: no X server, no environment variable.
// The display is Mesa's surfaceless platform, falling back to EGL_EXT_platform_device;
// eglGetDisplay(EGL_DEFAULT_DISPLAY) alone would try X and fail where DISPLAY is unset.
#include <memory>
#include <string>

namespace phong {

class EglContext {
public:
    // Makes the context current on this thread. RenderError saying why when no display or
    // context can be had (for tests: the reason they skip).
    EglContext();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    // "surfaceless, OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
    const std::string& description() const { return description_; }

private:
    struct State;
    std::unique_ptr<State> state_;
    std::string description_;
};

} // namespace phong
