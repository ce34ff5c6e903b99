#include "gl_info.h"

#include <epoxy/gl.h>

namespace phong {

std::string glContextDescription() {
    const auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}

void waitForGpu() { glFinish(); }

} // namespace phong
