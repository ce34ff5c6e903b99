#pragma once
// The viewport's running mean of jittered frames (viewport_renderer.h): an RGBA32F image of the
// viewport's size that the k-th frame is blended into with weight 1/k, so after k frames it holds
// their mean, rounded to 8 bits once, when it is shown, and not at every step.
#include "gl_handle.h"
#include "render_target.h"
#include "shader_program.h"

namespace phong {

class AccumulationTarget {
public:
    // RenderError when this GL cannot render to a 32-bit float texture of this size.
    AccumulationTarget(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    GLuint framebuffer() const { return framebuffer_.id(); }
    GLuint texture() const { return colour_.id(); } // the mean, RGBA32F

    // shaders/accumulate.frag, its uniforms, and the empty vertex array its triangle is drawn with.
    struct CopyProgram {
        const ShaderProgram* program;
        GLint frame, origin;
        GLuint emptyVertexArray;
    };
    // Blends `frame` (a texture of this size) in as frame number `count` (1: it replaces what was
    // there). Leaves this target bound.
    void add(const CopyProgram& copy, GLuint frame, int count) const;
    // Writes the mean into `destination`'s rectangle (of this size). Leaves it bound.
    void show(const CopyProgram& copy, const RenderTarget& destination) const;

private:
    int width_, height_;
    gl::Texture colour_;
    gl::Framebuffer framebuffer_;
};

} // namespace phong
