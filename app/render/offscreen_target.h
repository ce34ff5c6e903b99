#pragma once
// A framebuffer to draw into without a window: the headless mode, screenshots, thumbnails.
// With samples > 0 it draws multisampled and resolves into a plain texture.
#include "gl_handle.h"
#include "render_target.h"

#include <string>

namespace phong {

struct Image;

// Why the current context cannot make an offscreen target: "1000: more than this GL's maximum
// of 4 samples (GL_MAX_SAMPLES)", "20000x20: larger than this GL's maximum of 16384
// (GL_MAX_TEXTURE_SIZE)", or an empty string when it can. The size check covers the deferred
// path's G-buffer too and asks the GL's limits, proxy textures and the machine's memory; nothing
// is allocated, so a size that cannot work is refused at once. Check the samples first.
std::string offscreenSamplesProblem(int samples);
std::string offscreenSizeProblem(int width, int height, int samples);

// What a target's colour holds: display values, or radiance as it is (the converged view's
// samples, single-sampled targets only).
enum class ColourFormat { Rgba8, Rgba32F };

class OffscreenTarget {
public:
    // RenderError when the framebuffer is incomplete (or `samples` is more than the GL allows).
    // With `stencil`, the depth buffer has 8 stencil bits too (single-sampled targets only).
    OffscreenTarget(int width, int height, int samples = 0, bool stencil = false, ColourFormat colour = ColourFormat::Rgba8);

    int width() const { return width_; }
    int height() const { return height_; }
    // Binds the framebuffer to draw into and sets the viewport.
    void bind() const;
    // The whole target, to draw into.
    RenderTarget renderTarget() const {
        return RenderTarget{samples_ > 0 ? drawFramebuffer_.id() : resolveFramebuffer_.id(), 0, 0, width_, height_, samples_};
    }
    // Resolves (when multisampled) and reads the pixels into `image`, row 0 at the top.
    // `image` is resized only when its size differs.
    void read(Image& image) const;
    // One pixel, (x, y) from the bottom left as GL counts: the pixel inspector's drawn value.
    void readPixel(int x, int y, std::uint8_t rgb[3]) const;
    // The resolved colour texture, for showing the target in the UI. Call resolve() first.
    GLuint texture() const { return resolvedColour_.id(); }
    GLuint resolvedFramebuffer() const { return resolveFramebuffer_.id(); }
    void resolve() const;

private:
    int width_, height_, samples_;
    gl::Framebuffer drawFramebuffer_;
    gl::Renderbuffer colour_; // multisampled colour, only when samples_ > 0
    gl::Renderbuffer depth_;
    gl::Framebuffer resolveFramebuffer_;
    gl::Texture resolvedColour_;
};

} // namespace phong
