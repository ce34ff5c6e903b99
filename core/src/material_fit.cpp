#include "phong/core/material_fit.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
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

float srgbSlope(float linear) {
    // d/dx of the sRGB encoding, at the reference's linear value (never 0: the floor keeps the weight finite).
    if (linear <= 0.0031308f) return 12.92f;
    return 1.055f / 2.4f * std::pow(std::max(linear, 1e-6f), 1.0f / 2.4f - 1.0f);
}

struct Prepared3 {
    std::vector<Prepared> samples;
    std::vector<LightTerm> lights;
};

Prepared3 prepare(const Scene& scene, std::span<const FitSample> samples) {
    Prepared3 p;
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
        for (int c = 0; c < 3; ++c) {
            const float r = s.reference[c];
            q.used[static_cast<std::size_t>(c)] = r < kClipped;
            if (scene.output == OutputEncoding::Srgb) {
                q.target[c] = decodeSrgb(glm::vec3(r))[0];
                const float slope = srgbSlope(q.target[c]);
                q.weight[c] = slope * slope;
            } else {
                q.target[c] = r;
                q.weight[c] = 1.0f;
            }
        }
        p.samples.push_back(q);
    }
    p.lights.push_back({}); // an end marker, so sample i's lights are [first_i, first_{i+1})
    return p;
}

// The weighted normal equations of one channel: M x = b, and the sum of w t^2.
struct Normal3 {
    double M[3][3] = {};
    double b[3] = {};
    double tt = 0.0;
};

// The best x in [0, 1]^3 for M x = b (least squares), trying each variable free, at 0 or at 1;
// variables whose column is empty (nothing observes them) keep `fallback`. Returns the residual.
double solveBounded(const Normal3& e, const std::array<double, 3>& fallback, std::array<double, 3>& x) {
    double best = std::numeric_limits<double>::infinity();
    std::array<double, 3> bestX = fallback;
    for (int code = 0; code < 27; ++code) {
        int state[3] = {code % 3, (code / 3) % 3, code / 9}; // 0 free, 1 at 0, 2 at 1
        std::array<double, 3> v{};
        int freeIndex[3], n = 0;
        for (int i = 0; i < 3; ++i) {
            if (e.M[i][i] <= 1e-18) state[i] = 3; // unobserved
            if (state[i] == 0) freeIndex[n++] = i;
            v[static_cast<std::size_t>(i)] = state[i] == 2 ? 1.0 : state[i] == 3 ? fallback[static_cast<std::size_t>(i)] : 0.0;
        }
        // Solve the free variables with the others fixed (Gaussian elimination, partial pivoting).
        double A[3][4] = {};
        for (int r = 0; r < n; ++r) {
            const int i = freeIndex[r];
            double rhs = e.b[i];
            for (int j = 0; j < 3; ++j)
                if (state[j] != 0) rhs -= e.M[i][j] * v[static_cast<std::size_t>(j)];
            for (int cIndex = 0; cIndex < n; ++cIndex) A[r][cIndex] = e.M[i][freeIndex[cIndex]];
            A[r][n] = rhs;
        }
        bool singular = false;
        for (int col = 0; col < n && !singular; ++col) {
            int pivot = col;
            for (int r = col + 1; r < n; ++r)
                if (std::abs(A[r][col]) > std::abs(A[pivot][col])) pivot = r;
            if (std::abs(A[pivot][col]) < 1e-14) singular = true;
            for (int k = 0; k <= n && !singular; ++k) std::swap(A[col][k], A[pivot][k]);
            for (int r = 0; r < n && !singular; ++r) {
                if (r == col) continue;
                const double f = A[r][col] / A[col][col];
                for (int k = col; k <= n; ++k) A[r][k] -= f * A[col][k];
            }
        }
        if (singular) continue;
        bool inside = true;
        for (int r = 0; r < n; ++r) {
            const double value = A[r][n] / A[r][r];
            if (value < 0.0 || value > 1.0) inside = false;
            v[static_cast<std::size_t>(freeIndex[r])] = value;
        }
        if (!inside) continue;
        // Residual: tt - 2 x.b + x.M x.
        double residual = e.tt;
        for (int i = 0; i < 3; ++i) {
            residual -= 2.0 * v[static_cast<std::size_t>(i)] * e.b[i];
            for (int j = 0; j < 3; ++j) residual += v[static_cast<std::size_t>(i)] * e.M[i][j] * v[static_cast<std::size_t>(j)];
        }
        if (residual < best) {
            best = residual;
            bestX = v;
        }
    }
    x = bestX;
    return best;
}

struct Trial {
    double error = std::numeric_limits<double>::infinity();
    std::array<std::array<double, 3>, 3> x{}; // per channel: ka Oa, kd Od, ks Os
};

Trial evaluate(const Scene& scene, const Prepared3& p, float n, const std::array<std::array<double, 3>, 3>& fallback) {
    const double plainScale = lobeScale(scene.normalizeEnergy, scene.shading, n).specular;
    Normal3 eq[3];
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
        specular *= specularScale * glm::dvec3(s.specularMap);
        for (int c = 0; c < 3; ++c) {
            if (!s.used[static_cast<std::size_t>(c)]) continue;
            const double f[3] = {s.ambient[c], s.diffuse[c], specular[c]};
            const double w = s.weight[c], t = s.target[c];
            Normal3& e = eq[c];
            for (int a = 0; a < 3; ++a) {
                e.b[a] += w * f[a] * t;
                for (int b = 0; b < 3; ++b) e.M[a][b] += w * f[a] * f[b];
            }
            e.tt += w * t * t;
        }
    }
    Trial trial;
    trial.error = 0.0;
    for (int c = 0; c < 3; ++c) trial.error += solveBounded(eq[c], fallback[static_cast<std::size_t>(c)], trial.x[static_cast<std::size_t>(c)]);
    return trial;
}

Material materialOf(const Material& start, const Trial& t, float n) {
    glm::vec3 K[3];
    for (int term = 0; term < 3; ++term)
        for (int c = 0; c < 3; ++c) K[term][c] = static_cast<float>(t.x[static_cast<std::size_t>(c)][static_cast<std::size_t>(term)]);
    Material m = materialFromReflectances(start.name, K[0], K[1], K[2], n);
    m.d = start.d; // what the fit does not find: the opacity and the maps it held fixed
    m.maps = start.maps;
    // A term that is zero has no colour to tell: the start's colour stays (not a meaningless white).
    if (m.ka == 0.0f) m.Oa = start.Oa;
    if (m.kd == 0.0f) m.Od = start.Od;
    if (m.ks == 0.0f) m.Os = start.Os;
    return m;
}

} // namespace

glm::vec3 fitPrediction(const Scene& scene, const Material& material, const FitSample& s) {
    Material at = material; // with the sample's maps, by the MTL rule (materialAt's)
    at.Oa *= s.ambientMap;
    at.Od *= s.diffuseMap;
    at.Os *= s.specularMap;
    at.n = std::max(kShininessMin, at.n * s.shininessMap);
    return encodeOutput(scene.output, evaluateLighting(scene, at, s.position, s.normal, scene.camera.eye).sum());
}

FitResult fitMaterial(const Scene& scene, const Material& start, std::span<const FitSample> samples, const FitProgress& progress) {
    FitResult result;
    result.material = start;
    if (samples.empty()) return result;
    const Prepared3 p = prepare(scene, samples);
    std::array<std::array<double, 3>, 3> fallback{};
    for (int c = 0; c < 3; ++c)
        fallback[static_cast<std::size_t>(c)] = {start.ka * start.Oa[c], start.kd * start.Od[c], start.ks * start.Os[c]};

    const double logMin = std::log(static_cast<double>(kShininessMin)), logMax = std::log(static_cast<double>(kShininessMax));
    const int total = kGridSize + kRefinements;
    Trial best;
    double bestLog = std::log(static_cast<double>(std::clamp(start.n, kShininessMin, kShininessMax)));
    int bestIndex = 0;
    const auto tried = [&](double logN) {
        ++result.iterations;
        const Trial t = evaluate(scene, p, static_cast<float>(std::exp(logN)), fallback);
        if (t.error < best.error) {
            best = t;
            bestLog = logN;
        }
        return t.error;
    };
    const auto keepGoing = [&] { return !progress || progress(static_cast<float>(result.iterations) / static_cast<float>(total)); };

    // 1. The coarse grid, evenly in log n.
    for (int k = 0; k < kGridSize; ++k) {
        const double before = best.error;
        tried(logMin + (logMax - logMin) * k / (kGridSize - 1));
        if (best.error < before) bestIndex = k;
        if (!keepGoing()) {
            result.cancelled = true;
            break;
        }
    }
    // 2. Golden-section search between the best grid value's neighbours.
    if (!result.cancelled) {
        const double step = (logMax - logMin) / (kGridSize - 1);
        double lo = logMin + step * std::max(0, bestIndex - 1), hi = logMin + step * std::min(kGridSize - 1, bestIndex + 1);
        const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
        double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
        double f1 = tried(x1), f2 = tried(x2);
        for (int i = 2; i < kRefinements; ++i) {
            if (!keepGoing()) {
                result.cancelled = true;
                break;
            }
            if (f1 < f2) {
                hi = x2, x2 = x1, f2 = f1;
                x1 = hi - phi * (hi - lo);
                f1 = tried(x1);
            } else {
                lo = x1, x1 = x2, f1 = f2;
                x2 = lo + phi * (hi - lo);
                f2 = tried(x2);
            }
        }
    }
    const float n = std::clamp(static_cast<float>(std::exp(bestLog)), kShininessMin, kShininessMax);
    result.material = materialOf(start, best, n);

    // The fit's own error, in the output's encoding and 8-bit units.
    std::vector<double> worst;
    worst.reserve(samples.size());
    double squares = 0.0;
    for (const FitSample& s : samples) {
        const glm::vec3 shown = fitPrediction(scene, result.material, s);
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
