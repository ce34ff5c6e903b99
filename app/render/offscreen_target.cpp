#include "offscreen_target.h"

#include "image.h"
#include "render_error.h"

#include <algorithm>
#include <string>

namespace phong {
namespace {

void requireComplete(const char* what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError(std::string(what) + " framebuffer is incomplete (status 0x" + std::to_string(status) + ")");
}

} // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples), resolveFramebuffer_(gl::Framebuffer::create()),
      resolvedColour_(gl::Texture::create()) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range");
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);

    glBindTexture(GL_TEXTURE_2D, resolvedColour_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFramebuffer_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolvedColour_.id(), 0);

    depth_ = gl::Renderbuffer::create();
    if (samples_ > 0) {
        drawFramebuffer_ = gl::Framebuffer::create();
        colour_ = gl::Renderbuffer::create();
        glBindRenderbuffer(GL_RENDERBUFFER, colour_.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
        requireComplete("multisampled");
    } else {
        glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFramebuffer_.id());
    requireComplete("offscreen");
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 0 ? drawFramebuffer_.id() : resolveFramebuffer_.id());
    glViewport(0, 0, width_, height_);
}

void OffscreenTarget::resolve() const {
    if (samples_ == 0) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFramebuffer_.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void OffscreenTarget::read(Image& image) const {
    resolve();
    if (image.width != width_ || image.height != height_) image = Image(width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
    // GL's row 0 is the bottom of the view; images and PNG files start at the top.
    flipRows(image);
}

} // namespace phong
