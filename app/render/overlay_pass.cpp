#include "overlay_pass.h"

#include "phong/core/light.h"

#include <algorithm>
#include <array>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {

namespace {
constexpr std::size_t kLineCapacity = kMaxGuideLineEnds * static_cast<std::size_t>(kMaxLights);
constexpr float kAimHandleScale = 0.7f; // a spot's aim handle beside its position's marker
// A marker is a gizmo, not part of the scene: the model shows through it, so a light placed in
// front of the model hides nothing. The one under the mouse or selected is the most solid.
constexpr float kMarkerOpacity = 0.7f;
constexpr float kEmphasisedMarkerOpacity = 0.85f;
} // namespace

OverlayPass::OverlayPass(ShaderSource source)
    : source_(std::move(source)), markerMesh_(makeSphere(16, 8)), emptyVertexArray_(gl::VertexArray::create()),
      lineBuffer_(gl::Buffer::create()), lineVertexArray_(gl::VertexArray::create()) {
    lineEnds_.reserve(kLineCapacity);
    glBindVertexArray(lineVertexArray_.id());
    glBindBuffer(GL_ARRAY_BUFFER, lineBuffer_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(kLineCapacity * sizeof(glm::vec3)), nullptr, GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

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
    model.drawAllTriangles();
    glDepthFunc(GL_LESS);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void OverlayPass::drawMarkers(const Scene& scene, const RenderFrame& f, int highlighted, int hovered) {
    const FlatProgram& fp = flat();
    fp.program->use();
    const glm::mat4 viewProjection = f.projection * f.view;
    // Each light's colour: its own, lighter under the mouse (it would be picked), amber selected.
    const auto setColour = [&](std::size_t i, bool translucent) {
        const Light& light = scene.lights[i];
        const glm::vec3 c = light.enabled ? glm::clamp(glm::max(light.ld, light.ls), 0.0f, 1.0f) : glm::vec3(0.35f);
        if (static_cast<int>(i) == highlighted) {
            glUniform4f(fp.colour, 1.0f, 0.8f, 0.2f, translucent ? kEmphasisedMarkerOpacity : 1.0f);
        } else if (static_cast<int>(i) == hovered) {
            glUniform4f(fp.colour, 0.5f + 0.5f * c.r, 0.5f + 0.5f * c.g, 0.5f + 0.5f * c.b, translucent ? kEmphasisedMarkerOpacity : 1.0f);
        } else {
            glUniform4f(fp.colour, c.r, c.g, c.b, translucent ? kMarkerOpacity : 1.0f);
        }
    };
    const auto drawSphere = [&](glm::vec3 at, float radius) {
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(radius));
        glUniformMatrix4fv(fp.modelViewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection * model));
        markerMesh_.draw();
    };
    // Front faces only (a blended sphere's back would darken it twice); the target's alpha stays.
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const bool emphasised = static_cast<int>(i) == highlighted || static_cast<int>(i) == hovered;
        const float radius = emphasised ? kLightMarkerEmphasisedRadius : kLightMarkerRadius;
        if (!hasViewportMarker(light)) continue;
        setColour(i, true);
        drawSphere(lightMarkerPosition(light, scene.camera), radius);
    }
    // The aim handles and the guide lines are drawn over the model, as a gizmo is: a spot aimed
    // at the model has its handle inside it, where it must still be seen to be grabbed.
    glDisable(GL_DEPTH_TEST);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (light.kind != LightKind::Spot || !hasViewportMarker(light)) continue;
        const bool emphasised = static_cast<int>(i) == highlighted || static_cast<int>(i) == hovered;
        setColour(i, true);
        drawSphere(spotAimPosition(light, scene.camera), (emphasised ? kLightMarkerEmphasisedRadius : kLightMarkerRadius) * kAimHandleScale);
    }
    // The arrows and cones, one upload for every light, then a draw per light in its colour.
    lineEnds_.clear(); // within the capacity reserved: no allocation
    std::array<std::size_t, kMaxLights + 1> firstEnd{};
    for (std::size_t i = 0; i < scene.lights.size() && i < static_cast<std::size_t>(kMaxLights); ++i) {
        firstEnd[i] = lineEnds_.size();
        if (hasViewportMarker(scene.lights[i])) lightGuideLines(scene.lights[i], scene.camera, lineEnds_);
        firstEnd[i + 1] = lineEnds_.size();
    }
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    if (lineEnds_.empty()) {
        glEnable(GL_DEPTH_TEST);
        return;
    }
    glBindBuffer(GL_ARRAY_BUFFER, lineBuffer_.id());
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(lineEnds_.size() * sizeof(glm::vec3)), lineEnds_.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUniformMatrix4fv(fp.modelViewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
    glBindVertexArray(lineVertexArray_.id());
    for (std::size_t i = 0; i < scene.lights.size() && i < static_cast<std::size_t>(kMaxLights); ++i) {
        if (firstEnd[i + 1] == firstEnd[i]) continue;
        setColour(i, false);
        glDrawArrays(GL_LINES, static_cast<GLint>(firstEnd[i]), static_cast<GLsizei>(firstEnd[i + 1] - firstEnd[i]));
    }
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

} // namespace phong
