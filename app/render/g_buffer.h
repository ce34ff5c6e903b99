#pragma once
// The deferred path's G-buffer: eye-space normals (RGBA32F, exact) and depth (24-bit, the
// format offscreen targets use, so it can be blitted into them). Reallocated only on resize.
#include "gl_handle.h"

namespace phong {

class GBuffer {
public:
    // Makes sure the buffers have this size; allocates only when it changed.
    void ensureSize(int width, int height);
    void bind() const;
    GLuint framebuffer() const { return framebuffer_.id(); }
    GLuint normals() const { return normals_.id(); }
    GLuint depth() const { return depth_.id(); }

private:
    int width_ = 0, height_ = 0;
    gl::Framebuffer framebuffer_;
    gl::Texture normals_;
    gl::Texture depth_;
};

} // namespace phong
