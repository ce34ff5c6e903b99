#include "phong_renderer.h"

#include "render_error.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

constexpr GLuint kLightsBinding = 0;
const std::vector<std::string> kForwardVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kForwardFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "phong.frag"};
const std::vector<std::string> kGBufferFragmentFiles = {"gbuffer.frag"};
const std::vector<std::string> kDeferredVertexFiles = {"fullscreen.vert"};
const std::vector<std::string> kDeferredFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "deferred.frag"};

void setVec3(GLint location, glm::vec3 v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

std::vector<std::string> variantDefines(ShadingModel shading, DebugView view, OutputEncoding output,
                                        AttenuationMode attenuation, int lightCount) {
    // FOR_EACH_LIGHT(F) expands to F(0) F(1) ...: each light is read at a constant index.
    std::string forEachLight = "FOR_EACH_LIGHT(F)";
    for (int i = 0; i < lightCount; ++i) forEachLight += " F(" + std::to_string(i) + ")";
    std::vector<std::string> d = {"LIGHT_COUNT " + std::to_string(lightCount), forEachLight};
    if (attenuation == AttenuationMode::Constant) d.emplace_back("ATTENUATION_CONSTANT");
    if (attenuation == AttenuationMode::Distance) d.emplace_back("ATTENUATION_DISTANCE");
    if (shading == ShadingModel::BlinnPhong) d.emplace_back("BLINN_PHONG");
    if (shading == ShadingModel::Gouraud) d.emplace_back("GOURAUD");
    switch (view) {
    case DebugView::Full: break;
    case DebugView::Ambient: d.emplace_back("VIEW_AMBIENT"); break;
    case DebugView::Diffuse: d.emplace_back("VIEW_DIFFUSE"); break;
    case DebugView::Specular: d.emplace_back("VIEW_SPECULAR"); break;
    case DebugView::Normals: d.emplace_back("VIEW_NORMALS"); break;
    }
    if (output == OutputEncoding::Srgb) d.emplace_back("SRGB_OUTPUT");
    return d;
}

int enabledLights(const Scene& scene) {
    return static_cast<int>(std::count_if(scene.lights.begin(), scene.lights.end(), [](const PointLight& l) { return l.enabled; }));
}

} // namespace

int PhongRenderer::Variant::key() const {
    int k = static_cast<int>(shading);
    k = k * 5 + static_cast<int>(view);
    k = k * 2 + static_cast<int>(output);
    k = k * 3 + static_cast<int>(attenuation);
    k = k * (kMaxLights + 1) + lightCount;
    return k * 2 + (deferred ? 1 : 0);
}

PhongRenderer::PhongRenderer(ShaderSource source) : source_(std::move(source)) {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33)
        throw RenderError("OpenGL 3.3 is needed; this context has " + std::to_string(major) + "." + std::to_string(minor));
    lightBuffer_ = gl::Buffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_.id());
    glBufferData(GL_UNIFORM_BUFFER, sizeof(lightData_), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    emptyVertexArray_ = gl::VertexArray::create();
    flat_ = buildFlatProgram();
    gbufferProgram_ = buildGBufferProgram();
    markerMesh_ = GpuMesh(makeSphere(16, 8));
    // The default scene's programs now, not on the first frame.
    const Scene defaults = defaultScene();
    for (const bool deferred : {false, true})
        programFor(Variant{defaults.shading, defaults.view, defaults.output, defaults.attenuation.mode,
                           enabledLights(defaults), deferred});
}

PhongRenderer::LightingProgram PhongRenderer::buildLightingProgram(const Variant& v) const {
    const std::vector<std::string> defines =
        variantDefines(v.shading, v.view, v.output, v.attenuation, v.lightCount);
    const std::string label = std::string(v.deferred ? "deferred" : "forward") + " program (" +
                              std::string(toString(v.shading)) + ", " + std::string(toString(v.view)) + ", " +
                              std::string(toString(v.output)) + ", attenuation " + std::string(toString(v.attenuation)) +
                              ", " + std::to_string(v.lightCount) + " lights)";
    const auto& vertexFiles = v.deferred ? kDeferredVertexFiles : kForwardVertexFiles;
    const auto& fragmentFiles = v.deferred ? kDeferredFragmentFiles : kForwardFragmentFiles;
    LightingProgram p;
    p.variant = v;
    p.program = std::make_unique<ShaderProgram>(label, source_.compose(defines, vertexFiles),
                                                source_.compose(defines, fragmentFiles), vertexFiles, fragmentFiles);
    const ShaderProgram& s = *p.program;
    p.modelView = s.uniform("uModelView");
    p.projection = s.uniform("uProjection");
    p.normalMatrix = s.uniform("uNormalMatrix");
    p.eyeToWorld = s.uniform("uEyeToWorld");
    p.inverseProjection = s.uniform("uInverseProjection");
    p.viewport = s.uniform("uViewport");
    p.ambient = s.uniform("uAmbient");
    p.oa = s.uniform("uOa");
    p.od = s.uniform("uOd");
    p.os = s.uniform("uOs");
    p.ka = s.uniform("uKa");
    p.kd = s.uniform("uKd");
    p.ks = s.uniform("uKs");
    p.shininess = s.uniform("uShininess");
    p.fatt = s.uniform("uFatt");
    p.attenuationC = s.uniform("uAttenuationC");
    p.normals = s.uniform("uNormals");
    p.depth = s.uniform("uDepth");
    const GLuint block = glGetUniformBlockIndex(s.id(), "Lights");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), block, kLightsBinding);
    if (v.deferred) { // the G-buffer's textures sit on units 0 and 1
        s.use();
        glUniform1i(p.normals, 0);
        glUniform1i(p.depth, 1);
        glUseProgram(0);
    }
    return p;
}

PhongRenderer::GBufferProgram PhongRenderer::buildGBufferProgram() const {
    const std::vector<std::string> defines = {"LIGHT_COUNT 0", "FOR_EACH_LIGHT(F)"};
    GBufferProgram p;
    p.program = std::make_unique<ShaderProgram>("G-buffer program", source_.compose(defines, kForwardVertexFiles),
                                                source_.compose(defines, kGBufferFragmentFiles), kForwardVertexFiles,
                                                kGBufferFragmentFiles);
    p.modelView = p.program->uniform("uModelView");
    p.projection = p.program->uniform("uProjection");
    p.normalMatrix = p.program->uniform("uNormalMatrix");
    return p;
}

PhongRenderer::FlatProgram PhongRenderer::buildFlatProgram() const {
    FlatProgram f;
    f.program = std::make_unique<ShaderProgram>("flat program", source_.compose({}, {"flat.vert"}),
                                                source_.compose({}, {"flat.frag"}), std::vector<std::string>{"flat.vert"},
                                                std::vector<std::string>{"flat.frag"});
    f.modelViewProjection = f.program->uniform("uModelViewProjection");
    f.colour = f.program->uniform("uColour");
    return f;
}

const PhongRenderer::LightingProgram& PhongRenderer::programFor(const Variant& variant) {
    const int key = variant.key();
    auto it = programs_.find(key);
    if (it == programs_.end()) {
        it = programs_.emplace(key, buildLightingProgram(variant)).first;
        ++programsCompiled_;
    }
    return it->second;
}

void PhongRenderer::reloadShaders() {
    // Build the replacements first: a typo in a shader must not leave the renderer without programs.
    FlatProgram flat = buildFlatProgram();
    GBufferProgram gbuffer = buildGBufferProgram();
    std::map<int, LightingProgram> rebuilt;
    for (const auto& [key, program] : programs_) {
        rebuilt.emplace(key, buildLightingProgram(program.variant));
        ++programsCompiled_;
    }
    flat_ = std::move(flat);
    gbufferProgram_ = std::move(gbuffer);
    programs_ = std::move(rebuilt);
}

void PhongRenderer::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    mesh_ = GpuMesh(mesh);
    normalization_ = normalization;
    // Culling is safe only where no back face can show; a mirroring normalization would flip it.
    cullBackFaces_ = mesh.closedOutward && glm::determinant(glm::mat3(normalization)) > 0.0f;
}

void PhongRenderer::setCulling(const Scene& scene) const {
    // Open meshes are drawn two-sided (their inside shows, lit with the flipped normal); closed
    // ones cull back faces, which halves llvmpipe's triangle setup. A mirroring transform would
    // turn the winding inside out, so it draws two-sided too.
    if (cullBackFaces_ && glm::determinant(glm::mat3(scene.transform.matrix())) > 0.0f) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
}

void PhongRenderer::setLightingUniforms(const LightingProgram& p, const Scene& scene, const Frame& f) const {
    const Material& m = scene.material;
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    glUniformMatrix3fv(p.eyeToWorld, 1, GL_FALSE, glm::value_ptr(f.eyeToWorld));
    glUniformMatrix4fv(p.inverseProjection, 1, GL_FALSE, glm::value_ptr(f.inverseProjection));
    glUniform4f(p.viewport, 0.0f, 0.0f, static_cast<float>(f.width), static_cast<float>(f.height));
    setVec3(p.ambient, scene.ambient);
    setVec3(p.oa, m.Oa);
    setVec3(p.od, m.Od);
    setVec3(p.os, m.Os);
    glUniform1f(p.ka, m.ka);
    glUniform1f(p.kd, m.kd);
    glUniform1f(p.ks, m.ks);
    glUniform1f(p.shininess, m.n);
    glUniform1f(p.fatt, scene.attenuation.Fatt);
    glUniform3f(p.attenuationC, scene.attenuation.c0, scene.attenuation.c1, scene.attenuation.c2);
}

void PhongRenderer::draw(const Scene& scene, int width, int height, const DrawOptions& options) {
    GLint target = 0, samples = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    glGetIntegerv(GL_SAMPLES, &samples);

    // The deferred path needs a single-sampled offscreen target to blit its depth into; per-vertex
    // (Gouraud) shading has nothing to defer.
    lastDrawDeferred_ = target != 0 && samples == 0 && scene.shading != ShadingModel::Gouraud && !options.forward;

    glViewport(0, 0, width, height);
    const glm::vec3 background = encodeOutput(scene.output, scene.background);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // With a mesh, the deferred path's blit gives the target its depth: only colour needs clearing.
    glClear(lastDrawDeferred_ && mesh_ ? GL_COLOR_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!mesh_) return;

    Frame f;
    f.width = width;
    f.height = height;
    f.view = scene.camera.view();
    f.projection = scene.camera.projection(static_cast<float>(width) / static_cast<float>(std::max(height, 1)));
    f.modelView = f.view * scene.transform.matrix() * normalization_;
    f.inverseProjection = glm::inverse(f.projection);
    f.normalMatrix = glm::inverseTranspose(glm::mat3(f.modelView));
    f.eyeToWorld = glm::transpose(glm::mat3(f.view)); // the view is rigid

    f.lightCount = 0;
    for (const PointLight& light : scene.lights) {
        if (!light.enabled) continue;
        const glm::vec4 p = f.view * glm::vec4(light.position, 1.0f);
        lightData_[static_cast<std::size_t>(f.lightCount++)] = LightStd140{
            {p.x, p.y, p.z, 1.0f}, {light.ld.r, light.ld.g, light.ld.b, 0.0f}, {light.ls.r, light.ls.g, light.ls.b, 0.0f}};
    }
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_.id());
    if (f.lightCount > 0)
        glBufferSubData(GL_UNIFORM_BUFFER, 0,
                        static_cast<GLsizeiptr>(sizeof(LightStd140) * static_cast<std::size_t>(f.lightCount)), lightData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lightBuffer_.id());

    setCulling(scene);
    if (lastDrawDeferred_) {
        drawDeferred(scene, f, static_cast<GLuint>(target));
    } else {
        drawForward(scene, f);
    }
    glDisable(GL_CULL_FACE);
    if (options.wireframe) drawWireframe(f.projection * f.modelView);
    if (options.lightMarkers) drawMarkers(scene, f.view, f.projection, options.highlightedLight);
    glUseProgram(0);
}

void PhongRenderer::drawForward(const Scene& scene, const Frame& f) {
    const LightingProgram& p = programFor(
        Variant{scene.shading, scene.view, scene.output, scene.attenuation.mode, f.lightCount, false});
    p.program->use();
    setLightingUniforms(p, scene, f);
    mesh_.draw();
}

void PhongRenderer::drawDeferred(const Scene& scene, const Frame& f, GLuint target) {
    // 1. Normals and depth of the nearest surface, for every pixel.
    // Only depth needs clearing: the lighting pass reads normals where the depth says a surface is.
    gbuffer_.ensureSize(f.width, f.height);
    gbuffer_.bind();
    glClear(GL_DEPTH_BUFFER_BIT);
    gbufferProgram_.program->use();
    glUniformMatrix4fv(gbufferProgram_.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(gbufferProgram_.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(gbufferProgram_.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    mesh_.draw();

    // 2. The target takes the scene's depth (for the overlays, and to light covered pixels only).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gbuffer_.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, f.width, f.height, 0, 0, f.width, f.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, f.width, f.height);

    // 3. Equation (7) once per covered pixel: a full-screen triangle behind everything, drawn
    //    where the scene is nearer (GREATER), leaving the background as cleared.
    const LightingProgram& p = programFor(
        Variant{scene.shading, scene.view, scene.output, scene.attenuation.mode, f.lightCount, true});
    p.program->use();
    setLightingUniforms(p, scene, f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, gbuffer_.normals());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, gbuffer_.depth());
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glBindVertexArray(emptyVertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void PhongRenderer::drawWireframe(const glm::mat4& modelViewProjection) {
    flat_.program->use();
    glUniformMatrix4fv(flat_.modelViewProjection, 1, GL_FALSE, glm::value_ptr(modelViewProjection));
    glUniform4f(flat_.colour, 0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f); // lines win the depth test against their own faces
    glDepthFunc(GL_LEQUAL);
    mesh_.draw();
    glDepthFunc(GL_LESS);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void PhongRenderer::drawMarkers(const Scene& scene, const glm::mat4& view, const glm::mat4& projection, int highlighted) {
    flat_.program->use();
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const PointLight& light = scene.lights[i];
        const bool emphasised = static_cast<int>(i) == highlighted;
        const float radius = emphasised ? 0.09f : 0.06f;
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), light.position), glm::vec3(radius));
        glUniformMatrix4fv(flat_.modelViewProjection, 1, GL_FALSE, glm::value_ptr(projection * view * model));
        const glm::vec3 c = light.enabled ? glm::clamp(glm::max(light.ld, light.ls), 0.0f, 1.0f) : glm::vec3(0.35f);
        if (emphasised) {
            glUniform4f(flat_.colour, 1.0f, 0.8f, 0.2f, 1.0f);
        } else {
            glUniform4f(flat_.colour, c.r, c.g, c.b, 1.0f);
        }
        markerMesh_.draw();
    }
}

} // namespace phong
