#include "phong_renderer.h"

#include "render_error.h"

#include "phong/core/reference.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

constexpr GLuint kLightsBinding = 0;
const std::vector<std::string> kPhongVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kPhongFragmentFiles = {"lighting.glsl", "phong.frag"};

int variantKey(ShadingModel s, DebugView v, OutputEncoding o) {
    return static_cast<int>(s) * 100 + static_cast<int>(v) * 10 + static_cast<int>(o);
}

std::vector<std::string> variantDefines(ShadingModel shading, DebugView view, OutputEncoding output) {
    std::vector<std::string> d = {"MAX_LIGHTS " + std::to_string(kMaxLights)};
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

void setVec3(GLint location, glm::vec3 v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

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
    phongProgramFor(defaultScene()); // compile the default variant now, not on the first frame
}

PhongRenderer::PhongProgram PhongRenderer::buildPhongProgram(ShadingModel shading, DebugView view,
                                                             OutputEncoding output) const {
    const std::vector<std::string> defines = variantDefines(shading, view, output);
    const std::string label = "phong program (" + std::string(toString(shading)) + ", " + std::string(toString(view)) +
                              ", " + std::string(toString(output)) + ")";
    PhongProgram p;
    p.program = std::make_unique<ShaderProgram>(label, source_.compose(defines, kPhongVertexFiles),
                                                source_.compose(defines, kPhongFragmentFiles), kPhongVertexFiles,
                                                kPhongFragmentFiles);
    const ShaderProgram& s = *p.program;
    p.modelView = s.uniform("uModelView");
    p.projection = s.uniform("uProjection");
    p.normalMatrix = s.uniform("uNormalMatrix");
    p.eyeToWorld = s.uniform("uEyeToWorld");
    p.lightCount = s.uniform("uLightCount");
    p.ambient = s.uniform("uAmbient");
    p.oa = s.uniform("uOa");
    p.od = s.uniform("uOd");
    p.os = s.uniform("uOs");
    p.ka = s.uniform("uKa");
    p.kd = s.uniform("uKd");
    p.ks = s.uniform("uKs");
    p.shininess = s.uniform("uShininess");
    p.attenuationMode = s.uniform("uAttenuationMode");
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

const PhongRenderer::PhongProgram& PhongRenderer::phongProgramFor(const Scene& scene) {
    const int key = variantKey(scene.shading, scene.view, scene.output);
    auto it = phongPrograms_.find(key);
    if (it == phongPrograms_.end()) {
        it = phongPrograms_.emplace(key, buildPhongProgram(scene.shading, scene.view, scene.output)).first;
        ++programsCompiled_;
    }
    return it->second;
}

void PhongRenderer::reloadShaders() {
    // Build the replacements first: a typo in a shader must not leave the renderer without programs.
    FlatProgram flat = buildFlatProgram();
    std::map<int, PhongProgram> rebuilt;
    for (const auto& [key, program] : phongPrograms_) {
        const auto shading = static_cast<ShadingModel>(key / 100);
        const auto view = static_cast<DebugView>((key / 10) % 10);
        const auto output = static_cast<OutputEncoding>(key % 10);
        rebuilt.emplace(key, buildPhongProgram(shading, view, output));
        ++programsCompiled_;
    }
    flat_ = std::move(flat);
    phongPrograms_ = std::move(rebuilt);
}

void PhongRenderer::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    mesh_ = GpuMesh(mesh);
    normalization_ = normalization;
}

void PhongRenderer::draw(const Scene& scene, int width, int height, const DrawOptions& options) {
    glViewport(0, 0, width, height);
    const glm::vec3 background = encodeOutput(scene.output, scene.background);
    glClearColor(background.r, background.g, background.b, 1.0f);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE); // two-sided: open meshes show their inside
    glDisable(GL_BLEND);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!mesh_) return;

    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    const glm::mat4 view = scene.camera.view();
    const glm::mat4 projection = scene.camera.projection(aspect);
    const glm::mat4 modelView = view * scene.transform.matrix() * normalization_;
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(modelView));
    const glm::mat3 eyeToWorld = glm::transpose(glm::mat3(view)); // the view is rigid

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

    const PhongProgram& p = phongProgramFor(scene);
    const Material& m = scene.material;
    p.program->use();
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
    glUniformMatrix3fv(p.eyeToWorld, 1, GL_FALSE, glm::value_ptr(eyeToWorld));
    glUniform1i(p.lightCount, lightCount);
    setVec3(p.ambient, scene.ambient);
    setVec3(p.oa, m.Oa);
    setVec3(p.od, m.Od);
    setVec3(p.os, m.Os);
    glUniform1f(p.ka, m.ka);
    glUniform1f(p.kd, m.kd);
    glUniform1f(p.ks, m.ks);
    glUniform1f(p.shininess, m.n);
    glUniform1i(p.attenuationMode, static_cast<int>(scene.attenuation.mode));
    glUniform1f(p.fatt, scene.attenuation.Fatt);
    glUniform3f(p.attenuationC, scene.attenuation.c0, scene.attenuation.c1, scene.attenuation.c2);
    mesh_.draw();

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
