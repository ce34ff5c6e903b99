#include "viewport_renderer.h"

#include "jitter_pattern.h"

#include "phong/core/display.h"

#include <algorithm>
#include <cmath>

namespace phong {
namespace {

const std::vector<std::string> kFullscreenVertexFiles = {"fullscreen.vert"};
const std::vector<std::string> kAccumulateFragmentFiles = {"accumulate.frag"};
const std::vector<std::string> kDifferenceFragmentFiles = {"difference.frag"};
const std::vector<std::string> kShowFragmentFiles = {"fragment_common.glsl", "display.glsl", "show_radiance.frag"};

// The mean is shown once it has this many samples: the first few are each a fraction of a pixel
// off centre (the first 3/8), and showing them would make edges jump as refinement begins.
constexpr int kSamplesBeforeShown = 4;

void fullScreenTriangle(GLuint emptyVertexArray) {
    glBindVertexArray(emptyVertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

void copyInto(GLuint from, int width, int height, const RenderTarget& to) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.framebuffer);
    glBlitFramebuffer(0, 0, width, height, to.x, to.y, to.x + to.width, to.y + to.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, to.framebuffer);
}

bool sized(const std::unique_ptr<OffscreenTarget>& t, int width, int height) {
    return t && t->width() == width && t->height() == height;
}

} // namespace

ViewportRenderer::AccumulateProgram ViewportRenderer::buildAccumulate(const ShaderSource& source) {
    AccumulateProgram p;
    p.program = std::make_unique<ShaderProgram>("viewport accumulation program", source.compose({}, kFullscreenVertexFiles),
                                                source.compose({}, kAccumulateFragmentFiles), kFullscreenVertexFiles,
                                                kAccumulateFragmentFiles);
    p.frame = p.program->uniform("uFrame");
    p.origin = p.program->uniform("uOrigin");
    return p;
}

ViewportRenderer::DifferenceProgram ViewportRenderer::buildDifference(const ShaderSource& source) {
    DifferenceProgram p;
    p.program = std::make_unique<ShaderProgram>("difference program", source.compose({}, kFullscreenVertexFiles),
                                                source.compose({}, kDifferenceFragmentFiles), kFullscreenVertexFiles,
                                                kDifferenceFragmentFiles);
    p.a = p.program->uniform("uA");
    p.b = p.program->uniform("uB");
    p.destination = p.program->uniform("uDestination");
    p.gain = p.program->uniform("uGain");
    return p;
}

ViewportRenderer::ShowProgram ViewportRenderer::buildShow(const ShaderSource& source, bool srgb) {
    ShowProgram p;
    const std::vector<std::string> defines = srgb ? std::vector<std::string>{"SRGB_OUTPUT"} : std::vector<std::string>{};
    p.program = std::make_unique<ShaderProgram>(std::string("converged view's display program (") + (srgb ? "srgb" : "linear") + ")",
                                                source.compose(defines, kFullscreenVertexFiles),
                                                source.compose(defines, kShowFragmentFiles), kFullscreenVertexFiles, kShowFragmentFiles);
    p.mean = p.program->uniform("uMean");
    p.origin = p.program->uniform("uOrigin");
    p.exposureScale = p.program->uniform("uExposureScale");
    p.toneMap = p.program->uniform("uToneMap");
    return p;
}

ViewportRenderer::ViewportRenderer(const ShaderSource& source)
    : accumulate_(buildAccumulate(source)), difference_(buildDifference(source)),
      show_{buildShow(source, false), buildShow(source, true)}, emptyVertexArray_(gl::VertexArray::create()) {}

void ViewportRenderer::reloadShaders(const ShaderSource& source) {
    AccumulateProgram accumulate = buildAccumulate(source); // all, or none
    DifferenceProgram difference = buildDifference(source);
    ShowProgram linear = buildShow(source, false), srgb = buildShow(source, true);
    accumulate_ = std::move(accumulate);
    difference_ = std::move(difference);
    show_[0] = std::move(linear);
    show_[1] = std::move(srgb);
    viewKnown_ = false;
}

bool ViewportRenderer::accumulatesRadiance(const Scene& scene, const DrawOptions& options, const ViewportCompare& compare) {
    if (!scene.environment.on() || compare.held) return false;
    // The normals and map views show no light: there is nothing to converge or to tone-map.
    if (scene.view != DebugView::Full && scene.view != DebugView::Ambient && scene.view != DebugView::Diffuse &&
        scene.view != DebugView::Specular)
        return false;
    if (options.sampleEnvironment) return true;
    for (const auto& [id, material] : scene.materials)
        if (!material.measured.empty()) return true;
    return false;
}

void ViewportRenderer::setRefinement(bool on) {
    if (on != refine_) viewKnown_ = false;
    refine_ = on;
}

bool ViewportRenderer::unchangedSinceLast(const PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                                          int width, int height, const ViewportCompare& compare) {
    const bool comparing = compare.held != nullptr;
    const bool same = viewKnown_ && lastWidth_ == width && lastHeight_ == height &&
                      lastContent_ == renderer.contentRevision() && lastOptions_ == options && lastScene_ == scene &&
                      lastComparing_ == comparing &&
                      (!comparing || (lastDifference_ == compare.difference && lastSplit_ == compare.split &&
                                      lastGain_ == compare.gain && lastHeld_ == *compare.held));
    if (same) return true;
    // Copied only when something changed; the copies reuse their storage, so an edit allocates
    // at most what the scene grew by.
    viewKnown_ = true;
    lastWidth_ = width, lastHeight_ = height;
    lastContent_ = renderer.contentRevision();
    lastOptions_ = options;
    lastScene_ = scene;
    lastComparing_ = comparing;
    if (comparing) {
        lastHeld_ = *compare.held;
        lastDifference_ = compare.difference, lastSplit_ = compare.split, lastGain_ = compare.gain;
    }
    return false;
}

void ViewportRenderer::allocate(int width, int height, bool comparing) {
    if (!sized(scene_, width, height)) {
        scene_ = std::make_unique<OffscreenTarget>(width, height, 0);
        sample_ = std::make_unique<OffscreenTarget>(width, height, 0);
        accumulation_ = std::make_unique<AccumulationTarget>(width, height);
        held_.reset(), composedPlain_.reset(), composedSample_.reset();
    }
    if (comparing && !sized(held_, width, height)) {
        held_ = std::make_unique<OffscreenTarget>(width, height, 0);
        composedPlain_ = std::make_unique<OffscreenTarget>(width, height, 0);
        composedSample_ = std::make_unique<OffscreenTarget>(width, height, 0);
    }
}

const OffscreenTarget& ViewportRenderer::drawView(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                                                  const ViewportCompare& compare, OffscreenTarget& current,
                                                  OffscreenTarget* composed) {
    if (!compare.held) {
        renderer.draw(scene, current.renderTarget(), options);
        return current;
    }
    renderer.draw(*compare.held, held_->renderTarget(), options);
    renderer.draw(scene, current.renderTarget(), options);
    compose(compare, *held_, current, composed->renderTarget());
    return *composed;
}

void ViewportRenderer::draw(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                            const RenderTarget& destination, float resolutionScale, const ViewportCompare& compare) {
    interactive_ = options.interactive;
    if (resolutionScale < 1.0f) {
        drawReduced(renderer, scene, options, destination, resolutionScale, compare);
        viewKnown_ = false; // the next full-scale frame is the plain one
        return;
    }
    const int w = destination.width, h = destination.height;
    const bool comparing = compare.held != nullptr;
    allocate(w, h, comparing);
    // A drag held still is still a drag: its frames stay plain (and simplified) until it ends.
    const bool still = unchangedSinceLast(renderer, scene, options, w, h, compare) && refine_ && !options.interactive;
    if (!still) {
        samples_ = 0;
        radiance_ = accumulatesRadiance(scene, options, compare);
        goal_ = radiance_ ? kConvergedFrames : kAccumulationSamples;
        // The plain frame reads the prefiltered chain: smooth while the view changes.
        DrawOptions plainOptions = options;
        plainOptions.sampleEnvironment = false;
        const OffscreenTarget& plain = drawView(renderer, scene, plainOptions, compare, *scene_, composedPlain_.get());
        copyInto(plain.resolvedFramebuffer(), w, h, destination);
        return;
    }
    if (radiance_) {
        refineRadiance(renderer, scene, options, destination);
        return;
    }
    if (samples_ < kAccumulationSamples) {
        DrawOptions jittered = options;
        jittered.jitter = accumulationJitter(samples_);
        const OffscreenTarget& frame = drawView(renderer, scene, jittered, compare, *sample_, composedSample_.get());
        ++samples_;
        accumulation_->add(copyProgram(), frame.texture(), samples_);
    }
    if (samples_ >= kSamplesBeforeShown)
        accumulation_->show(copyProgram(), destination);
    else
        copyInto((comparing ? *composedPlain_ : *scene_).resolvedFramebuffer(), w, h, destination);
}

void ViewportRenderer::refineRadiance(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                                      const RenderTarget& destination) {
    const int w = destination.width, h = destination.height;
    if (!sized(radianceSample_, w, h)) {
        radianceSample_ = std::make_unique<OffscreenTarget>(w, h, 0, false, ColourFormat::Rgba32F);
        shown_ = std::make_unique<OffscreenTarget>(w, h, 0);
    }
    if (samples_ < goal_) {
        DrawOptions sample = options;
        sample.jitter = accumulationJitter(samples_);
        sample.sampleFrame = samples_ + 1; // the plain frame's measured samples were frame 0's
        sample.linearRadiance = true;
        renderer.draw(scene, radianceSample_->renderTarget(), sample);
        ++samples_;
        accumulation_->add(copyProgram(), radianceSample_->texture(), samples_);
    }
    if (samples_ < kSamplesBeforeShown) {
        copyInto(scene_->resolvedFramebuffer(), w, h, destination);
        return;
    }
    // The mean through the display transform, over the plain frame's depth, then the overlays.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene_->resolvedFramebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, shown_->resolvedFramebuffer());
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    const ShowProgram& show = show_[scene.output == OutputEncoding::Srgb ? 1 : 0];
    glBindFramebuffer(GL_FRAMEBUFFER, shown_->resolvedFramebuffer());
    glViewport(0, 0, w, h);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    show.program->use();
    glUniform1i(show.mean, 0);
    glUniform2f(show.origin, 0.0f, 0.0f);
    glUniform1f(show.exposureScale, exposureScale(scene.exposure));
    glUniform1i(show.toneMap, static_cast<GLint>(scene.toneMap));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, accumulation_->texture());
    fullScreenTriangle(emptyVertexArray_.id());
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    renderer.drawOverlays(scene, shown_->renderTarget(), options);
    copyInto(shown_->resolvedFramebuffer(), w, h, destination);
}

void ViewportRenderer::drawReduced(PhongRenderer& renderer, const Scene& scene, const DrawOptions& options,
                                   const RenderTarget& destination, float resolutionScale, const ViewportCompare& compare) {
    const int w = destination.width, h = destination.height;
    const int rw = std::max(1, static_cast<int>(std::lround(static_cast<float>(w) * resolutionScale)));
    const int rh = std::max(1, static_cast<int>(std::lround(static_cast<float>(h) * resolutionScale)));
    if (!sized(reduced_, rw, rh)) reduced_ = std::make_unique<OffscreenTarget>(rw, rh, 0);
    if (compare.held && !sized(reducedHeld_, rw, rh)) reducedHeld_ = std::make_unique<OffscreenTarget>(rw, rh, 0);
    renderer.draw(scene, reduced_->renderTarget(), options);
    if (compare.held) {
        // A and B each reduced, then put together at the destination's full size.
        allocate(w, h, true);
        renderer.draw(*compare.held, reducedHeld_->renderTarget(), options);
        const RenderTarget heldFull = held_->renderTarget(), currentFull = composedSample_->renderTarget();
        for (const auto& [from, to] : {std::pair{reducedHeld_.get(), heldFull}, std::pair{reduced_.get(), currentFull}}) {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, from->resolvedFramebuffer());
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.framebuffer);
            glBlitFramebuffer(0, 0, rw, rh, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
        }
        compose(compare, *held_, *composedSample_, destination);
        return;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, reduced_->resolvedFramebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, destination.framebuffer);
    glBlitFramebuffer(0, 0, rw, rh, destination.x, destination.y, destination.x + w, destination.y + h,
                      GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, destination.framebuffer);
}

void ViewportRenderer::compose(const ViewportCompare& compare, const OffscreenTarget& a, const OffscreenTarget& b,
                               const RenderTarget& destination) {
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
        glBindTexture(GL_TEXTURE_2D, a.texture());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, b.texture());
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
    copyInto(b.resolvedFramebuffer(), w, h, destination);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a.resolvedFramebuffer());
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

} // namespace phong
