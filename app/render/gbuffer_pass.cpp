#include "gbuffer_pass.h"

#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

const std::vector<std::string> kVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kFragmentFiles = {"gbuffer.frag"};

} // namespace

GBufferPass::Program GBufferPass::build() const {
    const std::vector<std::string> defines = {"LIGHT_COUNT 0", "FOR_EACH_LIGHT(F)",
                                              "MATERIAL_CAPACITY " + std::to_string(kMaxMaterials)};
    Program p;
    p.program = std::make_unique<ShaderProgram>("G-buffer program", source_.compose(defines, kVertexFiles),
                                                source_.compose(defines, kFragmentFiles), kVertexFiles, kFragmentFiles);
    p.modelView = p.program->uniform("uModelView");
    p.projection = p.program->uniform("uProjection");
    p.normalMatrix = p.program->uniform("uNormalMatrix");
    p.materialIndex = p.program->uniform("uMaterialIndex");
    return p;
}

const GBufferPass::Program& GBufferPass::program() {
    if (!program_.program) program_ = build();
    return program_;
}

void GBufferPass::reload() {
    if (program_.program) program_ = build();
}

void GBufferPass::draw(const Scene& scene, const RenderFrame& f, const DrawnModel& model, const int* pixel) {
    // Only depth needs clearing: the lighting pass reads normals where the depth says a surface is.
    gbuffer_.ensureSize(f.target.width, f.target.height);
    gbuffer_.bind();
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
    const Program& p = program();
    p.program->use();
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    model.drawParts(p.materialIndex);
    glDisable(GL_SCISSOR_TEST);
}

} // namespace phong
