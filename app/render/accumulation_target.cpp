#include "accumulation_target.h"

#include "render_error.h"

#include <string>

namespace phong {

AccumulationTarget::AccumulationTarget(int width, int height)
    : width_(width), height_(height), colour_(gl::Texture::create()), framebuffer_(gl::Framebuffer::create()) {
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glBindTexture(GL_TEXTURE_2D, colour_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_.id(), 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError("the viewport's accumulation framebuffer (RGBA32F) is incomplete (status 0x" +
                          std::to_string(status) + ")");
}

namespace {

void drawCopy(const AccumulationTarget::CopyProgram& copy, GLuint texture, float originX, float originY) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    copy.program->use();
    glUniform1i(copy.frame, 0);
    glUniform2f(copy.origin, originX, originY);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindVertexArray(copy.emptyVertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glEnable(GL_DEPTH_TEST);
}

} // namespace

void AccumulationTarget::add(const CopyProgram& copy, GLuint frame, int count) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
    glEnable(GL_BLEND);
    // mean_k = mean_(k-1) (1 - 1/k) + frame / k
    glBlendColor(0.0f, 0.0f, 0.0f, 1.0f / static_cast<float>(count));
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    drawCopy(copy, frame, 0.0f, 0.0f);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_BLEND);
}

void AccumulationTarget::show(const CopyProgram& copy, const RenderTarget& destination) const {
    glBindFramebuffer(GL_FRAMEBUFFER, destination.framebuffer);
    glViewport(destination.x, destination.y, destination.width, destination.height);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE); // the destination's alpha is not the mean's coverage
    drawCopy(copy, colour_.id(), static_cast<float>(destination.x), static_cast<float>(destination.y));
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

} // namespace phong
