// Ngan's error in BRDF space and the Phong and Blinn-Phong fits under it (measured_fit.h).
#include "phong/core/measured_fit.h"

#include "phong/core/lobe.h"
#include "phong/core/reference.h"

#include "fit_search.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phong {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kGridSize = 40;
constexpr int kRefinements = 30;
// Past this, a lobe's cosine^n is below 1e-30 of its peak: the sample adds nothing.
constexpr double kNegligibleLog = -69.0;

// The edges of theta_h's bin `i` (its square-root scale) and of theta_d's.
double thetaHEdge(int i) {
    const double t = static_cast<double>(i) / kMerlThetaHBins;
    return t * t * kPi / 2.0;
}
double thetaDEdge(int i) { return static_cast<double>(i) / kMerlThetaDBins * kPi / 2.0; }

} // namespace

std::vector<BrdfSample> brdfErrorSamples() {
    const double cosMax = std::cos(kNganMaxAngleDegrees * kPi / 180.0);
    const double phiStep = kPi / kMerlPhiDBins;
    std::vector<BrdfSample> samples;
    samples.reserve(kMerlBins / 2);
    for (int h = 0; h < kMerlThetaHBins; ++h) {
        const double hMeasure = std::cos(thetaHEdge(h)) - std::cos(thetaHEdge(h + 1));
        for (int d = 0; d < kMerlThetaDBins; ++d) {
            const double dMeasure = std::cos(2.0 * thetaDEdge(d)) - std::cos(2.0 * thetaDEdge(d + 1));
            const double measure = 2.0 * kPi * hMeasure * dMeasure * phiStep;
            for (int p = 0; p < kMerlPhiDBins; ++p) {
                const MerlBin bin{h, d, p};
                const HalfDiffAngles a = merlBinCentre(bin);
                const glm::dvec3 half(std::sin(a.thetaH), 0.0, std::cos(a.thetaH));
                const glm::dvec3 diff(std::sin(a.thetaD) * std::cos(a.phiD), std::sin(a.thetaD) * std::sin(a.phiD), std::cos(a.thetaD));
                // The difference vector turned back from the half vector's frame (about y by theta_h).
                const glm::dvec3 in(diff.x * half.z + diff.z * half.x, diff.y, -diff.x * half.x + diff.z * half.z);
                const glm::dvec3 out = 2.0 * (in.x * half.x + in.z * half.z) * half - in;
                if (in.z < cosMax || out.z < cosMax) continue;
                const glm::dvec3 mirror(-in.x, -in.y, in.z); // R, the reflection of the light about N
                samples.push_back({static_cast<std::uint32_t>(bin.index()), measure * (in.z * in.z + out.z * out.z), half.z,
                                   mirror.x * out.x + mirror.y * out.y + mirror.z * out.z});
            }
        }
    }
    return samples;
}

LobeBrdf LobeBrdf::normalised(glm::dvec3 diffuse, glm::dvec3 specular, double n, ShadingModel shading) {
    const bool half = shading == ShadingModel::BlinnPhong;
    return {diffuse, specular, n, lobeScale(true, half ? ShadingModel::BlinnPhong : ShadingModel::Phong, static_cast<float>(n)).specular, half};
}

double LobeBrdf::lobe(const BrdfSample& s) const {
    const double c = halfVector ? s.NdotH : s.RdotV;
    return c > 0.0 ? scale * std::pow(c, n) : 0.0;
}

double brdfError(const MerlTable& measured, std::span<const BrdfSample> samples, const LobeBrdf& model) {
    double sum = 0.0;
    for (const BrdfSample& s : samples) {
        const glm::dvec3 f = model.diffuse / kPi + model.specular * model.lobe(s);
        const glm::dvec3 difference = glm::dvec3(measured.values()[s.bin]) - f;
        sum += s.weight * (difference.x * difference.x + difference.y * difference.y + difference.z * difference.z);
    }
    return std::sqrt(sum);
}

namespace {

// A sample as the search needs it: sorted by its lobe cosine's log, largest first, so the
// samples a sharp lobe reaches come first and the rest are skipped.
struct SortedSample {
    double logCos;
    double weight;
    glm::dvec3 measured;
};

} // namespace

MeasuredFit fitMeasured(const MerlTable& measured, std::span<const BrdfSample> samples, ShadingModel shading, std::string name) {
    const bool half = shading == ShadingModel::BlinnPhong;
    std::vector<SortedSample> sorted;
    sorted.reserve(samples.size());
    // What does not depend on n: the diffuse lobe's sums and the measured values' squares.
    double diffuseDiffuse = 0.0;
    glm::dvec3 measuredDiffuse(0.0), measuredSquared(0.0);
    for (const BrdfSample& s : samples) {
        const glm::dvec3 m(measured.values()[s.bin]);
        diffuseDiffuse += s.weight / (kPi * kPi);
        measuredDiffuse += s.weight * m / kPi;
        measuredSquared += s.weight * m * m;
        const double c = half ? s.NdotH : s.RdotV;
        sorted.push_back({c > 0.0 ? std::log(c) : -HUGE_VAL, s.weight, m});
    }
    std::stable_sort(sorted.begin(), sorted.end(), [](const SortedSample& a, const SortedSample& b) { return a.logCos > b.logCos; });

    // The channels' normal equations at one n (x: unused ambient, diffuse albedo, specular colour).
    const auto equations = [&](double n, std::array<fitting::Normal3, 3>& eq) {
        const double scale = LobeBrdf::normalised({}, {}, n, shading).scale;
        double lobeLobe = 0.0, lobeSum = 0.0;
        glm::dvec3 measuredLobe(0.0);
        for (const SortedSample& s : sorted) {
            const double exponent = n * s.logCos;
            if (exponent < kNegligibleLog) break;
            const double lobe = std::exp(exponent);
            lobeLobe += s.weight * lobe * lobe;
            lobeSum += s.weight * lobe;
            measuredLobe += s.weight * lobe * s.measured;
        }
        for (int c = 0; c < 3; ++c) {
            fitting::Normal3& e = eq[static_cast<std::size_t>(c)];
            e = {};
            e.M[1][1] = diffuseDiffuse;
            e.M[1][2] = e.M[2][1] = scale * lobeSum / kPi;
            e.M[2][2] = scale * scale * lobeLobe;
            e.b[1] = measuredDiffuse[c];
            e.b[2] = scale * measuredLobe[c];
            e.tt = measuredSquared[c];
        }
        return scale;
    };
    const auto solve = [&](double n, std::array<std::array<double, 3>, 3>& x) {
        std::array<fitting::Normal3, 3> eq;
        equations(n, eq);
        double residual = 0.0;
        for (std::size_t c = 0; c < 3; ++c) residual += fitting::solveBounded(eq[c], {0.0, 0.0, 0.0}, x[c]);
        return residual;
    };

    std::array<std::array<double, 3>, 3> x{};
    const double logMin = std::log(static_cast<double>(kShininessMin)), logMax = std::log(static_cast<double>(kShininessMax));
    const fitting::LogSearch search =
        fitting::searchLogScale(logMin, logMax, kGridSize, kRefinements, [&](double logN) { return solve(std::exp(logN), x); });
    const double n = std::exp(search.bestLog);
    solve(n, x);

    MeasuredFit fit;
    fit.evaluations = search.evaluations + 1;
    glm::dvec3 diffuse, specular;
    for (int c = 0; c < 3; ++c) {
        diffuse[c] = x[static_cast<std::size_t>(c)][1];
        specular[c] = x[static_cast<std::size_t>(c)][2];
    }
    fit.brdf = LobeBrdf::normalised(diffuse, specular, n, shading);
    fit.error = brdfError(measured, samples, fit.brdf);
    const glm::vec3 kdOd(diffuse), ksOs(specular);
    fit.material = materialFromReflectances(std::move(name), kdOd, kdOd, ksOs, static_cast<float>(n));
    // The ambient term: what the lobes reflect of a uniform light seen along the normal, as a
    // measured material's is (measuredMaterial), so the two agree in the shade.
    const SplitReflectance ambient = splitReflectance(directionalAlbedo(fit.material, shading, true, 0.0f));
    fit.material.Oa = ambient.colour;
    fit.material.ka = ambient.coefficient;
    return fit;
}

} // namespace phong
