#pragma once
// The CPU reference of the seed's equation (7), the yardstick for every renderer test:
//
//   I_p = ka Oa la + sum over enabled lights of f_l ( kd Od ld (L.N) + ks Os ls (R.V)^n )
//
// with f_l the attenuation of light l. The seed's equation (6) prints Oa in the diffuse term;
// equation (7) and the seed's shader use Od, and so do we. Diffuse and specular are 0 where
// L.N <= 0 (the seed's vertex shader adds specular on faces turned away from the light).
// Lighting is two-sided: a normal facing away from the viewer is flipped toward it first.
#include "phong/core/measured_brdf.h"
#include "phong/core/environment_lighting.h"
#include "phong/core/scene.h"
#include "phong/core/shadows.h"

#include <array>
#include <glm/vec3.hpp>

namespace phong {

// Energy normalisation (Scene::normalizeEnergy): the factors the diffuse and specular lobes are
// scaled by so a material reflects at most what it receives and a change of n keeps the
// highlight's energy: 1/pi for the diffuse lobe, (n + 2) / 2pi for Phong's (R.V)^n (and Gouraud,
// which evaluates the same equation) and (n + 8) / 8pi for Blinn-Phong's (N.H)^n. Both are 1 when
// the option is off: the seed's equation as printed. The renderer uploads its coefficients
// scaled by these, so the GPU and this reference read one table.
struct LobeScale {
    float diffuse = 1.0f;
    float specular = 1.0f;
};
LobeScale lobeScale(bool normalizeEnergy, ShadingModel shading, float shininess);
// The specular scale's constant c, (n + c) / (c pi): 2 or 8, 0 when the option is off (the
// shaders rescale a texel's own n with it).
float specularLobeConstant(bool normalizeEnergy, ShadingModel shading);

// One light's share of equation (7) at a surface point, with the quantities the pixel inspector
// shows. R.V and N.H are both given whatever the shading model; `specularCos` is the one the
// model uses and `specularPower` = max(0, specularCos)^n. Diffuse and specular are 0 where
// L.N <= 0 (and for a disabled light, or one inside the surface).
struct LightTerms {
    float LdotN = 0.0f;
    float RdotV = 0.0f;
    float NdotH = 0.0f;
    float specularCos = 0.0f;
    float specularPower = 0.0f;
    float fatt = 0.0f; // the light's attenuation at the point (1 for a directional light); f_l = fatt spot
    float spot = 1.0f; // the spot factor (light.h, spotFactor): 1 for point and directional lights
    float visibility = 1.0f; // the share of the light reaching the point (shadows.h): 1 unshadowed
    glm::vec3 L{0.0f};       // the unit direction toward the light (0 for a disabled light or one inside the surface)
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
};
// `unitN` is the unit normal already turned toward the viewer, `V` the unit direction to the eye;
// `visibility` multiplies the light's factor (f_l visibility in equation (7)).
LightTerms evaluateLight(const Scene& scene, const Material& material, const Light& light, glm::vec3 P,
                         glm::vec3 unitN, glm::vec3 V, float visibility = 1.0f);
// The normal turned toward the viewer at `eye` (lighting is two-sided), unit length.
glm::vec3 facingNormal(glm::vec3 P, glm::vec3 N, glm::vec3 eye);

// The three terms of equation (7) at one surface point, before view selection and encoding.
struct LightingTerms {
    glm::vec3 ambient{0.0f};
    glm::vec3 diffuse{0.0f};
    glm::vec3 specular{0.0f};
    glm::vec3 emission{0.0f}; // Ke map_Ke: lit by nothing, added after the rest
    glm::vec3 sum() const { return ambient + diffuse + specular + emission; }
};

// Evaluates the terms at world-space point P with normal N (need not be unit length) seen from
// world-space eye position `eye`. ShadingModel::BlinnPhong uses (N.H)^n in place of (R.V)^n;
// Phong and Gouraud both evaluate the plain equation here: where Gouraud evaluates it (at the
// vertices only) is shadeGouraudReference's business.
// `material` is the one of the part at P; the forms without it use the scene's default material.
// With `shadows` (the model's triangles) each light that casts shadows is multiplied by its
// visibility from P; without, every light reaches every point.
// `occlusion` (the occlusion map's value at P, occlusionAt) multiplies the ambient term and the
// environment's diffuse share, not the lights'.
LightingTerms evaluateLighting(const Scene& scene, const Material& material, glm::vec3 P, glm::vec3 N, glm::vec3 eye,
                               const ShadowRays* shadows = nullptr, const EnvironmentShading* environment = nullptr,
                               float occlusion = 1.0f);

// The environment's share at a point (environment.h): every direction w a directional light with
// ld = ls = intensity L(w) dw, under the scene's shading, energy normalisation and the Fatt a
// directional light gets, specular 0 where w.N <= 0. `image` is scene.environment's, unturned.
// Exact quadrature: the renderer's prefiltered chain is checked against it.
EnvironmentShare evaluateEnvironment(const Scene& scene, const Material& material, const EnvironmentImage& image, glm::vec3 unitN,
                                     glm::vec3 V);
// The factor every direction of the environment gets: intensity times a directional light's Fatt.
float environmentFactor(const Scene& scene);
LightingTerms evaluateLighting(const Scene& scene, glm::vec3 P, glm::vec3 N, glm::vec3 eye);

// A measured material's terms (Material::measured), its BRDF read from `table` as the renderer
// reads it (MerlTable::lookup(N, L, V)): ambient ka Oa la as for Phong; each light's
// f_l ld (L.N) f_m(L, V) in the diffuse term (a measurement has no lobes to tell apart); specular 0.
// With `environment` (the scene's, which must be on), the diffuse term gains integral L(w)
// f_m(w, V) (N.w) dw, by importance sampling (sampleEnvironmentReflection) with
// kMeasuredReferenceSamples pairs at a fixed seed: what the converged view converges to.
inline constexpr int kMeasuredReferenceSamples = 16384;
LightingTerms evaluateMeasuredLighting(const Scene& scene, const Material& material, const MerlTable& table, glm::vec3 P,
                                       glm::vec3 N, glm::vec3 eye, const ShadowRays* shadows = nullptr,
                                       const EnvironmentDistribution* environment = nullptr);
glm::vec3 shadeMeasuredReference(const Scene& scene, const Material& material, const MerlTable& table, glm::vec3 P, glm::vec3 N,
                                 glm::vec3 eye, const ShadowRays* shadows = nullptr,
                                 const EnvironmentDistribution* environment = nullptr);

// The colour a pixel shows, in [0,1]: the scene's debug view picks the terms (or the world-space
// normal as N * 0.5 + 0.5, after the two-sided flip), then the output encoding is applied.
glm::vec3 shadeReference(const Scene& scene, const Material& material, glm::vec3 P, glm::vec3 N, glm::vec3 eye,
                         const ShadowRays* shadows = nullptr, const EnvironmentShading* environment = nullptr,
                         float occlusion = 1.0f);
glm::vec3 shadeReference(const Scene& scene, glm::vec3 P, glm::vec3 N, glm::vec3 eye);

// Gouraud shading at a point inside a triangle, as the GOURAUD shaders compute it: the view's
// terms of the equation evaluated at the three vertices (world-space positions and normals),
// blended with the point's barycentric weights (what the GPU's perspective-correct
// interpolation gives), then encoded. The normals view stays per point, as in the shaders.
glm::vec3 shadeGouraudReference(const Scene& scene, const Material& material, const std::array<glm::vec3, 3>& P,
                                const std::array<glm::vec3, 3>& N, glm::vec3 barycentric, glm::vec3 eye);
glm::vec3 shadeGouraudReference(const Scene& scene, const std::array<glm::vec3, 3>& P, const std::array<glm::vec3, 3>& N,
                                glm::vec3 barycentric, glm::vec3 eye);

// Clamps to [0,1] and, for Srgb, applies the sRGB transfer function.
glm::vec3 encodeOutput(OutputEncoding encoding, glm::vec3 linear);
// The inverse of the sRGB transfer function, for colours picked in display space; clamps to [0,1].
glm::vec3 decodeSrgb(glm::vec3 encoded);

} // namespace phong
