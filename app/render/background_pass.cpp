#include "background_pass.h"

#include "phong/core/display.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <string>
#include <vector>

namespace phong {

BackgroundPass::Program BackgroundPass::build(bool srgb) const {
    const std::vector<std::string> vertexFiles = {"fullscreen.vert"};
    const std::vector<std::string> fragmentFiles = {"fragment_common.glsl", "display.glsl", "background.frag"};
    std::vector<std::string> defines;
    if (srgb) defines.emplace_back("SRGB_OUTPUT");
    Program p;
    p.program = std::make_unique<ShaderProgram>(srgb ? "background program (srgb)" : "background program (linear)",
                                                source_.compose(defines, vertexFiles), source_.compose(defines, fragmentFiles),
                                                vertexFiles, fragmentFiles);
    const ShaderProgram& s = *p.program;
    p.inverseProjection = s.uniform("uInverseProjection");
    p.viewport = s.uniform("uViewport");
    p.fromEye = s.uniform("uEnvironmentFromEye");
    p.layer = s.uniform("uLayer");
    p.intensity = s.uniform("uIntensity");
    p.exposureScale = s.uniform("uExposureScale");
    p.toneMap = s.uniform("uToneMap");
    s.use();
    glUniform1i(s.uniform("uEnvironment"), kEnvironmentUnit);
    glUseProgram(0);
    return p;
}

void BackgroundPass::draw(const Scene& scene, const RenderFrame& f) {
    const bool srgb = scene.output == OutputEncoding::Srgb;
    const Program& p = programs_.get(srgb, [this](bool s) { return build(s); });
    p.program->use();
    const RenderTarget& t = f.target;
    glUniformMatrix4fv(p.inverseProjection, 1, GL_FALSE, glm::value_ptr(f.inverseProjection));
    glUniform4f(p.viewport, static_cast<float>(t.x), static_cast<float>(t.y), static_cast<float>(t.width), static_cast<float>(t.height));
    const glm::mat3 fromEye = unrotation(scene.environment.rotationDeg) * f.eyeToWorld;
    glUniformMatrix3fv(p.fromEye, 1, GL_FALSE, glm::value_ptr(fromEye));
    glUniform1f(p.layer, scene.environment.background == EnvironmentBackground::Blurred ? 6.0f : static_cast<float>(kEnvironmentLevels - 1));
    glUniform1f(p.intensity, scene.environment.intensity);
    glUniform1f(p.exposureScale, exposureScale(scene.exposure));
    glUniform1i(p.toneMap, static_cast<GLint>(scene.toneMap));
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(emptyVertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(0);
}

void BackgroundPass::reload() {
    programs_.rebuild([this](bool s) { return build(s); });
}

} // namespace phong
