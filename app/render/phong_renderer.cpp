#include "phong_renderer.h"

#include "render_error.h"

#include "phong/core/reference.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <algorithm>
#include <string>
#include <vector>

namespace phong {
namespace {

constexpr GLuint kLightsBinding = 0;
const std::vector<std::string> kPhongVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kPhongFragmentFiles = {"lighting.glsl", "phong.frag"};

void setVec3(GLint location, glm::vec3 v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

} // namespace

int PhongRenderer::Variant::key() const {
    int k = static_cast<int>(shading);
    k = k * 5 + static_cast<int>(view);
    k = k * 2 + static_cast<int>(output);
    k = k * 3 + static_cast<int>(attenuation);
    return k * (kMaxLights + 1) + lightCount;
}

namespace {

std::vector<std::string> variantDefines(ShadingModel shading, DebugView view, OutputEncoding output,
                                        AttenuationMode attenuation, int lightCount) {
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
    flat_ = buildFlatProgram();
    markerMesh_ = GpuMesh(makeSphere(16, 8));
    const Scene defaults = defaultScene(); // compile the default scene's variant now, not on the first frame
    phongProgramFor(Variant{defaults.shading, defaults.view, defaults.output, defaults.attenuation.mode,
                            enabledLights(defaults)});
}

PhongRenderer::PhongProgram PhongRenderer::buildPhongProgram(const Variant& v) const {
    const std::vector<std::string> defines = variantDefines(v.shading, v.view, v.output, v.attenuation, v.lightCount);
    const std::string label = "phong program (" + std::string(toString(v.shading)) + ", " + std::string(toString(v.view)) +
                              ", " + std::string(toString(v.output)) + ", attenuation " +
                              std::string(toString(v.attenuation)) + ", " + std::to_string(v.lightCount) + " lights)";
    PhongProgram p;
    p.variant = v;
    p.program = std::make_unique<ShaderProgram>(label, source_.compose(defines, kPhongVertexFiles),
                                                source_.compose(defines, kPhongFragmentFiles), kPhongVertexFiles,
                                                kPhongFragmentFiles);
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
    const GLuint block = glGetUniformBlockIndex(s.id(), "Lights");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), block, kLightsBinding);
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

const PhongRenderer::PhongProgram& PhongRenderer::phongProgramFor(const Variant& variant) {
    const int key = variant.key();
    auto it = phongPrograms_.find(key);
    if (it == phongPrograms_.end()) {
        it = phongPrograms_.emplace(key, buildPhongProgram(variant)).first;
        ++programsCompiled_;
    }
    return it->second;
}

void PhongRenderer::reloadShaders() {
    // Build the replacements first: a typo in a shader must not leave the renderer without programs.
    FlatProgram flat = buildFlatProgram();
    std::map<int, PhongProgram> rebuilt;
    for (const auto& [key, program] : phongPrograms_) {
        rebuilt.emplace(key, buildPhongProgram(program.variant));
        ++programsCompiled_;
    }
    flat_ = std::move(flat);
    phongPrograms_ = std::move(rebuilt);
}

void PhongRenderer::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    mesh_ = GpuMesh(mesh);
    normalization_ = normalization;
    // Culling is safe only where no back face can show; a mirroring normalization would flip it.
    cullBackFaces_ = mesh.closedOutward && glm::determinant(glm::mat3(normalization)) > 0.0f;
}

void PhongRenderer::draw(const Scene& scene, int width, int height, const DrawOptions& options) {
    glViewport(0, 0, width, height);
    const glm::vec3 background = encodeOutput(scene.output, scene.background);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!mesh_) return;

    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    const glm::mat4 view = scene.camera.view();
    const glm::mat4 projection = scene.camera.projection(aspect);
    const glm::mat4 modelView = view * scene.transform.matrix() * normalization_;
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(modelView));
    const glm::mat3 eyeToWorld = glm::transpose(glm::mat3(view)); // the view is rigid
    const glm::mat4 inverseProjection = glm::inverse(projection);

    int lightCount = 0;
    for (const PointLight& light : scene.lights) {
        if (!light.enabled) continue;
        const glm::vec4 p = view * glm::vec4(light.position, 1.0f);
        lightData_[static_cast<std::size_t>(lightCount++)] = LightStd140{
            {p.x, p.y, p.z, 1.0f}, {light.ld.r, light.ld.g, light.ld.b, 0.0f}, {light.ls.r, light.ls.g, light.ls.b, 0.0f}};
    }
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_.id());
    if (lightCount > 0)
        glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(sizeof(LightStd140) * static_cast<std::size_t>(lightCount)),
                        lightData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lightBuffer_.id());

    // Open meshes are drawn two-sided (their inside shows, lit with the flipped normal); closed
    // ones cull back faces, which halves llvmpipe's triangle setup. A negative scale or a mirroring
    // transform would turn the winding inside out, so those draw two-sided too.
    const bool cull = cullBackFaces_ && glm::determinant(glm::mat3(scene.transform.matrix())) > 0.0f;
    if (cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }

    const PhongProgram& p = phongProgramFor(Variant{scene.shading, scene.view, scene.output, scene.attenuation.mode, lightCount});
    const Material& m = scene.material;
    p.program->use();
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
    glUniformMatrix3fv(p.eyeToWorld, 1, GL_FALSE, glm::value_ptr(eyeToWorld));
    glUniformMatrix4fv(p.inverseProjection, 1, GL_FALSE, glm::value_ptr(inverseProjection));
    glUniform4f(p.viewport, 0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height));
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
    mesh_.draw();

    glDisable(GL_CULL_FACE);
    if (options.wireframe) drawWireframe(projection * modelView);
    if (options.lightMarkers) drawMarkers(scene, view, projection, options.highlightedLight);
    glUseProgram(0);
}

void PhongRenderer::drawWireframe(const glm::mat4& modelViewProjection) {
    flat_.program->use();
    glUniformMatrix4fv(flat_.modelViewProjection, 1, GL_FALSE, glm::value_ptr(modelViewProjection));
    glUniform4f(flat_.colour, 0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f); // lines win the depth test against their own faces
    mesh_.draw();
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
