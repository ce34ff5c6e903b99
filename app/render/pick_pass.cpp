#include "pick_pass.h"

#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {

PickPass::Program PickPass::build() const {
    const std::vector<std::string> vertexFiles = {"flat.vert"};
    const std::vector<std::string> fragmentFiles = {"part_id.frag"};
    Program p;
    p.program = std::make_unique<ShaderProgram>("part id program", source_.compose({}, vertexFiles),
                                                source_.compose({}, fragmentFiles), vertexFiles, fragmentFiles);
    p.modelViewProjection = p.program->uniform("uModelViewProjection");
    p.part = p.program->uniform("uPart");
    return p;
}

const PickPass::Program& PickPass::program() {
    if (!program_.program) program_ = build();
    return program_;
}

void PickPass::reload() {
    if (program_.program) program_ = build();
}

int PickPass::pick(const Scene& scene, const RenderFrame& f, const DrawnModel& model, int x, int y) {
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
    const Program& p = program();
    p.program->use();
    const glm::mat4 mvp = f.projection * f.modelView;
    glUniformMatrix4fv(p.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    const auto& parts = model.parts();
    for (std::size_t i = 0; i < parts.size(); ++i) {
        glUniform1i(p.part, static_cast<GLint>(i));
        model.drawPart(i);
    }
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
