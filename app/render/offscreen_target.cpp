#include "offscreen_target.h"

#include "image.h"
#include "render_error.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unistd.h>

namespace phong {
namespace {

void requireComplete(const char* what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError(std::string(what) + " framebuffer is incomplete (status 0x" + std::to_string(status) + ")");
}

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// Whether the GL could create a texture of this format and size (a proxy allocates nothing).
bool proxyFits(GLenum internalFormat, int width, int height, int samples) {
    GLint result = 0;
    if (samples > 0) {
        glTexImage2DMultisample(GL_PROXY_TEXTURE_2D_MULTISAMPLE, samples, internalFormat, width, height, GL_TRUE);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_WIDTH, &result);
    } else {
        const GLenum format = internalFormat == GL_DEPTH_COMPONENT24 ? GL_DEPTH_COMPONENT : GL_RGBA;
        const GLenum type = internalFormat == GL_RGBA32F ? GL_FLOAT : GL_UNSIGNED_BYTE;
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), width, height, 0, format, type, nullptr);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &result);
    }
    return result == width;
}

std::uint64_t physicalMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && pageSize > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) : 0;
}

} // namespace

std::string offscreenSamplesProblem(int samples) {
    if (samples < 0) return std::to_string(samples) + ": must be 0 (no MSAA) or more";
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples > maxSamples)
        return std::to_string(samples) + ": more than this GL's maximum of " + std::to_string(maxSamples) +
               " samples (GL_MAX_SAMPLES)";
    return {};
}

std::string offscreenSizeProblem(int width, int height, int samples) {
    GLint maxTexture = 0, maxRenderbuffer = 0, maxViewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
    const auto over = [&](int side, GLint maximum, const char* name) {
        return side > maximum ? sizeText(width, height) + ": larger than this GL's maximum of " + std::to_string(maximum) +
                                    " (" + name + ")"
                              : std::string();
    };
    for (const std::string& problem :
         {over(std::max(width, height), maxTexture, "GL_MAX_TEXTURE_SIZE"),
          over(std::max(width, height), maxRenderbuffer, "GL_MAX_RENDERBUFFER_SIZE"),
          over(width, maxViewport[0], "GL_MAX_VIEWPORT_DIMS"), over(height, maxViewport[1], "GL_MAX_VIEWPORT_DIMS")})
        if (!problem.empty()) return problem;
    // The G-buffer's normals are the largest texture; the colour target the multisampled one.
    if (!proxyFits(GL_RGBA32F, width, height, 0) || !proxyFits(GL_RGBA8, width, height, samples))
        return sizeText(width, height) + (samples > 0 ? " with " + std::to_string(samples) + " samples" : "") +
               ": larger than this GL can allocate (its proxy texture test fails)";
    // Colour and depth (per sample), the resolved colour, the G-buffer and the read-back image.
    const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
    const std::uint64_t bytes = pixels * (static_cast<std::uint64_t>(std::max(samples, 1)) * 8u + 4u + 16u + 4u + 3u);
    const std::uint64_t memory = physicalMemoryBytes();
    if (memory > 0 && bytes > memory / 2)
        return sizeText(width, height) + ": needs about " + std::to_string(bytes >> 20) + " MiB, more than half of this machine's " +
               std::to_string(memory >> 20) + " MiB";
    return {};
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples, bool stencil, ColourFormat colour)
    : width_(width), height_(height), samples_(samples), resolveFramebuffer_(gl::Framebuffer::create()),
      resolvedColour_(gl::Texture::create()) {
    if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
        throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range");
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);

    glBindTexture(GL_TEXTURE_2D, resolvedColour_.id());
    if (colour == ColourFormat::Rgba32F)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    else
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
        glRenderbufferStorage(GL_RENDERBUFFER, stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                  GL_RENDERBUFFER, depth_.id());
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

void OffscreenTarget::readPixel(int x, int y, std::uint8_t rgb[3]) const {
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
}

} // namespace phong
