#include "gbuffer_pass.h"

#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

const std::vector<std::string> kVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kFragmentFiles = {"gbuffer.frag"};
const std::vector<std::string> kTexturedVertexFiles = {"lighting.glsl", "texture_maps.glsl", "phong.vert"};
const std::vector<std::string> kTexturedFragmentFiles = {"lighting.glsl", "texture_maps.glsl", "gbuffer.frag"};

} // namespace

GBufferPass::Program GBufferPass::build(bool textured) const {
    const std::vector<std::string> defines = geometryDefines(textured);
    const auto& vertexFiles = textured ? kTexturedVertexFiles : kVertexFiles;
    const auto& fragmentFiles = textured ? kTexturedFragmentFiles : kFragmentFiles;
    Program p;
    p.program = std::make_unique<ShaderProgram>(textured ? "textured G-buffer program" : "G-buffer program",
                                                source_.compose(defines, vertexFiles), source_.compose(defines, fragmentFiles),
                                                vertexFiles, fragmentFiles);
    p.modelView = p.program->uniform("uModelView");
    p.projection = p.program->uniform("uProjection");
    p.normalMatrix = p.program->uniform("uNormalMatrix");
    p.materialIndex = p.program->uniform("uMaterialIndex");
    if (textured) p.maps = MapUniforms::of(p.program->id());
    return p;
}

const GBufferPass::Program& GBufferPass::program(bool textured) {
    return programs_.get(textured, [this](bool t) { return build(t); });
}

void GBufferPass::reload() {
    programs_.rebuild([this](bool t) { return build(t); });
}

void GBufferPass::draw(const Scene& scene, const RenderFrame& f, const DrawnModel& model, const SceneTextures& textures,
                       bool textured, const int* pixel) {
    // Only depth needs clearing: the lighting pass reads normals where the depth says a surface is.
    gbuffer_.ensureSize(f.target.width, f.target.height, textured, model.hasSecondTexCoords());
    gbuffer_.bind(textured, pixel != nullptr);
    if (pixel) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(pixel[0], pixel[1], 1, 1);
    }
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    model.setCulling(scene);
    const Program& p = program(textured);
    p.program->use();
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    textures.drawOpaqueParts(model, p.materialIndex, textured ? &p.maps : nullptr);
    glDisable(GL_SCISSOR_TEST);
}

} // namespace phong
