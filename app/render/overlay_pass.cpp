#include "overlay_pass.h"

#include "phong/core/light.h"

#include <algorithm>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {

OverlayPass::OverlayPass(ShaderSource source)
    : source_(std::move(source)), markerMesh_(makeSphere(16, 8)), emptyVertexArray_(gl::VertexArray::create()) {}

OverlayPass::FlatProgram OverlayPass::buildFlat() const {
    const std::vector<std::string> vertexFiles = {"flat.vert"}, fragmentFiles = {"flat.frag"};
    FlatProgram f;
    f.program = std::make_unique<ShaderProgram>("flat program", source_.compose({}, vertexFiles),
                                                source_.compose({}, fragmentFiles), vertexFiles, fragmentFiles);
    f.modelViewProjection = f.program->uniform("uModelViewProjection");
    f.colour = f.program->uniform("uColour");
    return f;
}

OverlayPass::OutlineProgram OverlayPass::buildOutline() const {
    const std::vector<std::string> vertexFiles = {"fullscreen.vert"}, fragmentFiles = {"outline.frag"};
    OutlineProgram p;
    p.program = std::make_unique<ShaderProgram>("outline program", source_.compose({}, vertexFiles),
                                                source_.compose({}, fragmentFiles), vertexFiles, fragmentFiles);
    p.viewport = p.program->uniform("uViewport");
    p.radius = p.program->uniform("uRadius");
    p.colour = p.program->uniform("uColour");
    p.mask = p.program->uniform("uMask");
    return p;
}

const OverlayPass::FlatProgram& OverlayPass::flat() {
    if (!flat_.program) flat_ = buildFlat();
    return flat_;
}

const OverlayPass::OutlineProgram& OverlayPass::outline() {
    if (!outline_.program) outline_ = buildOutline();
    return outline_;
}

void OverlayPass::reload() {
    // Both replacements first: a typo in one must leave the old pair drawing.
    FlatProgram flat = flat_.program ? buildFlat() : FlatProgram{};
    OutlineProgram outline = outline_.program ? buildOutline() : OutlineProgram{};
    flat_ = std::move(flat);
    outline_ = std::move(outline);
}

void OverlayPass::drawOutline(const RenderFrame& f, const DrawnModel& model, int part, float width) {
    const RenderTarget& t = f.target;
    // 1. The part's silhouette, alone, into the mask.
    mask_.ensure(t.width, t.height, GL_R8);
    glBindFramebuffer(GL_FRAMEBUFFER, mask_.framebuffer.id());
    glViewport(0, 0, t.width, t.height);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const FlatProgram& fp = flat();
    fp.program->use();
    const glm::mat4 mvp = f.projection * f.modelView;
    glUniformMatrix4fv(fp.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform4f(fp.colour, 1.0f, 1.0f, 1.0f, 1.0f);
    model.drawPart(static_cast<std::size_t>(part));
    // 2. A band around it, over everything in the target.
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    glViewport(t.x, t.y, t.width, t.height);
    glDisable(GL_DEPTH_TEST);
    const OutlineProgram& op = outline();
    op.program->use();
    glUniform4f(op.viewport, static_cast<float>(t.x), static_cast<float>(t.y), static_cast<float>(t.width),
                static_cast<float>(t.height));
    glUniform1f(op.radius, std::max(1.0f, width));
    glUniform4f(op.colour, 1.0f, 0.62f, 0.15f, 1.0f);
    glUniform1i(op.mask, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, mask_.colour.id());
    glBindVertexArray(emptyVertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glEnable(GL_DEPTH_TEST);
}

void OverlayPass::drawWireframe(const RenderFrame& f, const DrawnModel& model) {
    const FlatProgram& fp = flat();
    fp.program->use();
    const glm::mat4 mvp = f.projection * f.modelView;
    glUniformMatrix4fv(fp.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform4f(fp.colour, 0.05f, 0.05f, 0.05f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f); // lines win the depth test against their own faces
    glDepthFunc(GL_LEQUAL);
    model.mesh().draw();
    glDepthFunc(GL_LESS);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void OverlayPass::drawMarkers(const Scene& scene, const RenderFrame& f, int highlighted, int hovered) {
    const FlatProgram& fp = flat();
    fp.program->use();
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const bool selected = static_cast<int>(i) == highlighted, underMouse = static_cast<int>(i) == hovered;
        const float radius = selected || underMouse ? kLightMarkerEmphasisedRadius : kLightMarkerRadius;
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), lightMarkerPosition(light, scene.camera)), glm::vec3(radius));
        glUniformMatrix4fv(fp.modelViewProjection, 1, GL_FALSE, glm::value_ptr(f.projection * f.view * model));
        const glm::vec3 c = light.enabled ? glm::clamp(glm::max(light.ld, light.ls), 0.0f, 1.0f) : glm::vec3(0.35f);
        if (selected) {
            glUniform4f(fp.colour, 1.0f, 0.8f, 0.2f, 1.0f);
        } else if (underMouse) { // lighter: it would be picked
            glUniform4f(fp.colour, 0.5f + 0.5f * c.r, 0.5f + 0.5f * c.g, 0.5f + 0.5f * c.b, 1.0f);
        } else {
            glUniform4f(fp.colour, c.r, c.g, c.b, 1.0f);
        }
        markerMesh_.draw();
    }
}

} // namespace phong
