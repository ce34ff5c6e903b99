#include "phong/core/gltf_materials.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace phong {

float fresnelF0(float ior) {
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

float shininessFromRoughness(float roughness) {
    const float alpha = std::clamp(roughness, 0.0f, 1.0f) * std::clamp(roughness, 0.0f, 1.0f);
    if (alpha <= 0.0f) return kShininessMax;
    return std::clamp(2.0f / (alpha * alpha) - 2.0f, kShininessMin, kShininessMax);
}

float roughnessFromShininess(float n) {
    const float alpha = std::sqrt(2.0f / (std::max(n, 0.0f) + 2.0f));
    return std::sqrt(alpha);
}

Material phongFromPbr(const PbrMaterial& pbr, std::string name) {
    const glm::vec3 base = glm::clamp(glm::vec3(pbr.baseColor), 0.0f, 1.0f);
    const float metallic = std::clamp(pbr.metallic, 0.0f, 1.0f);
    const glm::vec3 f0 = glm::min(fresnelF0(pbr.ior) * glm::max(pbr.specularColor, 0.0f), glm::vec3(1.0f)) *
                         std::clamp(pbr.specular, 0.0f, 1.0f);
    const glm::vec3 diffuse = (1.0f - metallic) * base;
    const glm::vec3 specular = glm::mix(f0, base, metallic);
    Material m = materialFromReflectances(std::move(name), diffuse, diffuse, specular,
                                          shininessFromRoughness(pbr.roughness));
    m.d = pbr.blended ? std::clamp(pbr.baseColor.a, 0.0f, 1.0f) : 1.0f;
    return m;
}

PbrMaterial pbrFromPhong(const Material& material) {
    PbrMaterial pbr;
    pbr.baseColor = glm::vec4(glm::clamp(material.kd * material.Od, 0.0f, 1.0f), material.d);
    pbr.metallic = 0.0f;
    pbr.roughness = roughnessFromShininess(material.n);
    pbr.specular = std::clamp(material.ks, 0.0f, 1.0f);
    pbr.specularColor = glm::clamp(material.Os, 0.0f, 1.0f) / fresnelF0(1.5f);
    pbr.blended = material.d < 1.0f;
    return pbr;
}

} // namespace phong
