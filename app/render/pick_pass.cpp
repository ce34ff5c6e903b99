#include "pick_pass.h"

#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {

PickPass::Program PickPass::build(bool textured) const {
    // Textured: the lighting programs' vertex stage, for the texture coordinates.
    const std::vector<std::string> vertexFiles =
        textured ? std::vector<std::string>{"lighting.glsl", "texture_maps.glsl", "phong.vert"} : std::vector<std::string>{"flat.vert"};
    const std::vector<std::string> fragmentFiles =
        textured ? std::vector<std::string>{"lighting.glsl", "texture_maps.glsl", "part_id.frag"} : std::vector<std::string>{"part_id.frag"};
    // The plain program (flat.vert) needs no defines.
    const std::vector<std::string> defines = textured ? geometryDefines(true) : std::vector<std::string>{};
    Program p;
    p.program = std::make_unique<ShaderProgram>(textured ? "textured part id program" : "part id program",
                                                source_.compose(defines, vertexFiles), source_.compose(defines, fragmentFiles),
                                                vertexFiles, fragmentFiles);
    p.modelViewProjection = p.program->uniform("uModelViewProjection");
    p.part = p.program->uniform("uPart");
    p.modelView = p.program->uniform("uModelView");
    p.projection = p.program->uniform("uProjection");
    p.normalMatrix = p.program->uniform("uNormalMatrix");
    if (textured) p.maps = MapUniforms::of(p.program->id());
    return p;
}

const PickPass::Program& PickPass::program(bool textured) {
    return programs_.get(textured, [this](bool t) { return build(t); });
}

void PickPass::reload() {
    programs_.rebuild([this](bool t) { return build(t); });
}

int PickPass::pick(const Scene& scene, const RenderFrame& f, const DrawnModel& model, int x, int y,
                   const SceneTextures& textures, bool textured) {
    const int width = f.target.width, height = f.target.height;
    target_.ensure(width, height, GL_R32I);
    glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer.id());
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
    model.setCulling(scene);
    const Program& p = program(textured);
    p.program->use();
    const glm::mat4 mvp = f.projection * f.modelView;
    glUniformMatrix4fv(p.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    const auto& parts = model.parts();
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const int material = model.partMaterials()[i];
        if (textures.hidden(material)) continue;
        glUniform1i(p.part, static_cast<GLint>(i));
        if (textured) textures.bind(material, p.maps); // blended parts are picked: they show
        model.drawPart(i);
    }
    if (textured) textures.unbind();
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    GLint part = -1;
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(x, y, 1, 1, GL_RED_INTEGER, GL_INT, &part);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return part >= 0 && static_cast<std::size_t>(part) < parts.size() ? part : -1;
}

} // namespace phong
