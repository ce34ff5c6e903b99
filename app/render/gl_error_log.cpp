#include "gl_error_log.h"

#include "render_error.h"

#include <epoxy/gl.h>

namespace phong {

constexpr std::size_t kMaxKeptErrors = 32; // a broken draw in a loop must not grow memory forever

struct GlErrorLogCallback {
    static void GLAPIENTRY receive(GLenum source, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message,
                                   const void* user) {
        // A shader that does not compile is reported by ShaderProgram with its info log; Mesa
        // also sends the log here as an "error" from the compiler, which is not a GL error.
        if (type != GL_DEBUG_TYPE_ERROR || source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
        auto* log = static_cast<GlErrorLog*>(const_cast<void*>(user));
        log->add(length >= 0 ? std::string(message, static_cast<std::size_t>(length)) : std::string(message));
    }
};

GlErrorLog::GlErrorLog() {
    debugOutput_ = epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug");
    if (!debugOutput_) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    glDebugMessageCallback(&GlErrorLogCallback::receive, this);
}

GlErrorLog::~GlErrorLog() {
    if (!debugOutput_) return;
    glDebugMessageCallback(nullptr, nullptr);
    glDisable(GL_DEBUG_OUTPUT);
}

void GlErrorLog::add(std::string message) {
    if (errors_.size() < kMaxKeptErrors) errors_.push_back(std::move(message));
}

std::vector<std::string> GlErrorLog::take() {
    // glGetError also clears the flag KHR_debug leaves set, so the next frame starts clean.
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
        if (!debugOutput_) add("glGetError 0x" + std::to_string(error));
    std::vector<std::string> out;
    out.swap(errors_);
    return out;
}

void GlErrorLog::throwIfAny(const std::string& what) {
    const std::vector<std::string> errors = take();
    if (errors.empty()) return;
    std::string message = "GL error during " + what + ": " + errors.front();
    if (errors.size() > 1) message += " (and " + std::to_string(errors.size() - 1) + " more)";
    throw RenderError(message);
}

} // namespace phong
