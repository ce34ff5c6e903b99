#include "viewport_renderer.h"

#include <algorithm>
#include <cmath>

namespace phong {
namespace {

const std::vector<std::string> kFxaaVertexFiles = {"fullscreen.vert"};
const std::vector<std::string> kFxaaFragmentFiles = {"fxaa.frag"};
const std::vector<std::string> kDifferenceFragmentFiles = {"difference.frag"};

void fullScreenTriangle(GLuint emptyVertexArray) {
    glBindVertexArray(emptyVertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

void copyColour(GLuint from, GLuint to, int width, int height, int toX, int toY) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(0, 0, width, height, toX, toY, toX + width, toY + height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

} // namespace

ViewportRenderer::FxaaProgram ViewportRenderer::buildFxaa(const ShaderSource& source, bool edgeMask) {
    const std::vector<std::string> defines = edgeMask ? std::vector<std::string>{"FXAA_EDGE_MASK"} : std::vector<std::string>{};
    FxaaProgram p;
    p.program = std::make_unique<ShaderProgram>(edgeMask ? "FXAA edge mask program" : "FXAA program",
                                                source.compose(defines, kFxaaVertexFiles),
                                                source.compose(defines, kFxaaFragmentFiles), kFxaaVertexFiles, kFxaaFragmentFiles);
    p.scene = p.program->uniform("uScene");
    p.destination = p.program->uniform("uDestination");
    return p;
}

ViewportRenderer::DifferenceProgram ViewportRenderer::buildDifference(const ShaderSource& source) {
    DifferenceProgram p;
    p.program = std::make_unique<ShaderProgram>("difference program", source.compose({}, kFxaaVertexFiles),
                                                source.compose({}, kDifferenceFragmentFiles), kFxaaVertexFiles,
                                                kDifferenceFragmentFiles);
    p.a = p.program->uniform("uA");
    p.b = p.program->uniform("uB");
    p.destination = p.program->uniform("uDestination");
    p.gain = p.program->uniform("uGain");
    return p;
}

ViewportRenderer::ViewportRenderer(const ShaderSource& source)
    : edgeMask_(buildFxaa(source, true)), fxaa_(buildFxaa(source, false)), difference_(buildDifference(source)),
      emptyVertexArray_(gl::VertexArray::create()) {}

void ViewportRenderer::reloadShaders(const ShaderSource& source) {
    FxaaProgram edgeMask = buildFxaa(source, true), fxaa = buildFxaa(source, false); // all, or none
    DifferenceProgram difference = buildDifference(source);
    edgeMask_ = std::move(edgeMask);
    fxaa_ = std::move(fxaa);
    difference_ = std::move(difference);
}

void ViewportRenderer::usePass(const FxaaProgram& p, int width, int height) const {
    p.program->use();
    glUniform1i(p.scene, 0);
    glUniform4f(p.destination, 0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height));
}

void ViewportRenderer::draw(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                            const RenderTarget& destination, float resolutionScale, const ViewportCompare& compare) {
    if (!compare.held) {
        drawScene(renderer, scene, options, destination, resolutionScale);
        return;
    }
    const int w = destination.width, h = destination.height;
    if (!heldImage_ || heldImage_->width() != w || heldImage_->height() != h) {
        heldImage_ = std::make_unique<OffscreenTarget>(w, h, 0);
        currentImage_ = std::make_unique<OffscreenTarget>(w, h, 0);
    }
    drawScene(renderer, *compare.held, options, heldImage_->renderTarget(), resolutionScale);
    drawScene(renderer, scene, options, currentImage_->renderTarget(), resolutionScale);
    compose(compare, destination);
}

void ViewportRenderer::compose(const ViewportCompare& compare, const RenderTarget& destination) {
    const int w = destination.width, h = destination.height;
    if (compare.difference) {
        glBindFramebuffer(GL_FRAMEBUFFER, destination.framebuffer);
        glViewport(destination.x, destination.y, w, h);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        difference_.program->use();
        glUniform1i(difference_.a, 0);
        glUniform1i(difference_.b, 1);
        glUniform4f(difference_.destination, static_cast<float>(destination.x), static_cast<float>(destination.y),
                    static_cast<float>(w), static_cast<float>(h));
        glUniform1f(difference_.gain, compare.gain);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, heldImage_->texture());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, currentImage_->texture());
        fullScreenTriangle(emptyVertexArray_.id());
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, 0);
        glUseProgram(0);
        glEnable(GL_DEPTH_TEST);
        return;
    }
    // A left of the split, B from it on, and the divider over the two columns that meet there.
    const int column = std::clamp(static_cast<int>(std::lround(compare.split * static_cast<float>(w))), 0, w);
    copyColour(currentImage_->resolvedFramebuffer(), destination.framebuffer, w, h, destination.x, destination.y);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, heldImage_->resolvedFramebuffer());
    glBlitFramebuffer(0, 0, column, h, destination.x, destination.y, destination.x + column, destination.y + h,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, destination.framebuffer);
    const int first = std::max(0, column - 1), last = std::min(column, w - 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(destination.x + first, destination.y, last - first + 1, h);
    glClearColor(kCompareDividerColour[0], kCompareDividerColour[1], kCompareDividerColour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

void ViewportRenderer::drawScene(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                                 const RenderTarget& destination, float resolutionScale) {
    const int w = destination.width, h = destination.height;
    if (resolutionScale < 1.0f) {
        const int rw = std::max(1, static_cast<int>(std::lround(static_cast<float>(w) * resolutionScale)));
        const int rh = std::max(1, static_cast<int>(std::lround(static_cast<float>(h) * resolutionScale)));
        if (!reduced_ || reduced_->width() != rw || reduced_->height() != rh)
            reduced_ = std::make_unique<OffscreenTarget>(rw, rh, 0);
        renderer.draw(scene, reduced_->renderTarget(), options);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, reduced_->resolvedFramebuffer());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, destination.framebuffer);
        glBlitFramebuffer(0, 0, rw, rh, destination.x, destination.y, destination.x + w, destination.y + h,
                          GL_COLOR_BUFFER_BIT, GL_LINEAR);
        glBindFramebuffer(GL_FRAMEBUFFER, destination.framebuffer);
        return;
    }
    if (!scene_ || scene_->width() != w || scene_->height() != h) {
        scene_ = std::make_unique<OffscreenTarget>(w, h, 0);
        output_ = std::make_unique<OffscreenTarget>(w, h, 0, /*stencil=*/true);
    }
    renderer.draw(scene, scene_->renderTarget(), options);

    // 1. Every pixel as drawn, and no edge marked yet.
    copyColour(scene_->resolvedFramebuffer(), output_->resolvedFramebuffer(), w, h, 0, 0);
    output_->bind();
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_STENCIL_TEST);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scene_->texture());

    // 2. Mark the edges: a cheap test of five texels, colour untouched.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    usePass(edgeMask_, w, h);
    fullScreenTriangle(emptyVertexArray_.id());

    // 3. Blend along the edges, only where marked: the stencil test rejects the other pixels
    //    before the shader runs (most of the image, so the pass costs what its edges do).
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    usePass(fxaa_, w, h);
    fullScreenTriangle(emptyVertexArray_.id());
    glDisable(GL_STENCIL_TEST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glEnable(GL_DEPTH_TEST);

    // 4. Onto the destination rectangle.
    copyColour(output_->resolvedFramebuffer(), destination.framebuffer, w, h, destination.x, destination.y);
    glBindFramebuffer(GL_FRAMEBUFFER, destination.framebuffer);
}

} // namespace phong
