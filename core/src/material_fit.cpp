#include "phong/core/material_fit.h"

#include "phong/core/display.h"

#include "phong/core/reference.h"

#include "fit_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <vector>

namespace phong {
namespace {

constexpr int kGridSize = 48;
constexpr int kRefinements = 32;
constexpr float kClipped = 254.5f / 255.0f;

// What the equation needs of one sample, computed once: per channel, the ambient and diffuse
// factors (la and D), each light's specular weight f ls and its cosine (R.V or N.H), the target
// in linear terms and the weight that turns a linear error into one in the output's encoding.
struct Prepared {
    glm::vec3 ambient, diffuse, specularMap, target, weight;
    float shininessMap; // n at the sample is max(1, n map_Ns), as the renderer has it
    std::array<bool, 3> used;
    int firstLight; // into the light arrays
};
struct LightTerm {
    glm::vec3 specularWeight;
    float cosine;
};

struct Prepared3 {
    std::vector<Prepared> samples;
    std::vector<LightTerm> lights;
    const EnvironmentLighting* environment = nullptr; // with the scene's environment on
    // Per sample, the environment's lobe at every level of its chain: each n tried reads these,
    // not the chain's textures (that made a large fit 4 times slower).
    std::vector<EnvironmentLighting::SpecularLevels> environmentLevels;
};

// `emission`: the material's Ke, which the fit holds fixed: the light to fit is what is left.
Prepared3 prepare(const Scene& scene, std::span<const FitSample> samples, const EnvironmentLighting* environment, glm::vec3 emission) {
    Prepared3 p;
    p.environment = scene.environment.on() ? environment : nullptr;
    p.samples.reserve(samples.size());
    const LobeScale diffuseScale = lobeScale(scene.normalizeEnergy, scene.shading, 1.0f);
    Material unit; // kd = ks = 1, white: evaluateLight's terms are then D and the specular cosines
    unit.Od = unit.Os = glm::vec3(1.0f);
    unit.kd = unit.ks = 1.0f;
    unit.n = 1.0f;
    Scene plain = scene;
    plain.normalizeEnergy = false; // the scales are applied here, per n
    for (const FitSample& s : samples) {
        Prepared q;
        q.ambient = scene.ambient * s.ambientMap;
        q.diffuse = glm::vec3(0.0f);
        q.specularMap = s.specularMap;
        q.shininessMap = s.shininessMap;
        q.firstLight = static_cast<int>(p.lights.size());
        const glm::vec3 N = facingNormal(s.position, s.normal, scene.camera.eye);
        const glm::vec3 V = glm::normalize(scene.camera.eye - s.position);
        for (const Light& light : scene.lights) {
            if (!light.enabled) continue;
            const LightTerms t = evaluateLight(plain, unit, light, s.position, N, V);
            if (t.LdotN <= 0.0f) continue;
            q.diffuse += diffuseScale.diffuse * t.diffuse * s.diffuseMap;
            p.lights.push_back({t.fatt * t.spot * light.ls, std::max(t.specularCos, 0.0f)});
        }
        if (p.environment) {
            q.diffuse += diffuseScale.diffuse * p.environment->light(scene, N, V, 1.0f).diffuse * s.diffuseMap;
            p.environmentLevels.push_back(p.environment->specularLevels(scene, N, V));
        }
        // The reference read back as light through the display transform (exposure, tone map,
        // encoding). Each channel is weighted by how sure that reading is: 1 / the variance one
        // step of the image's quantisation in each shown channel puts into it (the row of the
        // inverse Jacobian; where a curve mixes channels, a dark channel's noise reaches the
        // others). Without a tone map this is the encoding's slope squared, as before.
        const glm::vec3 radiance = inverseDisplayLight(scene, s.reference);
        q.target = radiance - emission;
        const glm::mat3 J = displayJacobian(scene, radiance);
        const bool invertible = std::abs(glm::determinant(J)) > 1e-12f;
        const glm::mat3 readBack = invertible ? glm::inverse(J) : glm::mat3(0.0f);
        for (int c = 0; c < 3; ++c) {
            q.used[static_cast<std::size_t>(c)] = s.reference[c] < kClipped;
            float variance = 0.0f;
            for (int k = 0; k < 3; ++k) variance += readBack[k][c] * readBack[k][c];
            // A clipped channel makes J singular: then each channel by its own slope alone.
            q.weight[c] = invertible && variance > 0.0f && std::isfinite(variance) ? 1.0f / variance : J[c][c] * J[c][c];
        }
        p.samples.push_back(q);
    }
    p.lights.push_back({}); // an end marker, so sample i's lights are [first_i, first_{i+1})
    return p;
}

struct Trial {
    double error = std::numeric_limits<double>::infinity();
    std::array<std::array<double, 3>, 3> x{}; // per channel: ka Oa, kd Od, ks Os
};

Trial evaluate(const Scene& scene, const Prepared3& p, float n, const std::array<std::array<double, 3>, 3>& fallback) {
    const double plainScale = lobeScale(scene.normalizeEnergy, scene.shading, n).specular;
    fitting::Normal3 eq[3];
    for (std::size_t i = 0; i < p.samples.size(); ++i) {
        const Prepared& s = p.samples[i];
        // A map_Ns makes n its own at each sample (and, normalised, the lobe's scale with it).
        const float sampleN = s.shininessMap == 1.0f ? n : std::max(kShininessMin, n * s.shininessMap);
        const double specularScale = s.shininessMap == 1.0f ? plainScale : lobeScale(scene.normalizeEnergy, scene.shading, sampleN).specular;
        glm::dvec3 specular(0.0);
        const int end = i + 1 < p.samples.size() ? p.samples[i + 1].firstLight : static_cast<int>(p.lights.size()) - 1;
        for (int l = s.firstLight; l < end; ++l) {
            const LightTerm& t = p.lights[static_cast<std::size_t>(l)];
            specular += glm::dvec3(t.specularWeight) * std::pow(static_cast<double>(t.cosine), static_cast<double>(sampleN));
        }
        if (p.environment) specular += glm::dvec3(p.environment->specularAt(scene, p.environmentLevels[i], sampleN));
        specular *= specularScale * glm::dvec3(s.specularMap);
        for (int c = 0; c < 3; ++c) {
            if (!s.used[static_cast<std::size_t>(c)]) continue;
            const double f[3] = {s.ambient[c], s.diffuse[c], specular[c]};
            const double w = s.weight[c], t = s.target[c];
            fitting::Normal3& e = eq[c];
            for (int a = 0; a < 3; ++a) {
                e.b[a] += w * f[a] * t;
                for (int b = 0; b < 3; ++b) e.M[a][b] += w * f[a] * f[b];
            }
            e.tt += w * t * t;
        }
    }
    Trial trial;
    trial.error = 0.0;
    for (int c = 0; c < 3; ++c) trial.error += fitting::solveBounded(eq[c], fallback[static_cast<std::size_t>(c)], trial.x[static_cast<std::size_t>(c)]);
    return trial;
}

Material materialOf(const Material& start, const Trial& t, float n) {
    glm::vec3 K[3];
    for (int term = 0; term < 3; ++term)
        for (int c = 0; c < 3; ++c) K[term][c] = static_cast<float>(t.x[static_cast<std::size_t>(c)][static_cast<std::size_t>(term)]);
    Material m = materialFromReflectances(start.name, K[0], K[1], K[2], n);
    m.d = start.d; // what the fit does not find: the opacity and the maps it held fixed
    m.maps = start.maps;
    m.Ke = start.Ke;
    // A term that is zero has no colour to tell: the start's colour stays (not a meaningless white).
    if (m.ka == 0.0f) m.Oa = start.Oa;
    if (m.kd == 0.0f) m.Od = start.Od;
    if (m.ks == 0.0f) m.Os = start.Os;
    return m;
}

} // namespace

glm::vec3 fitPrediction(const Scene& scene, const Material& material, const FitSample& s, const EnvironmentLighting* environment) {
    Material at = material; // with the sample's maps, by the MTL rule (materialAt's)
    at.Oa *= s.ambientMap;
    at.Od *= s.diffuseMap;
    at.Os *= s.specularMap;
    at.n = std::max(kShininessMin, at.n * s.shininessMap);
    if (!scene.environment.on()) environment = nullptr;
    return displayLight(scene, evaluateLighting(scene, at, s.position, s.normal, scene.camera.eye, nullptr, environment).sum());
}

FitResult fitMaterial(const Scene& scene, const Material& start, std::span<const FitSample> samples, const FitProgress& progress,
                      const EnvironmentLighting* environment) {
    FitResult result;
    result.material = start;
    if (samples.empty()) return result;
    const Prepared3 p = prepare(scene, samples, environment, start.Ke);
    std::array<std::array<double, 3>, 3> fallback{};
    for (int c = 0; c < 3; ++c)
        fallback[static_cast<std::size_t>(c)] = {start.ka * start.Oa[c], start.kd * start.Od[c], start.ks * start.Os[c]};

    const double logMin = std::log(static_cast<double>(kShininessMin)), logMax = std::log(static_cast<double>(kShininessMax));
    const int total = kGridSize + kRefinements;
    Trial best;
    const auto error = [&](double logN) {
        const Trial t = evaluate(scene, p, static_cast<float>(std::exp(logN)), fallback);
        if (t.error < best.error) best = t;
        return t.error;
    };
    const auto keepGoing = [&](int evaluations) { return !progress || progress(static_cast<float>(evaluations) / static_cast<float>(total)); };
    const fitting::LogSearch search = fitting::searchLogScale(logMin, logMax, kGridSize, kRefinements, error, keepGoing);
    result.iterations = search.evaluations;
    result.cancelled = search.cancelled;
    const double bestLog = std::isfinite(search.bestError) ? search.bestLog : std::log(static_cast<double>(std::clamp(start.n, kShininessMin, kShininessMax)));
    const float n = std::clamp(static_cast<float>(std::exp(bestLog)), kShininessMin, kShininessMax);
    result.material = materialOf(start, best, n);

    // The fit's own error, in the output's encoding and 8-bit units.
    std::vector<double> worst;
    worst.reserve(samples.size());
    double squares = 0.0;
    for (const FitSample& s : samples) {
        const glm::vec3 shown = fitPrediction(scene, result.material, s, p.environment);
        double largest = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double d = 255.0 * (static_cast<double>(shown[c]) - static_cast<double>(s.reference[c]));
            squares += d * d;
            largest = std::max(largest, std::abs(d));
        }
        worst.push_back(largest);
    }
    result.rmse = std::sqrt(squares / (3.0 * static_cast<double>(samples.size())));
    const std::size_t at = std::min(worst.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(worst.size())));
    std::nth_element(worst.begin(), worst.begin() + static_cast<std::ptrdiff_t>(at), worst.end());
    result.p99Error = worst[at];
    return result;
}

} // namespace phong
