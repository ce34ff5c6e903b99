#pragma once
// Where a draw goes: a framebuffer, the rectangle of it to fill (in pixels, origin bottom left)
// and how many samples it has. The renderer decides its path from this alone, not from GL state.
#include "gl_handle.h"

namespace phong {

struct RenderTarget {
    GLuint framebuffer = 0;
    int x = 0, y = 0, width = 0, height = 0;
    int samples = 0;
};

} // namespace phong
