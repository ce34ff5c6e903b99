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
constexpr GLuint kMaterialsBinding = 1;
const std::vector<std::string> kForwardVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kForwardFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "phong.frag"};
const std::vector<std::string> kGBufferFragmentFiles = {"gbuffer.frag"};
const std::vector<std::string> kDeferredVertexFiles = {"fullscreen.vert"};
const std::vector<std::string> kDeferredFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "deferred.frag"};
const std::vector<std::string> kFlatVertexFiles = {"flat.vert"};
const std::vector<std::string> kOutlineVertexFiles = {"fullscreen.vert"};

const std::string kMaterialCapacity = "MATERIAL_CAPACITY " + std::to_string(kMaxMaterials);

void setVec3(GLint location, glm::vec3 v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

std::vector<std::string> variantDefines(ShadingModel shading, DebugView view, OutputEncoding output,
                                        AttenuationMode attenuation, int lightSlots) {
    // FOR_EACH_LIGHT(F) expands to F(0) F(1) ...: each light is read at a constant index. From 16
    // slots on it is a loop instead, which the compiler keeps rolled: unrolled, the 16- and 32-slot
    // programs took about 1 s each to compile on llvmpipe (a loop: under 0.05 s), for the same
    // frame time within the noise (tests/bench/light_count_changes.sh, glmark2_compare.sh).
    std::string forEachLight = "FOR_EACH_LIGHT(F)";
    if (lightSlots >= 16) {
        forEachLight += " for (int light_ = 0; light_ < LIGHT_COUNT; ++light_) { F(light_) }";
    } else {
        for (int i = 0; i < lightSlots; ++i) forEachLight += " F(" + std::to_string(i) + ")";
    }
    std::vector<std::string> d = {"LIGHT_COUNT " + std::to_string(lightSlots), forEachLight, kMaterialCapacity};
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

// The light counts programs are compiled for (lightSlots()): one table.
constexpr int kLightSlotSteps[] = {0, 1, 2, 4, 8, 16, 32, 64};
static_assert(kLightSlotSteps[std::size(kLightSlotSteps) - 1] == kMaxLights);

} // namespace

int PhongRenderer::lightSlots(int enabled) {
    for (const int slots : kLightSlotSteps)
        if (slots >= enabled) return slots;
    return kMaxLights;
}

bool PhongRenderer::forwardIsCheaper(int enabledLights, int width, int height) {
    constexpr long kLargeImage = 1024L * 1024L;
    return enabledLights <= 2 && static_cast<long>(width) * height >= kLargeImage;
}

int PhongRenderer::Variant::key() const {
    int k = static_cast<int>(shading);
    k = k * 5 + static_cast<int>(view);
    k = k * 2 + static_cast<int>(output);
    k = k * 3 + static_cast<int>(attenuation);
    k = k * (kMaxLights + 1) + lightSlots;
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
    materialBuffer_ = gl::Buffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffer_.id());
    glBufferData(GL_UNIFORM_BUFFER, sizeof(materialData_), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    emptyVertexArray_ = gl::VertexArray::create();
    markerMesh_ = GpuMesh(makeSphere(16, 8));
    // Programs are compiled when first drawn with, not here (see gbufferProgram()).
}

const PhongRenderer::GBufferProgram& PhongRenderer::gbufferProgram() {
    if (!gbufferProgram_.program) gbufferProgram_ = buildGBufferProgram();
    return gbufferProgram_;
}
const PhongRenderer::FlatProgram& PhongRenderer::flatProgram() {
    if (!flat_.program) flat_ = buildFlatProgram();
    return flat_;
}
const PhongRenderer::PartIdProgram& PhongRenderer::partIdProgram() {
    if (!partId_.program) partId_ = buildPartIdProgram();
    return partId_;
}
const PhongRenderer::OutlineProgram& PhongRenderer::outlineProgram() {
    if (!outline_.program) outline_ = buildOutlineProgram();
    return outline_;
}

PhongRenderer::LightingProgram PhongRenderer::buildLightingProgram(const Variant& v) const {
    const std::vector<std::string> defines =
        variantDefines(v.shading, v.view, v.output, v.attenuation, v.lightSlots);
    const std::string label = std::string(v.deferred ? "deferred" : "forward") + " program (" +
                              std::string(toString(v.shading)) + ", " + std::string(toString(v.view)) + ", " +
                              std::string(toString(v.output)) + ", attenuation " + std::string(toString(v.attenuation)) +
                              ", " + std::to_string(v.lightSlots) + " light slots)";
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
    p.materialIndex = s.uniform("uMaterialIndex");
    p.fatt = s.uniform("uFatt");
    p.attenuationC = s.uniform("uAttenuationC");
    p.normals = s.uniform("uNormals");
    p.depth = s.uniform("uDepth");
    const GLuint block = glGetUniformBlockIndex(s.id(), "Lights");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), block, kLightsBinding);
    const GLuint materials = glGetUniformBlockIndex(s.id(), "Materials");
    if (materials != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), materials, kMaterialsBinding);
    if (v.deferred) { // the G-buffer's textures sit on units 0 and 1
        s.use();
        glUniform1i(p.normals, 0);
        glUniform1i(p.depth, 1);
        glUseProgram(0);
    }
    return p;
}

PhongRenderer::GBufferProgram PhongRenderer::buildGBufferProgram() const {
    const std::vector<std::string> defines = {"LIGHT_COUNT 0", "FOR_EACH_LIGHT(F)", kMaterialCapacity};
    GBufferProgram p;
    p.program = std::make_unique<ShaderProgram>("G-buffer program", source_.compose(defines, kForwardVertexFiles),
                                                source_.compose(defines, kGBufferFragmentFiles), kForwardVertexFiles,
                                                kGBufferFragmentFiles);
    p.modelView = p.program->uniform("uModelView");
    p.projection = p.program->uniform("uProjection");
    p.normalMatrix = p.program->uniform("uNormalMatrix");
    p.materialIndex = p.program->uniform("uMaterialIndex");
    return p;
}

PhongRenderer::PartIdProgram PhongRenderer::buildPartIdProgram() const {
    const std::vector<std::string> fragmentFiles = {"part_id.frag"};
    PartIdProgram p;
    p.program = std::make_unique<ShaderProgram>("part id program", source_.compose({}, kFlatVertexFiles),
                                                source_.compose({}, fragmentFiles), kFlatVertexFiles, fragmentFiles);
    p.modelViewProjection = p.program->uniform("uModelViewProjection");
    p.part = p.program->uniform("uPart");
    return p;
}

PhongRenderer::OutlineProgram PhongRenderer::buildOutlineProgram() const {
    const std::vector<std::string> fragmentFiles = {"outline.frag"};
    OutlineProgram p;
    p.program = std::make_unique<ShaderProgram>("outline program", source_.compose({}, kOutlineVertexFiles),
                                                source_.compose({}, fragmentFiles), kOutlineVertexFiles, fragmentFiles);
    p.viewport = p.program->uniform("uViewport");
    p.radius = p.program->uniform("uRadius");
    p.colour = p.program->uniform("uColour");
    p.mask = p.program->uniform("uMask");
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

bool PhongRenderer::compileANeighbourOfTheLastDraw() {
    if (!lastVariant_) return false;
    for (const int enabled : {lastEnabledLights_ + 1, lastEnabledLights_ - 1}) {
        if (enabled < 0 || enabled > kMaxLights) continue;
        Variant v = *lastVariant_;
        v.lightSlots = lightSlots(enabled);
        if (programs_.count(v.key())) continue;
        const LightingProgram& p = programFor(v);
        if (v.deferred) warmUp(p);
        return true;
    }
    return false;
}

void PhongRenderer::warmUp(const LightingProgram& p) {
    // Linking is half the cost: llvmpipe compiles a program's fragment code for the state of its
    // first draw. So draw once with the lighting pass's state (and the viewport's formats) into a
    // small target whose cleared depth lets no pixel through.
    if (!warmUpTarget_) warmUpTarget_ = std::make_unique<OffscreenTarget>(4, 4, 0);
    warmUpTarget_->bind();
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    p.program->use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, gbuffer_.normals());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, gbuffer_.depth());
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glBindVertexArray(emptyVertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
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
    // Build the replacements first (those in use): a typo in a shader must not leave the renderer
    // without programs.
    FlatProgram flat = flat_.program ? buildFlatProgram() : FlatProgram{};
    GBufferProgram gbuffer = gbufferProgram_.program ? buildGBufferProgram() : GBufferProgram{};
    PartIdProgram partId = partId_.program ? buildPartIdProgram() : PartIdProgram{};
    OutlineProgram outline = outline_.program ? buildOutlineProgram() : OutlineProgram{};
    std::map<int, LightingProgram> rebuilt;
    for (const auto& [key, program] : programs_) {
        rebuilt.emplace(key, buildLightingProgram(program.variant));
        ++programsCompiled_;
    }
    flat_ = std::move(flat);
    gbufferProgram_ = std::move(gbuffer);
    partId_ = std::move(partId);
    outline_ = std::move(outline);
    programs_ = std::move(rebuilt);
}

void PhongRenderer::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    mesh_ = GpuMesh(mesh);
    parts_ = mesh.parts;
    if (parts_.empty()) parts_.push_back(MeshPart{"model", {}, 0, static_cast<std::uint32_t>(mesh.indices.size())});
    partMaterial_.assign(parts_.size(), 0);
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
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    glUniformMatrix3fv(p.eyeToWorld, 1, GL_FALSE, glm::value_ptr(f.eyeToWorld));
    glUniformMatrix4fv(p.inverseProjection, 1, GL_FALSE, glm::value_ptr(f.inverseProjection));
    glUniform4f(p.viewport, static_cast<float>(f.target.x), static_cast<float>(f.target.y),
                static_cast<float>(f.target.width), static_cast<float>(f.target.height));
    setVec3(p.ambient, f.soloLight >= 0 ? glm::vec3(0.0f) : scene.ambient); // solo: that light's share alone
    glUniform1f(p.fatt, scene.attenuation.Fatt);
    glUniform3f(p.attenuationC, scene.attenuation.c0, scene.attenuation.c1, scene.attenuation.c2);
}

PhongRenderer::Frame PhongRenderer::frameFor(const Scene& scene, const RenderTarget& target) const {
    Frame f;
    f.target = target;
    f.view = scene.camera.view();
    f.projection = scene.camera.projection(static_cast<float>(target.width) / static_cast<float>(std::max(target.height, 1)));
    f.modelView = f.view * scene.transform.matrix() * normalization_;
    f.inverseProjection = glm::inverse(f.projection);
    f.normalMatrix = glm::inverseTranspose(glm::mat3(f.modelView));
    f.eyeToWorld = glm::transpose(glm::mat3(f.view)); // the view is rigid
    f.lightCount = 0;
    f.lightSlots = 0;
    f.soloLight = -1;
    return f;
}

void PhongRenderer::uploadLights(const Scene& scene, Frame& f) {
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const PointLight& light = scene.lights[i];
        if (!light.enabled) continue;
        const glm::vec4 p = f.view * glm::vec4(light.position, 1.0f);
        // Solo: the other lights go dark in their slots, so the program (and the compile) is the same.
        const bool dark = f.soloLight >= 0 && static_cast<std::size_t>(f.soloLight) != i;
        const glm::vec3 ld = dark ? glm::vec3(0.0f) : light.ld, ls = dark ? glm::vec3(0.0f) : light.ls;
        lightData_[static_cast<std::size_t>(f.lightCount++)] =
            LightStd140{{p.x, p.y, p.z, 1.0f}, {ld.r, ld.g, ld.b, 0.0f}, {ls.r, ls.g, ls.b, 0.0f}};
    }
    // Dark lights in the remaining slots: ld = ls = 0 adds exactly 0 to both sums.
    f.lightSlots = lightSlots(f.lightCount);
    for (int i = f.lightCount; i < f.lightSlots; ++i) lightData_[static_cast<std::size_t>(i)] = LightStd140{{0, 0, 0, 1}, {}, {}};
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_.id());
    if (f.lightSlots > 0)
        glBufferSubData(GL_UNIFORM_BUFFER, 0,
                        static_cast<GLsizeiptr>(sizeof(LightStd140) * static_cast<std::size_t>(f.lightSlots)), lightData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lightBuffer_.id());
}

void PhongRenderer::uploadMaterials(const Scene& scene) {
    std::size_t count = 0;
    for (const auto& [id, m] : scene.materials) {
        if (count == materialData_.size()) break; // the core caps scenes at kMaxMaterials
        // Energy normalisation scales the coefficients, as the reference does (lobeScale).
        const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, m.n);
        const float kd = scale.diffuse * m.kd, ks = scale.specular * m.ks;
        materialData_[count++] = MaterialStd140{
            {m.Oa.r, m.Oa.g, m.Oa.b, m.ka}, {m.Od.r, m.Od.g, m.Od.b, kd}, {m.Os.r, m.Os.g, m.Os.b, ks}, {m.n, 0, 0, 0}};
    }
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffer_.id());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(sizeof(MaterialStd140) * count), materialData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialsBinding, materialBuffer_.id());
    for (std::size_t i = 0; i < parts_.size(); ++i)
        partMaterial_[i] = scene.materialIndex(scene.materialIdForPart(parts_[i].name, parts_[i].material));
}

void PhongRenderer::drawParts(GLint materialIndexUniform) const {
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        glUniform1i(materialIndexUniform, partMaterial_[i]);
        mesh_.drawRange(parts_[i].firstIndex, parts_[i].indexCount);
    }
}

void PhongRenderer::draw(const Scene& scene, const RenderTarget& target, const DrawOptions& options) {
    // The deferred path needs a single-sampled target to blit its depth into; per-vertex
    // (Gouraud) shading has nothing to defer.
    const auto enabled = static_cast<int>(std::count_if(scene.lights.begin(), scene.lights.end(), [](const PointLight& l) { return l.enabled; }));
    lastDrawDeferred_ = target.samples == 0 && scene.shading != ShadingModel::Gouraud && !options.forward &&
                        !forwardIsCheaper(enabled, target.width, target.height);

    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glViewport(target.x, target.y, target.width, target.height);
    glEnable(GL_SCISSOR_TEST); // the clear stays inside the rectangle
    glScissor(target.x, target.y, target.width, target.height);
    const glm::vec3 background = encodeOutput(scene.output, scene.background);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // With a mesh, the deferred path's blit gives the target its depth: only colour needs clearing.
    glClear(lastDrawDeferred_ && mesh_ ? GL_COLOR_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    if (!mesh_) return;

    Frame f = frameFor(scene, target);
    f.soloLight = options.soloLight >= 0 && static_cast<std::size_t>(options.soloLight) < scene.lights.size() &&
                          scene.lights[static_cast<std::size_t>(options.soloLight)].enabled
                      ? options.soloLight
                      : -1;
    uploadLights(scene, f);
    uploadMaterials(scene);

    setCulling(scene);
    if (lastDrawDeferred_) {
        drawDeferred(scene, f);
    } else {
        drawForward(scene, f);
    }
    glDisable(GL_CULL_FACE);
    if (options.wireframe) drawWireframe(f.projection * f.modelView);
    if (options.outlinedPart >= 0 && static_cast<std::size_t>(options.outlinedPart) < parts_.size())
        drawOutline(f, options.outlinedPart, options.outlineWidth);
    if (options.lightMarkers) drawMarkers(scene, f.view, f.projection, options.highlightedLight, options.hoveredLight);
    glUseProgram(0);
}

void PhongRenderer::drawForward(const Scene& scene, const Frame& f) {
    lastVariant_ = Variant{scene.shading, scene.view, scene.output, scene.attenuation.mode, f.lightSlots, false};
    lastEnabledLights_ = f.lightCount;
    const LightingProgram& p = programFor(*lastVariant_);
    p.program->use();
    setLightingUniforms(p, scene, f);
    drawParts(p.materialIndex);
}

void PhongRenderer::drawDeferred(const Scene& scene, const Frame& f) {
    const RenderTarget& t = f.target;
    // 1. Normals, material index and depth of the nearest surface, for every pixel.
    // Only depth needs clearing: the lighting pass reads normals where the depth says a surface is.
    gbuffer_.ensureSize(t.width, t.height);
    gbuffer_.bind();
    glClear(GL_DEPTH_BUFFER_BIT);
    drawGBuffer(f);

    // 2. The target takes the scene's depth (for the overlays, and to light covered pixels only).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gbuffer_.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.framebuffer);
    glBlitFramebuffer(0, 0, t.width, t.height, t.x, t.y, t.x + t.width, t.y + t.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    glViewport(t.x, t.y, t.width, t.height);

    // 3. Equation (7) once per covered pixel: a full-screen triangle behind everything, drawn
    //    where the scene is nearer (GREATER), leaving the background as cleared.
    lastVariant_ = Variant{scene.shading, scene.view, scene.output, scene.attenuation.mode, f.lightSlots, true};
    lastEnabledLights_ = f.lightCount;
    const LightingProgram& p = programFor(*lastVariant_);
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

void PhongRenderer::ensurePassTarget(PassTarget& target, int width, int height, GLenum internalFormat) {
    if (target.framebuffer && target.width == width && target.height == height) return;
    target.colour = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D, target.colour.id());
    const bool integer = internalFormat == GL_R32I;
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), width, height, 0, integer ? GL_RED_INTEGER : GL_RED,
                 integer ? GL_INT : GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    target.depth = gl::Renderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, target.depth.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    target.framebuffer = gl::Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.colour.id(), 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.depth.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError("picking or outline target is incomplete (status " + std::to_string(status) + ")");
    target.width = width;
    target.height = height;
}

int PhongRenderer::pickPart(const Scene& scene, int width, int height, int x, int y) {
    if (!mesh_ || x < 0 || y < 0 || x >= width || y >= height) return -1;
    ensurePassTarget(pickTarget_, width, height, GL_R32I);
    const Frame f = frameFor(scene, RenderTarget{pickTarget_.framebuffer.id(), 0, 0, width, height, 0});
    glBindFramebuffer(GL_FRAMEBUFFER, pickTarget_.framebuffer.id());
    glViewport(0, 0, width, height);
    // Only the pixel asked about is rasterised; the triangles cover it as they do in draw().
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, 1, 1);
    const GLint none[4] = {-1, 0, 0, 0};
    glClearBufferiv(GL_COLOR, 0, none);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    setCulling(scene);
    partIdProgram().program->use();
    const glm::mat4 mvp = f.projection * f.modelView;
    glUniformMatrix4fv(partIdProgram().modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        glUniform1i(partIdProgram().part, static_cast<GLint>(i));
        mesh_.drawRange(parts_[i].firstIndex, parts_[i].indexCount);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    GLint part = -1;
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(x, y, 1, 1, GL_RED_INTEGER, GL_INT, &part);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return part >= 0 && static_cast<std::size_t>(part) < parts_.size() ? part : -1;
}

void PhongRenderer::drawGBuffer(const Frame& f) {
    gbufferProgram().program->use();
    glUniformMatrix4fv(gbufferProgram().modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(gbufferProgram().projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(gbufferProgram().normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    drawParts(gbufferProgram().materialIndex);
}

PhongRenderer::Frame PhongRenderer::drawSurfaces(const Scene& scene, int width, int height, const int* pixel) {
    const Frame f = frameFor(scene, RenderTarget{gbuffer_.framebuffer(), 0, 0, width, height, 0});
    gbuffer_.ensureSize(width, height);
    gbuffer_.bind();
    glViewport(0, 0, width, height);
    if (pixel) { // only the pixel asked about is rasterised
        glEnable(GL_SCISSOR_TEST);
        glScissor(pixel[0], pixel[1], 1, 1);
    }
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    setCulling(scene);
    drawGBuffer(f);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    return f;
}

glm::vec3 PhongRenderer::worldPointAt(const Frame& f, const glm::mat4& worldFromEye, int x, int y, float depth) {
    const glm::vec4 ndc((static_cast<float>(x) + 0.5f) / static_cast<float>(f.target.width) * 2.0f - 1.0f,
                        (static_cast<float>(y) + 0.5f) / static_cast<float>(f.target.height) * 2.0f - 1.0f,
                        depth * 2.0f - 1.0f, 1.0f);
    const glm::vec4 eye = f.inverseProjection * ndc;
    return glm::vec3(worldFromEye * glm::vec4(glm::vec3(eye) / eye.w, 1.0f));
}

std::optional<PhongRenderer::SurfaceProbe> PhongRenderer::probe(const Scene& scene, int width, int height, int x, int y) {
    if (!mesh_ || x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
    const int pixel[2] = {x, y};
    const Frame f = drawSurfaces(scene, width, height, pixel);
    float depth = 1.0f;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    float normal[4] = {0, 0, 0, 0};
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, normal);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (depth >= 1.0f) return std::nullopt; // cleared: nothing drawn there
    const int part = pickPart(scene, width, height, x, y);
    return SurfaceProbe{worldPointAt(f, glm::inverse(f.view), x, y, depth),
                        glm::normalize(f.eyeToWorld * glm::vec3(normal[0], normal[1], normal[2])), part};
}

std::vector<PhongRenderer::SurfacePixel> PhongRenderer::readSurfaces(const Scene& scene, int width, int height) {
    std::vector<SurfacePixel> pixels;
    if (!mesh_ || width <= 0 || height <= 0) return pixels;
    uploadMaterials(scene); // the part-to-material table the G-buffer pass writes from
    const Frame f = drawSurfaces(scene, width, height, nullptr);
    const auto count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> depth(count), normals(count * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, normals.data());
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const glm::mat4 worldFromEye = glm::inverse(f.view);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
            if (depth[i] >= 1.0f) continue;
            const glm::vec3 n(normals[i * 4], normals[i * 4 + 1], normals[i * 4 + 2]);
            pixels.push_back({x, height - 1 - y, worldPointAt(f, worldFromEye, x, y, depth[i]), glm::normalize(f.eyeToWorld * n),
                              static_cast<int>(normals[i * 4 + 3])});
        }
    return pixels;
}

void PhongRenderer::drawOutline(const Frame& f, int part, float width) {
    const RenderTarget& t = f.target;
    // 1. The part's silhouette, alone, into the mask.
    ensurePassTarget(maskTarget_, t.width, t.height, GL_R8);
    glBindFramebuffer(GL_FRAMEBUFFER, maskTarget_.framebuffer.id());
    glViewport(0, 0, t.width, t.height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    flatProgram().program->use();
    const glm::mat4 mvp = f.projection * f.modelView;
    glUniformMatrix4fv(flatProgram().modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform4f(flatProgram().colour, 1.0f, 1.0f, 1.0f, 1.0f);
    const MeshPart& p = parts_[static_cast<std::size_t>(part)];
    mesh_.drawRange(p.firstIndex, p.indexCount);
    // 2. A band around it, over everything in the target.
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    glViewport(t.x, t.y, t.width, t.height);
    glDisable(GL_DEPTH_TEST);
    outlineProgram().program->use();
    glUniform4f(outlineProgram().viewport, static_cast<float>(t.x), static_cast<float>(t.y), static_cast<float>(t.width),
                static_cast<float>(t.height));
    glUniform1f(outlineProgram().radius, std::max(1.0f, width));
    glUniform4f(outlineProgram().colour, 1.0f, 0.62f, 0.15f, 1.0f);
    glUniform1i(outlineProgram().mask, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, maskTarget_.colour.id());
    glBindVertexArray(emptyVertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glEnable(GL_DEPTH_TEST);
}

void PhongRenderer::drawWireframe(const glm::mat4& modelViewProjection) {
    flatProgram().program->use();
    glUniformMatrix4fv(flatProgram().modelViewProjection, 1, GL_FALSE, glm::value_ptr(modelViewProjection));
    glUniform4f(flatProgram().colour, 0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f); // lines win the depth test against their own faces
    glDepthFunc(GL_LEQUAL);
    mesh_.draw();
    glDepthFunc(GL_LESS);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void PhongRenderer::drawMarkers(const Scene& scene, const glm::mat4& view, const glm::mat4& projection, int highlighted,
                                int hovered) {
    flatProgram().program->use();
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const PointLight& light = scene.lights[i];
        const bool selected = static_cast<int>(i) == highlighted, underMouse = static_cast<int>(i) == hovered;
        const bool emphasised = selected;
        const float radius = selected || underMouse ? kLightMarkerEmphasisedRadius : kLightMarkerRadius;
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), light.position), glm::vec3(radius));
        glUniformMatrix4fv(flatProgram().modelViewProjection, 1, GL_FALSE, glm::value_ptr(projection * view * model));
        const glm::vec3 c = light.enabled ? glm::clamp(glm::max(light.ld, light.ls), 0.0f, 1.0f) : glm::vec3(0.35f);
        if (emphasised) {
            glUniform4f(flatProgram().colour, 1.0f, 0.8f, 0.2f, 1.0f);
        } else if (underMouse) { // lighter: it would be picked
            glUniform4f(flatProgram().colour, 0.5f + 0.5f * c.r, 0.5f + 0.5f * c.g, 0.5f + 0.5f * c.b, 1.0f);
        } else {
            glUniform4f(flatProgram().colour, c.r, c.g, c.b, 1.0f);
        }
        markerMesh_.draw();
    }
}

} // namespace phong
