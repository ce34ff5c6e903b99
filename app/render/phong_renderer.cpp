#include "phong_renderer.h"

#include "render_error.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <string>
#include <vector>

namespace phong {

PhongRenderer::RequireGl33::RequireGl33() {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33)
        throw RenderError("OpenGL 3.3 is needed; this context has " + std::to_string(major) + "." + std::to_string(minor));
}

// Programs are compiled when first drawn with, not here: a command compiles only the programs
// it draws with (--render: the G-buffer and one lighting program; markers, picking and outlines
// only in the window).
PhongRenderer::PhongRenderer(ShaderSource source)
    : source_(std::move(source)), gbufferPass_(source_), lighting_(source_), pick_(source_), overlays_(source_),
      shadows_(source_), background_(source_) {}


void PhongRenderer::reloadShaders() {
    // The lighting programs first: they are the ones a shader edit most often breaks, and a
    // failure there leaves every pass as it was.
    lighting_.reload();
    gbufferPass_.reload();
    pick_.reload();
    overlays_.reload();
    shadows_.reload();
    background_.reload();
    ++contentRevision_;
}

void PhongRenderer::setSimplifiedMesh(const SimplifiedMesh& simplified) {
    model_.setSimplified(simplified);
    ++contentRevision_;
}

void PhongRenderer::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    model_.setMesh(mesh, normalization);
    ++contentRevision_;
    blendedOrder_.clear();
    blendedOrder_.reserve(model_.parts().size());
}

void PhongRenderer::draw(const Scene& scene, const RenderTarget& target, const DrawOptions& options) {
    ++draws_;
    // The deferred path needs a single-sampled target to blit its depth into;
    // per-vertex shading has nothing per pixel to defer; the texture coordinates' and the maps'
    // views show what no G-buffer keeps (bump, norm, map_d).
    lastDrawDeferred_ = target.samples == 0 && scene.shading != ShadingModel::Gouraud && !options.forward &&
                        !viewReadsTexcoords(scene.view);

    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(target.x, target.y, target.width, target.height);
    glEnable(GL_SCISSOR_TEST); // the clear stays inside the rectangle
    glScissor(target.x, target.y, target.width, target.height);
    // Accumulating radiance, the background colour is kept apart (alpha 0; show_radiance.frag).
    const glm::vec3 background = options.linearRadiance ? scene.background : encodeOutput(scene.output, scene.background);
    glClearColor(background.r, background.g, background.b, options.linearRadiance ? 0.0f : 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // The deferred path's blit gives the target the scene's depth where the model can be; a clear
    // (cheap: llvmpipe clears whole tiles) gives the rest the background's.
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    if (!model_) return;

    RenderFrame f = frameFor(scene, target);
    f.jitter(options.jitter);
    f.covered = f.coverageOf(model_.bounds());
    f.soloLight = options.soloLight >= 0 && static_cast<std::size_t>(options.soloLight) < scene.lights.size() &&
                          scene.lights[static_cast<std::size_t>(options.soloLight)].enabled
                      ? options.soloLight
                      : -1;
    f.environmentSets = !options.sampleEnvironment ? 0 : options.environmentSets > 0 ? options.environmentSets : kConvergedEnvironmentSets;
    f.sampleFrame = options.sampleFrame;
    f.linearRadiance = options.linearRadiance;
    uniforms_.uploadLights(scene, f);
    measured_.update(scene);
    f.measured = measured_.any();
    if (f.measured) measured_.bind();
    environment_.update(scene); // reads and prefilters only when the environment's file changes
    f.environment = environment_.ready() && scene.environment.on();
    if (f.environment) environment_.bind();
    uniforms_.uploadMaterials(scene, model_, &measured_);
    // The shadow maps of the lights that cast shadows (those that changed), then back to the target.
    shadows_.update(scene, f, model_);
    if (f.shadowedLights > 0) {
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        glViewport(target.x, target.y, target.width, target.height);
        shadows_.bind();
    }
    // Behind the model, where the scene asks for more than the clear's colour: the environment,
    // the shadow catcher's ground (after the maps: it reads them).
    background_.draw(scene, f, model_);
    // While the user drags, a large model's camera passes draw its simplified copy (the shadow
    // maps above keep the full mesh: the still frame after the drag reuses them).
    const ScopedSimplified simplified(model_, options.interactive);
    // The texture coordinates' and the maps' views read the texture coordinates, maps or not.
    const bool textured =
        textures_.update(scene, model_, options.drawMaps) || (viewReadsTexcoords(scene.view) && model_.hasTexCoords());

    if (lastDrawDeferred_) {
        // 1. Normals, material index and depth of the nearest surface (and, textured, the maps'
        //    values there), for every pixel.
        gbufferPass_.draw(scene, f, model_, textures_, textured);
        // 2. The target takes the scene's depth (for the overlays, and to light covered pixels
        //    only), in the rectangle the model can cover.
        const RenderTarget& t = f.target;
        const PixelRect& c = f.covered;
        glBindFramebuffer(GL_READ_FRAMEBUFFER, gbufferPass_.gbuffer().framebuffer());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.framebuffer);
        glBlitFramebuffer(c.x, c.y, c.x + c.width, c.y + c.height, t.x + c.x, t.y + c.y, t.x + c.x + c.width,
                          t.y + c.y + c.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
        glViewport(t.x, t.y, t.width, t.height);
        // 3. Equation (7) once per covered pixel (in that rectangle).
        lighting_.drawDeferred(scene, f, gbufferPass_.gbuffer(), textured);
    } else {
        model_.setCulling(scene);
        lighting_.drawForward(scene, f, model_, textures_, textured);
    }
    if (textures_.anyBlended()) {
        // 4. Blended parts over the lit opaque ones, back to front by part (their centres' depth).
        blendedOrder_.clear(); // within the capacity setMesh reserved: no allocation
        for (std::size_t i = 0; i < model_.parts().size(); ++i)
            if (textures_.blended(model_.partMaterials()[i])) blendedOrder_.push_back(static_cast<int>(i));
        const auto depth = [&](int part) {
            return (f.modelView * glm::vec4(model_.partCentres()[static_cast<std::size_t>(part)], 1.0f)).z;
        };
        std::sort(blendedOrder_.begin(), blendedOrder_.end(), [&](int a, int b) { return depth(a) < depth(b); });
        lighting_.drawBlended(scene, f, model_, textures_, textured, blendedOrder_);
    }
    glDisable(GL_CULL_FACE);
    if (!options.linearRadiance) drawOverlays(scene, f, options);
    if (f.shadowedLights > 0) shadows_.unbind();
    glUseProgram(0);
}

void PhongRenderer::drawOverlays(const Scene& scene, const RenderFrame& f, const DrawOptions& options) {
    if (options.wireframe) overlays_.drawWireframe(f, model_);
    if (options.outlinedPart >= 0 && static_cast<std::size_t>(options.outlinedPart) < model_.parts().size())
        overlays_.drawOutline(f, model_, options.outlinedPart, options.outlineWidth);
    if (options.lightMarkers) overlays_.drawMarkers(scene, f, options.highlightedLight, options.hoveredLight);
}

void PhongRenderer::drawOverlays(const Scene& scene, const RenderTarget& target, const DrawOptions& options) {
    if (!model_) return;
    RenderFrame f = frameFor(scene, target);
    f.jitter(options.jitter);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(target.x, target.y, target.width, target.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    drawOverlays(scene, f, options);
    glUseProgram(0);
}

int PhongRenderer::pickPart(const Scene& scene, int width, int height, int x, int y) {
    if (!model_ || x < 0 || y < 0 || x >= width || y >= height) return -1;
    uniforms_.uploadMaterials(scene, model_); // each part's material, whose cut-out lets a click through
    const bool textured = textures_.update(scene, model_, true);
    return pick_.pick(scene, frameFor(scene, RenderTarget{0, 0, 0, width, height, 0}), model_, x, y, textures_, textured);
}

RenderFrame PhongRenderer::drawSurfaces(const Scene& scene, int width, int height, const int* pixel, bool textured) {
    const RenderFrame f = frameFor(scene, RenderTarget{gbufferPass_.gbuffer().framebuffer(), 0, 0, width, height, 0});
    gbufferPass_.draw(scene, f, model_, textures_, textured, pixel);
    glDisable(GL_CULL_FACE);
    return f;
}

std::optional<PhongRenderer::SurfaceProbe> PhongRenderer::probe(const Scene& scene, int width, int height, int x, int y,
                                                                bool withMaps) {
    if (!model_ || x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
    const int pixel[2] = {x, y};
    uniforms_.uploadMaterials(scene, model_); // the part-to-material table the maps are bound by
    const bool textured = textures_.update(scene, model_, withMaps);
    const RenderFrame f = drawSurfaces(scene, width, height, pixel, textured);
    float depth = 1.0f;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    float normal[4] = {0, 0, 0, 0};
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, normal);
    float texcoords[4] = {0, 0, 0, 0}; // both sets (an RG target gives the first)
    float vertexColour[4] = {1, 1, 1, 1};
    if (textured) {
        glReadBuffer(GBuffer::kTexcoordAttachment);
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, texcoords);
        glReadBuffer(GBuffer::kVertexColourAttachment);
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, vertexColour);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
    }
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (depth >= 1.0f) return std::nullopt; // cleared: nothing drawn there
    const int part = pickPart(scene, width, height, x, y);
    SurfaceProbe probe{f.worldPointAt(glm::inverse(f.view), x, y, depth),
                       glm::normalize(f.eyeToWorld * glm::vec3(normal[0], normal[1], normal[2])), part, std::nullopt, std::nullopt};
    if (textured && model_.hasVertexColours()) probe.vertexColour = glm::vec3(vertexColour[0], vertexColour[1], vertexColour[2]);
    const int material = static_cast<int>(normal[3]);
    if (textured && material >= 0 && material < kMaxMaterials && textures_.hasMaps(material))
        probe.texcoords = model_.hasSecondTexCoords()
                              ? TexCoordSets(glm::vec2(texcoords[0], texcoords[1]), glm::vec2(texcoords[2], texcoords[3]))
                              : TexCoordSets(glm::vec2(texcoords[0], texcoords[1]));
    return probe;
}

std::vector<PhongRenderer::SurfacePixel> PhongRenderer::readSurfaces(const Scene& scene, int width, int height) {
    std::vector<SurfacePixel> pixels;
    if (!model_ || width <= 0 || height <= 0) return pixels;
    uniforms_.uploadMaterials(scene, model_); // the part-to-material table the G-buffer pass writes from
    // The maps' values and the normal they make (and which parts are blended: not in the G-buffer).
    const bool textured = textures_.update(scene, model_, true);
    const RenderFrame f = drawSurfaces(scene, width, height, nullptr, textured);
    const auto count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> depth(count), normals(count * 4), diffuseMaps, specularMaps, ambientMaps;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, normals.data());
    if (textured) {
        for (auto [attachment, values] : {std::pair{GBuffer::kDiffuseMapAttachment, &diffuseMaps},
                                          std::pair{GBuffer::kSpecularMapAttachment, &specularMaps},
                                          std::pair{GBuffer::kAmbientMapAttachment, &ambientMaps}}) {
            values->resize(count * 4);
            glReadBuffer(attachment);
            glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, values->data());
        }
        glReadBuffer(GL_COLOR_ATTACHMENT0);
    }
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const glm::mat4 worldFromEye = glm::inverse(f.view);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
            if (depth[i] >= 1.0f) continue;
            const glm::vec3 n(normals[i * 4], normals[i * 4 + 1], normals[i * 4 + 2]);
            SurfacePixel p{x, height - 1 - y, f.worldPointAt(worldFromEye, x, y, depth[i]), glm::normalize(f.eyeToWorld * n),
                           static_cast<int>(normals[i * 4 + 3])};
            if (textured) {
                const auto rgb = [&](const std::vector<float>& v) { return glm::vec3(v[i * 4], v[i * 4 + 1], v[i * 4 + 2]); };
                p.diffuseMap = rgb(diffuseMaps);
                p.shininessMap = diffuseMaps[i * 4 + 3];
                p.specularMap = rgb(specularMaps);
                p.ambientMap = rgb(ambientMaps);
            }
            pixels.push_back(p);
        }
    return pixels;
}

} // namespace phong
