#pragma once
// The one conversion between glTF's metallic-roughness materials and equation (7)'s
// (docs/file-formats.md, "glTF materials"), both ways, so import and export cannot disagree.
//
//   diffuse reflectance   kd Od = (1 - metallic) baseColor
//   specular reflectance  ks Os = mix(F0, baseColor, metallic), F0 = min(f0(ior) specularColor, 1) specular
//                         (KHR_materials_specular, KHR_materials_ior; f0(1.5) = 0.04)
//   ambient               ka Oa = kd Od (glTF has no ambient term: the ambient light sees the diffuse colour)
//   shininess             n = 2 / alpha^2 - 2, alpha = roughness^2 (Walter et al. 2007's match of a
//                         Beckmann lobe to Blinn-Phong, with glTF's perceptual roughness; clamped to
//                         [kShininessMin, kShininessMax])
//   opacity               d = baseColor alpha (alphaMode BLEND or MASK; OPAQUE: 1); MASK's
//                         alphaCutoff is the material's alphaCutoff (a cutoff of 0: opaque)
// Each product is split into its coefficient and colour by splitReflectance.
#include "phong/core/material.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace phong {

struct PbrMaterial {
    glm::vec4 baseColor{1.0f}; // linear RGB and alpha
    float metallic = 1.0f;     // glTF's defaults
    float roughness = 1.0f;
    glm::vec3 specularColor{1.0f}; // KHR_materials_specular specularColorFactor (may exceed 1)
    float specular = 1.0f;         // KHR_materials_specular specularFactor, [0,1]
    float ior = 1.5f;              // KHR_materials_ior
    bool blended = false;          // alphaMode BLEND or MASK: baseColor alpha is the opacity
};

// The dielectric reflectance at normal incidence of an interface of index `ior` with air.
float fresnelF0(float ior);
float shininessFromRoughness(float roughness);
float roughnessFromShininess(float n);

// The Phong material (no maps: the importer adds them) for `pbr`, named `name`.
Material phongFromPbr(const PbrMaterial& pbr, std::string name);
// The metallic-roughness material export writes for `material`: metallic 0, the diffuse
// reflectance as the base colour, the specular reflectance through KHR_materials_specular
// (specularFactor ks, specularColorFactor Os / f0(1.5)), so phongFromPbr gives the material back.
PbrMaterial pbrFromPhong(const Material& material);

} // namespace phong
