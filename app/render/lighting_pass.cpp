#include "lighting_pass.h"

#include "phong/core/display.h"
#include "phong/core/reference.h"

#include "environment_textures.h"
#include "measured_textures.h"
#include "scene_uniforms.h"
#include "shadow_pass.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <string>
#include <vector>

namespace phong {
namespace {

const std::vector<std::string> kForwardVertexFiles = {"lighting.glsl", "phong.vert"};
const std::vector<std::string> kForwardFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "display.glsl", "phong.frag"};
const std::vector<std::string> kDeferredVertexFiles = {"fullscreen.vert"};
const std::vector<std::string> kDeferredFragmentFiles = {"lighting.glsl", "fragment_common.glsl", "display.glsl", "deferred.frag"};
const std::vector<std::string> kTexturedVertexFiles = {"lighting.glsl", "texture_maps.glsl", "phong.vert"};
const std::vector<std::string> kTexturedFragmentFiles = {"lighting.glsl", "texture_maps.glsl", "fragment_common.glsl", "display.glsl", "phong.frag"};
const std::vector<std::string> kTexturedDeferredFragmentFiles = {"lighting.glsl", "texture_maps.glsl", "fragment_common.glsl",
                                                                 "display.glsl", "deferred.frag"};
// The G-buffer's map targets sit on these units in the textured deferred program.
// The forward programs' maps (units kFirstMapUnit on, one per slot) end before the shadow maps'.
static_assert(kFirstMapUnit + static_cast<GLint>(kSampledMapSlots) <= kShadowMapUnit, "the map units run into the shadow maps'");
constexpr GLint kDiffuseMapsUnit = 2, kSpecularMapsUnit = 3, kAmbientMapsUnit = 4, kEmissionMapsUnit = 5;

std::vector<std::string> variantDefines(ShadingModel shading, DebugView view, OutputEncoding output) {
    // Every light count is one program: the loop over the lights is bounded by a uniform
    // (lighting.glsl, FOR_EACH_LIGHT). Programs unrolled per count (0, 1, 2, 4 ... 64 slots) were
    // as fast to draw but each count's first use waited for a compile (docs/speed.md).
    std::vector<std::string> d;
    if (shading == ShadingModel::BlinnPhong) d.emplace_back("BLINN_PHONG");
    if (shading == ShadingModel::Gouraud) d.emplace_back("GOURAUD");
    switch (view) {
    case DebugView::Full: break;
    case DebugView::Ambient: d.emplace_back("VIEW_AMBIENT"); break;
    case DebugView::Diffuse: d.emplace_back("VIEW_DIFFUSE"); break;
    case DebugView::Specular: d.emplace_back("VIEW_SPECULAR"); break;
    case DebugView::Normals: d.emplace_back("VIEW_NORMALS"); break;
    case DebugView::TexCoords: d.emplace_back("VIEW_TEXCOORDS"); break;
    default: // a map view: the slot it shows (texture_maps.glsl, mapView)
        d.emplace_back("MAP_VIEW_SLOT " + std::to_string(static_cast<int>(*mapOfView(view))));
        if (view == DebugView::MapD) d.emplace_back("VIEW_MAP_D"); // its holes are shown, not cut out
        break;
    }
    if (output == OutputEncoding::Srgb) d.emplace_back("SRGB_OUTPUT");
    return d;
}

void setVec3(GLint location, glm::vec3 v) { glUniform3fv(location, 1, glm::value_ptr(v)); }

} // namespace

std::vector<std::string> lightSourceDefines(AttenuationMode attenuation, bool generalLights, bool shadows, bool environment) {
    std::vector<std::string> d = {"LIGHT_CAPACITY " + std::to_string(kMaxLights),
                                  "MATERIAL_CAPACITY " + std::to_string(kMaxMaterials)};
    if (attenuation == AttenuationMode::Constant) d.emplace_back("ATTENUATION_CONSTANT");
    if (attenuation == AttenuationMode::Distance) d.emplace_back("ATTENUATION_DISTANCE");
    if (generalLights) d.emplace_back("GENERAL_LIGHTS");
    if (shadows) {
        d.emplace_back("SHADOWS");
        d.emplace_back("SHADOW_LAYERS " + std::to_string(kShadowLayers));
        d.emplace_back("SHADOWED_LIGHTS " + std::to_string(kMaxShadowedLights));
    }
    if (environment) {
        d.emplace_back("ENVIRONMENT");
        d.emplace_back("MEASURED_ENVIRONMENT_SETS " + std::to_string(kMeasuredEnvironmentSets));
    }
    return d;
}

int LightingPass::Variant::key() const {
    int k = static_cast<int>(shading);
    k = k * kDebugViewCount + static_cast<int>(view);
    k = k * 2 + static_cast<int>(output);
    k = k * 3 + static_cast<int>(attenuation);
    k = k * 2 + (deferred ? 1 : 0);
    k = k * 2 + (generalLights ? 1 : 0);
    k = k * 2 + (shadows ? 1 : 0);
    k = k * 2 + (measured ? 1 : 0);
    k = k * 2 + (environment ? 1 : 0);
    return k * 2 + (textured ? 1 : 0);
}

LightingPass::Variant LightingPass::variantOf(const Scene& scene, const RenderFrame& f, bool deferred, bool textured) {
    // With general lights each light carries its attenuation: the scene's mode makes no other program.
    const AttenuationMode attenuation = f.generalLights ? AttenuationMode::None : scene.attenuation.mode;
    return Variant{scene.shading, scene.view,     scene.output,         attenuation, deferred,
                   textured,      f.generalLights, f.shadowedLights > 0, f.measured,  f.environment};
}

LightingPass::Program LightingPass::build(const Variant& v) const {
    std::vector<std::string> defines = lightSourceDefines(v.attenuation, v.generalLights, v.shadows, v.environment);
    for (std::string& d : variantDefines(v.shading, v.view, v.output)) defines.push_back(std::move(d));
    if (v.textured) defines.emplace_back("TEXTURED");
    if (v.measured) defines.emplace_back("MEASURED");
    const std::string label = std::string(v.textured ? "textured " : "") + (v.deferred ? "deferred" : "forward") + " program (" +
                              std::string(toString(v.shading)) + ", " + std::string(toString(v.view)) + ", " +
                              std::string(toString(v.output)) + ", attenuation " + std::string(toString(v.attenuation)) +
                              (v.generalLights ? ", general lights" : "") + (v.shadows ? ", shadows" : "") + (v.measured ? ", measured" : "") + (v.environment ? ", environment" : "") + ")";
    const auto& vertexFiles = v.deferred ? kDeferredVertexFiles : v.textured ? kTexturedVertexFiles : kForwardVertexFiles;
    const auto& fragmentFiles = v.deferred ? (v.textured ? kTexturedDeferredFragmentFiles : kDeferredFragmentFiles)
                                           : (v.textured ? kTexturedFragmentFiles : kForwardFragmentFiles);
    Program p;
    p.variant = v;
    p.program = std::make_unique<ShaderProgram>(label, source_.compose(defines, vertexFiles),
                                                source_.compose(defines, fragmentFiles), vertexFiles, fragmentFiles);
    const ShaderProgram& s = *p.program;
    p.modelView = s.uniform("uModelView");
    p.projection = s.uniform("uProjection");
    p.normalMatrix = s.uniform("uNormalMatrix");
    p.eyeToWorld = s.uniform("uEyeToWorld");
    p.inverseProjection = s.uniform("uInverseProjection");
    p.viewport = s.uniform("uViewport");
    p.ambient = s.uniform("uAmbient");
    p.materialIndex = s.uniform("uMaterialIndex");
    p.fatt = s.uniform("uFatt");
    p.attenuationC = s.uniform("uAttenuationC");
    p.normals = s.uniform("uNormals");
    p.depth = s.uniform("uDepth");
    p.blended = s.uniform("uBlended");
    p.lightCount = s.uniform("uLightCount");
    p.exposureScale = s.uniform("uExposureScale");
    p.toneMap = s.uniform("uToneMap");
    p.environmentFromEye = s.uniform("uEnvironmentFromEye");
    p.environmentFactor = s.uniform("uEnvironmentFactor");
    p.environmentSamples = s.uniform("uEnvironmentSamples");
    p.sampleFrame = s.uniform("uSampleFrame");
    p.linearRadiance = s.uniform("uLinearRadiance");
    const GLuint block = glGetUniformBlockIndex(s.id(), "Lights");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), block, kLightsBinding);
    const GLuint materials = glGetUniformBlockIndex(s.id(), "Materials");
    if (materials != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), materials, kMaterialsBinding);
    const GLuint emissions = glGetUniformBlockIndex(s.id(), "Emissions");
    if (emissions != GL_INVALID_INDEX) glUniformBlockBinding(s.id(), emissions, kEmissionsBinding);
    const GLuint shadows = glGetUniformBlockIndex(s.id(), "Shadows");
    if (shadows != GL_INVALID_INDEX) {
        glUniformBlockBinding(s.id(), shadows, kShadowsBinding);
        s.use();
        glUniform1i(s.uniform("uShadowMaps"), kShadowMapUnit);
        glUseProgram(0);
    }
    if (v.measured) {
        s.use();
        glUniform1i(s.uniform("uMeasured"), kMeasuredUnit);
        glUseProgram(0);
    }
    if (v.environment) {
        s.use();
        glUniform1i(s.uniform("uEnvironment"), kEnvironmentUnit);
        glUniform1i(s.uniform("uHorizon"), kHorizonUnit);
        glUniform1i(s.uniform("uSampleRadiance"), kSampleRadianceUnit);
        glUniform1i(s.uniform("uSampleProbability"), kSampleProbabilityUnit);
        glUniform1i(s.uniform("uSampleRows"), kSampleRowsUnit);
        glUniform1i(s.uniform("uSampleColumns"), kSampleColumnsUnit);
        glUseProgram(0);
    }
    if (v.deferred) { // the G-buffer's textures sit on units 0 and 1 (and its map targets on 2 to 4)
        s.use();
        glUniform1i(p.normals, 0);
        glUniform1i(p.depth, 1);
        glUniform1i(s.uniform("uDiffuseMaps"), kDiffuseMapsUnit);
        glUniform1i(s.uniform("uSpecularMaps"), kSpecularMapsUnit);
        glUniform1i(s.uniform("uAmbientMaps"), kAmbientMapsUnit);
        glUniform1i(s.uniform("uEmissionMaps"), kEmissionMapsUnit);
        glUseProgram(0);
    } else if (v.textured) {
        p.maps = MapUniforms::of(s.id());
    }
    return p;
}

const LightingPass::Program& LightingPass::programFor(const Variant& variant) {
    const int key = variant.key();
    auto it = programs_.find(key);
    if (it == programs_.end()) {
        it = programs_.emplace(key, build(variant)).first;
        ++programsCompiled_;
    }
    return it->second;
}

void LightingPass::reload() {
    // Build the replacements first: a typo in a shader must not leave the pass without programs.
    std::map<int, Program> rebuilt;
    for (const auto& entry : programs_) {
        rebuilt.emplace(entry.first, build(entry.second.variant));
        ++programsCompiled_;
    }
    programs_ = std::move(rebuilt);
}

void LightingPass::setUniforms(const Program& p, const Scene& scene, const RenderFrame& f) const {
    glUniformMatrix4fv(p.modelView, 1, GL_FALSE, glm::value_ptr(f.modelView));
    glUniformMatrix4fv(p.projection, 1, GL_FALSE, glm::value_ptr(f.projection));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(f.normalMatrix));
    glUniformMatrix3fv(p.eyeToWorld, 1, GL_FALSE, glm::value_ptr(f.eyeToWorld));
    glUniformMatrix4fv(p.inverseProjection, 1, GL_FALSE, glm::value_ptr(f.inverseProjection));
    glUniform4f(p.viewport, static_cast<float>(f.target.x), static_cast<float>(f.target.y),
                static_cast<float>(f.target.width), static_cast<float>(f.target.height));
    setVec3(p.ambient, f.soloLight >= 0 ? glm::vec3(0.0f) : scene.ambient); // solo: that light's share alone
    glUniform1f(p.fatt, scene.attenuation.Fatt);
    glUniform3f(p.attenuationC, scene.attenuation.c0, scene.attenuation.c1, scene.attenuation.c2);
    glUniform1i(p.lightCount, f.lightCount);
    glUniform1f(p.exposureScale, exposureScale(scene.exposure));
    if (f.environment) {
        // Eye space to the image's frame: to world, then turned back by the environment's rotation.
        const glm::mat3 fromEye = unrotation(scene.environment.rotationDeg) * f.eyeToWorld;
        glUniformMatrix3fv(p.environmentFromEye, 1, GL_FALSE, glm::value_ptr(fromEye));
        glUniform1f(p.environmentFactor, f.soloLight >= 0 ? 0.0f : environmentFactor(scene));
        glUniform1i(p.environmentSamples, f.environmentSets);
        glUniform1i(p.sampleFrame, f.sampleFrame);
    }
    glUniform1i(p.linearRadiance, f.linearRadiance ? 1 : 0);
    static_assert(static_cast<int>(ToneMap::Neutral) == 1 && static_cast<int>(ToneMap::Aces) == 2 &&
                      static_cast<int>(ToneMap::Agx) == 3,
                  "display.glsl's uToneMap numbers");
    glUniform1i(p.toneMap, static_cast<GLint>(scene.toneMap));
}

void LightingPass::drawForward(const Scene& scene, const RenderFrame& f, const DrawnModel& model,
                               const SceneTextures& textures, bool textured) {
    const Program& p = programFor(variantOf(scene, f, false, textured));
    p.program->use();
    setUniforms(p, scene, f);
    glUniform1i(p.blended, 0);
    textures.drawOpaqueParts(model, p.materialIndex, textured ? &p.maps : nullptr);
}

void LightingPass::drawBlended(const Scene& scene, const RenderFrame& f, const DrawnModel& model,
                               const SceneTextures& textures, bool textured, const std::vector<int>& backToFront) {
    // The forward program of this variant, whichever path drew the opaque parts.
    const Program& p = programFor(variantOf(scene, f, false, textured));
    p.program->use();
    setUniforms(p, scene, f);
    glUniform1i(p.blended, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    // A closed part shows its far side through its near one: its back faces first, then its front.
    const bool closed = model.cullsBackFaces(scene);
    if (closed) glEnable(GL_CULL_FACE);
    for (const int part : backToFront) {
        const GLint material = model.partMaterials()[static_cast<std::size_t>(part)];
        glUniform1i(p.materialIndex, material);
        if (textured) textures.bind(material, p.maps);
        for (const GLenum culled : {GL_FRONT, GL_BACK}) {
            if (closed) glCullFace(culled);
            model.drawPart(static_cast<std::size_t>(part));
            if (!closed) break;
        }
    }
    glCullFace(GL_BACK);
    if (textured) textures.unbind();
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glUniform1i(p.blended, 0);
}

void LightingPass::drawDeferred(const Scene& scene, const RenderFrame& f, const GBuffer& gbuffer, bool textured) {
    // A full-screen triangle behind everything, drawn where the scene is nearer (GREATER),
    // leaving the background as cleared.
    const Program& p = programFor(variantOf(scene, f, true, textured));
    p.program->use();
    setUniforms(p, scene, f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, gbuffer.normals());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, gbuffer.depth());
    if (textured) {
        const std::pair<GLint, GLuint> maps[] = {{kDiffuseMapsUnit, gbuffer.diffuseMaps()},
                                                 {kSpecularMapsUnit, gbuffer.specularMaps()},
                                                 {kAmbientMapsUnit, gbuffer.ambientMaps()},
                                                 {kEmissionMapsUnit, gbuffer.emissionMaps()}};
        for (const auto& unit : maps) {
            glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit.first));
            glBindTexture(GL_TEXTURE_2D, unit.second);
        }
    }
    // Only where the model can be: the full-screen triangle's background pixels would each cost
    // as much as a lit one to reject.
    glEnable(GL_SCISSOR_TEST);
    glScissor(f.target.x + f.covered.x, f.target.y + f.covered.y, f.covered.width, f.covered.height);
    drawBehindTheScene();
    glDisable(GL_SCISSOR_TEST);
    for (GLenum unit = static_cast<GLenum>(kEmissionMapsUnit); unit > 0; --unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void LightingPass::drawBehindTheScene() const {
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glBindVertexArray(emptyVertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

} // namespace phong
