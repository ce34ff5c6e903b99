#include "scene_uniforms.h"

#include "phong/core/reference.h"
#include "phong/core/shadows.h"

#include <iterator>

namespace phong {
SceneUniforms::SceneUniforms() {
    lightBuffer_ = gl::Buffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_.id());
    glBufferData(GL_UNIFORM_BUFFER, sizeof(lightData_), nullptr, GL_DYNAMIC_DRAW);
    materialBuffer_ = gl::Buffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffer_.id());
    glBufferData(GL_UNIFORM_BUFFER, sizeof(materialData_), nullptr, GL_DYNAMIC_DRAW);
    emissionBuffer_ = gl::Buffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, emissionBuffer_.id());
    glBufferData(GL_UNIFORM_BUFFER, sizeof(emissionData_), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

void SceneUniforms::uploadLights(const Scene& scene, RenderFrame& f) {
    f.lightCount = 0;
    f.generalLights = false;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.enabled) continue;
        f.generalLights = f.generalLights || light.kind != LightKind::Point || light.attenuation != LightAttenuation::Scene;
        // A headlight is given in the camera's frame: that is eye space already.
        const glm::mat4 toEye = light.headlight ? glm::mat4(1.0f) : f.view;
        const bool directional = light.kind == LightKind::Directional;
        const glm::vec3 axis = glm::normalize(glm::vec3(toEye * glm::vec4(unitDirection(light.direction), 0.0f)));
        const glm::vec4 p = directional ? glm::vec4(-axis, 0.0f) : toEye * glm::vec4(light.position, 1.0f);
        // Solo: the other lights go dark in their slots, so the program (and the compile) is the same.
        const bool dark = f.soloLight >= 0 && static_cast<std::size_t>(f.soloLight) != i;
        const glm::vec3 ld = dark ? glm::vec3(0.0f) : light.ld, ls = dark ? glm::vec3(0.0f) : light.ls;
        const SpotCone cone = spotCone(light);
        const Attenuation a = attenuationOf(light, scene.attenuation);
        const glm::vec4 falloff = a.mode == AttenuationMode::Distance   ? glm::vec4(a.c0, a.c1, a.c2, 1.0f)
                                  : a.mode == AttenuationMode::Constant ? glm::vec4(0.0f, 0.0f, 0.0f, a.Fatt)
                                                                        : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        lightData_[static_cast<std::size_t>(f.lightCount++)] =
            LightStd140{{p.x, p.y, p.z, p.w},
                        {ld.r, ld.g, ld.b, cone.scale},
                        {ls.r, ls.g, ls.b, cone.offset},
                        {axis.x, axis.y, axis.z, static_cast<float>(shadowSlot(scene, i))},
                        {falloff.x, falloff.y, falloff.z, falloff.w}};
    }
    glBindBuffer(GL_UNIFORM_BUFFER, lightBuffer_.id());
    if (f.lightCount > 0)
        glBufferSubData(GL_UNIFORM_BUFFER, 0,
                        static_cast<GLsizeiptr>(sizeof(LightStd140) * static_cast<std::size_t>(f.lightCount)), lightData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, lightBuffer_.id());
}

void SceneUniforms::uploadMaterials(const Scene& scene, DrawnModel& model, const MeasuredTextures* measured) {
    std::size_t count = 0;
    for (const auto& [id, m] : scene.materials) {
        if (count == materialData_.size()) break; // the core caps scenes at kMaxMaterials
        // Energy normalisation scales the coefficients, as the reference does (lobeScale).
        const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, m.n);
        const float kd = scale.diffuse * m.kd, ks = scale.specular * m.ks;
        // The lobe scale's constant c ((n + c) / (c pi)), for texture_maps.glsl's n per texel.
        const float specularConstant = specularLobeConstant(scene.normalizeEnergy, scene.shading);
        const float table = measured && !m.measured.empty() ? static_cast<float>(measured->tableOf(m.measured)) : -1.0f;
        materialData_[count++] = MaterialStd140{
            {m.Oa.r, m.Oa.g, m.Oa.b, m.ka}, {m.Od.r, m.Od.g, m.Od.b, kd}, {m.Os.r, m.Os.g, m.Os.b, ks}, {m.n, m.d, table, specularConstant}};
        emissionData_[count - 1] = {m.Ke.r, m.Ke.g, m.Ke.b, m.unlit ? m.kd : -1.0f}; // w: selectView's unlit kd
    }
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffer_.id());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(sizeof(MaterialStd140) * count), materialData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialsBinding, materialBuffer_.id());
    glBindBuffer(GL_UNIFORM_BUFFER, emissionBuffer_.id());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(sizeof(emissionData_[0]) * count), emissionData_.data());
    glBindBufferBase(GL_UNIFORM_BUFFER, kEmissionsBinding, emissionBuffer_.id());
    const auto& parts = model.parts();
    auto& partMaterial = model.partMaterials();
    bool changed = false;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const GLint material = scene.materialIndex(scene.materialIdForPart(parts[i].name, parts[i].material));
        changed = changed || partMaterial[i] != material;
        partMaterial[i] = material;
    }
    if (changed) model.groupByMaterial();
}

} // namespace phong
