#pragma once
// A single-sampled target of the size of a view, one colour texture with depth: the picking pass's
// integer part ids or the outline's mask. Reallocated only when the size changes.
#include "gl_handle.h"

namespace phong {

struct PassTarget {
    gl::Framebuffer framebuffer;
    gl::Texture colour;
    gl::Renderbuffer depth;
    int width = 0, height = 0;

    // GL_R32I (integer ids) or GL_R8 (a mask). RenderError when the framebuffer is incomplete.
    void ensure(int width, int height, GLenum internalFormat);
};

} // namespace phong
