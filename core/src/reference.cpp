#include "phong/core/reference.h"

#include "phong/core/display.h"
#include "phong/core/environment_sampling.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace phong {

// Normal facing the viewer: the two-sided rule for open meshes seen from inside.
glm::vec3 facingNormal(glm::vec3 P, glm::vec3 N, glm::vec3 eye) {
    const glm::vec3 unitN = glm::normalize(N);
    return glm::dot(unitN, eye - P) < 0.0f ? -unitN : unitN;
}

float specularLobeConstant(bool normalizeEnergy, ShadingModel shading) {
    if (!normalizeEnergy) return 0.0f;
    return shading == ShadingModel::BlinnPhong ? 8.0f : 2.0f;
}

LobeScale lobeScale(bool normalizeEnergy, ShadingModel shading, float n) {
    if (!normalizeEnergy) return {};
    constexpr float kPi = 3.14159265358979f;
    const float c = specularLobeConstant(normalizeEnergy, shading);
    return {1.0f / kPi, (n + c) / (c * kPi)};
}

namespace {

float srgbDecode(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float srgbEncode(float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

} // namespace

LightingTerms evaluateLighting(const Scene& scene, glm::vec3 P, glm::vec3 N, glm::vec3 eye) {
    return evaluateLighting(scene, scene.material(), P, N, eye);
}

LightTerms evaluateLight(const Scene& scene, const Material& m, const Light& light, glm::vec3 P, glm::vec3 unitN,
                         glm::vec3 V, float visibility) {
    LightTerms t;
    t.visibility = visibility;
    if (!light.enabled) return t;
    glm::vec3 L;
    float distance = 0.0f;
    if (light.kind == LightKind::Directional) {
        L = -lightWorldDirection(light, scene.camera); // toward the light, the same everywhere
    } else {
        const glm::vec3 toLight = lightWorldPosition(light, scene.camera) - P;
        distance = glm::length(toLight);
        if (distance <= 0.0f) return t; // a light inside the surface lights nothing
        L = toLight / distance;
    }
    t.L = L;
    t.LdotN = glm::dot(unitN, L);
    t.RdotV = glm::dot(2.0f * t.LdotN * unitN - L, V); // R = reflect(-L, N)
    t.NdotH = glm::dot(unitN, glm::normalize(L + V));
    t.specularCos = scene.shading == ShadingModel::BlinnPhong ? t.NdotH : t.RdotV;
    t.specularPower = std::pow(std::max(t.specularCos, 0.0f), m.n);
    t.spot = light.kind == LightKind::Spot ? spotFactor(light, lightWorldDirection(light, scene.camera), -L) : 1.0f;
    t.fatt = attenuationOf(light, scene.attenuation).factor(distance);
    if (t.LdotN <= 0.0f) return t;
    const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, m.n);
    const float f = t.fatt * t.spot * t.visibility; // the light's factor in equation (7)
    t.diffuse = f * scale.diffuse * m.kd * m.Od * light.ld * t.LdotN;
    t.specular = f * scale.specular * m.ks * m.Os * light.ls * t.specularPower;
    return t;
}

namespace {

// An unlit material's terms: its colour kd Od (the maps already applied) as a light of its own,
// nothing from the lights, so the full view shows it and the terms' views show nothing.
LightingTerms unlitTerms(const Material& m) {
    LightingTerms terms;
    terms.emission = m.kd * m.Od;
    return terms;
}

// The ambient term and the loop over the lights both kinds of material share: `add(terms, light,
// its terms, V)` adds one light's share, seen from V, with the unit normal turned to the viewer.
template <typename AddLight>
LightingTerms sumOverLights(const Scene& scene, const Material& m, glm::vec3 P, glm::vec3 N, glm::vec3 eye, const ShadowRays* shadows,
                            AddLight add) {
    const glm::vec3 unitN = facingNormal(P, N, eye);
    const glm::vec3 V = glm::normalize(eye - P);
    LightingTerms terms;
    terms.ambient = m.ka * m.Oa * scene.ambient;
    terms.emission = glm::max(m.Ke, glm::vec3(0.0f));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const float visibility = shadows && light.enabled ? shadows->visibility(scene, i, P, unitN) : 1.0f;
        add(terms, light, evaluateLight(scene, m, light, P, unitN, V, visibility), unitN, V);
    }
    return terms;
}

} // namespace

LightingTerms evaluateLighting(const Scene& scene, const Material& m, glm::vec3 P, glm::vec3 N, glm::vec3 eye,
                               const ShadowRays* shadows, const EnvironmentShading* environment, float occlusion) {
    if (m.unlit) return unlitTerms(m);
    LightingTerms terms =
        sumOverLights(scene, m, P, N, eye, shadows, [](LightingTerms& sum, const Light&, const LightTerms& t, glm::vec3, glm::vec3) {
            sum.diffuse += t.diffuse;
            sum.specular += t.specular;
        });
    terms.ambient *= occlusion;
    if (environment && scene.environment.on()) {
        const glm::vec3 unitN = facingNormal(P, N, eye);
        const EnvironmentShare share = environment->share(scene, m, unitN, glm::normalize(eye - P));
        terms.diffuse += occlusion * share.diffuse;
        terms.specular += share.specular;
    }
    return terms;
}

float environmentFactor(const Scene& scene) {
    Light directional;
    directional.kind = LightKind::Directional;
    return scene.environment.intensity * attenuationOf(directional, scene.attenuation).factor(0.0f);
}

EnvironmentShare evaluateEnvironment(const Scene& scene, const Material& m, const EnvironmentImage& image, glm::vec3 unitN,
                                     glm::vec3 V) {
    const float rotation = scene.environment.rotationDeg;
    const glm::vec3 N = unrotated(unitN, rotation), eyeward = unrotated(V, rotation);
    const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, m.n);
    const float f = environmentFactor(scene);
    EnvironmentShare share;
    share.diffuse = f * scale.diffuse * m.kd * m.Od * lobeIntegral(image, N, 1.0f, &N);
    glm::vec3 specular(0.0f);
    if (scene.shading == ShadingModel::BlinnPhong) {
        specular = halfVectorIntegral(image, N, eyeward, m.n);
    } else {
        // (R.V)^n with R the light's mirror direction equals (L.R_V)^n, R_V the eye's mirror.
        specular = lobeIntegral(image, 2.0f * glm::dot(N, eyeward) * N - eyeward, m.n, &N);
    }
    share.specular = f * scale.specular * m.ks * m.Os * specular;
    return share;
}

LightingTerms evaluateMeasuredLighting(const Scene& scene, const Material& m, const MerlTable& table, glm::vec3 P, glm::vec3 N,
                                       glm::vec3 eye, const ShadowRays* shadows, const EnvironmentDistribution* environment) {
    if (m.unlit) return unlitTerms(m);
    LightingTerms terms = sumOverLights(scene, m, P, N, eye, shadows,
                                        [&](LightingTerms& sum, const Light& light, const LightTerms& t, glm::vec3 unitN, glm::vec3 V) {
                                            if (t.LdotN > 0.0f)
                                                sum.diffuse += t.fatt * t.spot * t.visibility * t.LdotN * light.ld * table.lookup(unitN, t.L, V);
                                        });
    if (environment && scene.environment.on()) {
        const glm::vec3 unitN = facingNormal(P, N, eye), V = glm::normalize(eye - P);
        terms.diffuse += sampleEnvironmentReflection(
            *environment, scene, unitN, [&](glm::vec3 w) { return table.lookup(unitN, w, V); }, kMeasuredReferenceSamples, 1);
    }
    return terms;
}

glm::vec3 decodeSrgb(glm::vec3 encoded) {
    const glm::vec3 c = glm::clamp(encoded, glm::vec3(0.0f), glm::vec3(1.0f));
    return {srgbDecode(c.r), srgbDecode(c.g), srgbDecode(c.b)};
}

glm::vec3 encodeOutput(OutputEncoding encoding, glm::vec3 linear) {
    const glm::vec3 c = glm::clamp(linear, glm::vec3(0.0f), glm::vec3(1.0f));
    if (encoding == OutputEncoding::Linear) return c;
    return {srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)};
}

namespace {

// The terms the debug view shows, unencoded (not for the normals view, nor for the views that
// read the texture coordinates: mapViewColour's).
glm::vec3 viewTerms(DebugView view, const LightingTerms& terms) {
    switch (view) {
    case DebugView::Full: return terms.sum();
    case DebugView::Ambient: return terms.ambient;
    case DebugView::Diffuse: return terms.diffuse;
    case DebugView::Specular: return terms.specular;
    default: break; // the normals view, and those of the texture coordinates (map_views.h)
    }
    return glm::vec3(0.0f);
}

} // namespace

glm::vec3 shadeMeasuredReference(const Scene& scene, const Material& material, const MerlTable& table, glm::vec3 P, glm::vec3 N,
                                 glm::vec3 eye, const ShadowRays* shadows, const EnvironmentDistribution* environment) {
    if (scene.view == DebugView::Normals) return facingNormal(P, N, eye) * 0.5f + 0.5f;
    return displayLight(scene, viewTerms(scene.view, evaluateMeasuredLighting(scene, material, table, P, N, eye, shadows, environment)));
}

glm::vec3 shadeReference(const Scene& scene, glm::vec3 P, glm::vec3 N, glm::vec3 eye) {
    return shadeReference(scene, scene.material(), P, N, eye);
}

glm::vec3 shadeReference(const Scene& scene, const Material& material, glm::vec3 P, glm::vec3 N, glm::vec3 eye,
                         const ShadowRays* shadows, const EnvironmentShading* environment, float occlusion) {
    if (scene.view == DebugView::Normals) return facingNormal(P, N, eye) * 0.5f + 0.5f;
    return displayLight(scene, viewTerms(scene.view, evaluateLighting(scene, material, P, N, eye, shadows, environment, occlusion)));
}

glm::vec3 shadeGouraudReference(const Scene& scene, const std::array<glm::vec3, 3>& P, const std::array<glm::vec3, 3>& N,
                                glm::vec3 barycentric, glm::vec3 eye) {
    return shadeGouraudReference(scene, scene.material(), P, N, barycentric, eye);
}

glm::vec3 shadeGouraudReference(const Scene& scene, const Material& material, const std::array<glm::vec3, 3>& P,
                                const std::array<glm::vec3, 3>& N, glm::vec3 barycentric, glm::vec3 eye) {
    const glm::vec3 point = barycentric.x * P[0] + barycentric.y * P[1] + barycentric.z * P[2];
    if (scene.view == DebugView::Normals)
        return shadeReference(scene, material, point, barycentric.x * N[0] + barycentric.y * N[1] + barycentric.z * N[2], eye);
    glm::vec3 blended(0.0f);
    for (int i = 0; i < 3; ++i)
        blended += barycentric[i] * viewTerms(scene.view, evaluateLighting(scene, material, P[static_cast<std::size_t>(i)],
                                                                          N[static_cast<std::size_t>(i)], eye));
    return displayLight(scene, blended);
}

} // namespace phong
