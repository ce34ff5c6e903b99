#include "g_buffer.h"

#include "render_error.h"

#include <string>

namespace phong {
namespace {

gl::Texture makeTexture(GLenum internalFormat, GLenum format, GLenum type, int width, int height) {
    gl::Texture t = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D, t.id());
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), width, height, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

} // namespace

void GBuffer::ensureSize(int width, int height, bool textured, bool bothTexCoordSets) {
    textured = textured || textured_; // once made, the map targets stay
    bothTexCoordSets = bothTexCoordSets || bothTexCoordSets_;
    if (width == width_ && height == height_ && framebuffer_ && textured == textured_ && bothTexCoordSets == bothTexCoordSets_)
        return;
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    normals_ = makeTexture(GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height);
    depth_ = makeTexture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
    framebuffer_ = gl::Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, normals_.id(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.id(), 0);
    if (textured) {
        for (int i = 0; i < 3; ++i) {
            maps_[i] = makeTexture(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, width, height);
            glFramebufferTexture2D(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT1 + i), GL_TEXTURE_2D, maps_[i].id(), 0);
        }
        maps_[3] = makeTexture(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, width, height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, kEmissionMapAttachment, GL_TEXTURE_2D, maps_[3].id(), 0);
        texcoords_ = bothTexCoordSets ? makeTexture(GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height)
                                      : makeTexture(GL_RG32F, GL_RG, GL_FLOAT, width, height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, kTexcoordAttachment, GL_TEXTURE_2D, texcoords_.id(), 0);
        vertexColours_ = makeTexture(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, width, height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, kVertexColourAttachment, GL_TEXTURE_2D, vertexColours_.id(), 0);
    }
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE) throw RenderError("G-buffer is incomplete (status " + std::to_string(status) + ")");
    width_ = width;
    height_ = height;
    textured_ = textured;
    bothTexCoordSets_ = bothTexCoordSets;
}

void GBuffer::bind(bool textured, bool withVertexColours) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    static constexpr GLenum kAll[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3,
                                      kTexcoordAttachment, kEmissionMapAttachment, kVertexColourAttachment};
    glDrawBuffers(textured && textured_ ? (withVertexColours ? 7 : 6) : 1, kAll);
    glViewport(0, 0, width_, height_);
}

} // namespace phong
