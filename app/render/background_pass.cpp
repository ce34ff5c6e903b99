#include "background_pass.h"

#include "lighting_pass.h"
#include "scene_uniforms.h"
#include "shadow_pass.h"

#include "phong/core/display.h"
#include "phong/core/reference.h"
#include "phong/core/shadow_catcher.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

const std::vector<std::string> kVertexFiles = {"fullscreen.vert"};
const std::vector<std::string> kFragmentFiles = {"fragment_common.glsl", "display.glsl", "background.frag"};
const std::vector<std::string> kCatcherFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "display.glsl", "background.frag"};

} // namespace

int BackgroundPass::Variant::key() const {
    int k = srgb ? 1 : 0;
    k = k * 2 + (image ? 1 : 0);
    k = k * 2 + (catcher ? 1 : 0);
    k = k * 3 + static_cast<int>(attenuation);
    k = k * 2 + (generalLights ? 1 : 0);
    k = k * 2 + (shadows ? 1 : 0);
    return k * 2 + (environment ? 1 : 0);
}

BackgroundPass::Program BackgroundPass::build(const Variant& v) const {
    std::vector<std::string> defines;
    if (v.catcher) {
        defines = lightSourceDefines(v.attenuation, v.generalLights, v.shadows, v.environment);
        defines.emplace_back("SHADOW_CATCHER");
    }
    if (v.image) defines.emplace_back("ENVIRONMENT_BACKGROUND");
    if (v.srgb) defines.emplace_back("SRGB_OUTPUT");
    const std::vector<std::string>& fragmentFiles = v.catcher ? kCatcherFragmentFiles : kFragmentFiles;
    const std::string label = std::string("background program (") + (v.srgb ? "srgb" : "linear") +
                              (v.image ? ", environment" : ", colour") + (v.catcher ? ", shadow catcher" : "") +
                              (v.shadows ? ", shadows" : "") + ")";
    Program p;
    p.variant = v;
    p.program = std::make_unique<ShaderProgram>(label, source_.compose(defines, kVertexFiles), source_.compose(defines, fragmentFiles),
                                                kVertexFiles, fragmentFiles);
    const ShaderProgram& s = *p.program;
    p.inverseProjection = s.uniform("uInverseProjection");
    p.viewport = s.uniform("uViewport");
    p.fromEye = s.uniform("uBackgroundFromEye");
    p.layer = s.uniform("uLayer");
    p.intensity = s.uniform("uIntensity");
    p.exposureScale = s.uniform("uExposureScale");
    p.toneMap = s.uniform("uToneMap");
    p.linearRadiance = s.uniform("uLinearRadiance");
    p.background = s.uniform("uBackground");
    p.ground = s.uniform("uGroundEye");
    p.diffuseScale = s.uniform("uDiffuseScale");
    p.lightCount = s.uniform("uLightCount");
    p.ambient = s.uniform("uAmbient");
    p.fatt = s.uniform("uFatt");
    p.attenuationC = s.uniform("uAttenuationC");
    p.environmentFromEye = s.uniform("uEnvironmentFromEye");
    p.environmentFactor = s.uniform("uEnvironmentFactor");
    s.use();
    glUniform1i(s.uniform("uBackgroundImage"), kEnvironmentUnit);
    glUniform1i(s.uniform("uEnvironment"), kEnvironmentUnit);
    glUniform1i(s.uniform("uHorizon"), kHorizonUnit);
    glUniform1i(s.uniform("uShadowMaps"), kShadowMapUnit);
    glUseProgram(0);
    const GLuint lights = glGetUniformBlockIndex(s.id(), "Lights");
    if (lights != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), lights, kLightsBinding);
    const GLuint shadows = glGetUniformBlockIndex(s.id(), "Shadows");
    if (shadows != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), shadows, kShadowsBinding);
    return p;
}

const BackgroundPass::Program& BackgroundPass::programFor(const Variant& v) {
    auto it = programs_.find(v.key());
    if (it == programs_.end()) it = programs_.emplace(v.key(), build(v)).first;
    return it->second;
}

void BackgroundPass::draw(const Scene& scene, const RenderFrame& f, const DrawnModel& model) {
    Variant v;
    v.srgb = scene.output == OutputEncoding::Srgb;
    v.image = f.environment && scene.environment.background != EnvironmentBackground::Color;
    // The ground in eye space, there only while the eye is above it (w > 0) and the view shows light.
    const glm::vec3 up = glm::normalize(glm::mat3(f.view) * glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::vec3 groundPoint = glm::vec3(f.view * glm::vec4(0.0f, groundHeight(model.bounds(), scene.transform.matrix() * model.normalization()), 0.0f, 1.0f));
    const glm::vec4 ground(up, -glm::dot(up, groundPoint));
    v.catcher = scene.shadowCatcher && scene.view == DebugView::Full && ground.w > 0.0f;
    if (!v.image && !v.catcher) return; // the clear's colour is all there is behind the model
    if (v.catcher) {
        v.attenuation = f.generalLights ? AttenuationMode::None : scene.attenuation.mode;
        v.generalLights = f.generalLights;
        v.shadows = f.shadowedLights > 0;
        v.environment = f.environment;
    }
    const Program& p = programFor(v);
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
    glUniform1i(p.linearRadiance, f.linearRadiance ? 1 : 0);
    glUniform3fv(p.background, 1, glm::value_ptr(scene.background));
    if (v.catcher) {
        // The ground's light as the lighting pass lights a surface (its uniforms, its solo rule).
        glUniform4fv(p.ground, 1, glm::value_ptr(ground));
        glUniform1f(p.diffuseScale, lobeScale(scene.normalizeEnergy, scene.shading, 1.0f).diffuse);
        glUniform1i(p.lightCount, f.lightCount);
        const glm::vec3 ambient = f.soloLight >= 0 ? glm::vec3(0.0f) : scene.ambient;
        glUniform3fv(p.ambient, 1, glm::value_ptr(ambient));
        glUniform1f(p.fatt, scene.attenuation.Fatt);
        glUniform3f(p.attenuationC, scene.attenuation.c0, scene.attenuation.c1, scene.attenuation.c2);
        glUniformMatrix3fv(p.environmentFromEye, 1, GL_FALSE, glm::value_ptr(fromEye));
        glUniform1f(p.environmentFactor, f.soloLight >= 0 ? 0.0f : environmentFactor(scene));
    }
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
    // Build the replacements first: a typo in a shader must not leave the pass without programs.
    std::map<int, Program> rebuilt;
    for (const auto& entry : programs_) rebuilt.emplace(entry.first, build(entry.second.variant));
    programs_ = std::move(rebuilt);
}

} // namespace phong
