#include "phong/core/lobe.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>

namespace phong {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr glm::vec3 kNormal{0.0f, 0.0f, 1.0f};

glm::vec3 lightFrom(float incidenceDeg) {
    const float i = glm::radians(incidenceDeg);
    return {-std::sin(i), 0.0f, std::cos(i)}; // at -incidence in the x-z plane
}

// A unit vector at angle `alpha` from `axis` and azimuth `beta` about it.
glm::vec3 around(glm::vec3 axis, float cosAlpha, float beta) {
    const glm::vec3 helper = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::normalize(glm::cross(helper, axis)), b = glm::cross(axis, t);
    const float sinAlpha = std::sqrt(std::max(0.0f, 1.0f - cosAlpha * cosAlpha));
    return cosAlpha * axis + sinAlpha * (std::cos(beta) * t + std::sin(beta) * b);
}

// The specular integral over V of max(0, c)^n (N.V) for the light L, where c is R.V (Phong) or
// N.H (Blinn-Phong), divided by cos theta_i. In coordinates centred on the lobe's axis (R for
// Phong, N in half-vector space for Blinn-Phong), with u = cos alpha the weight u^n du becomes
// ds / (n + 1) for s = u^(n+1): a midpoint rule in s and the azimuth is then smooth for any n.
double specularIntegral(ShadingModel shading, float n, glm::vec3 L) {
    constexpr int kRings = 512, kAzimuths = 256;
    const bool blinn = shading == ShadingModel::BlinnPhong;
    const glm::vec3 axis = blinn ? kNormal : 2.0f * glm::dot(L, kNormal) * kNormal - L;
    double sum = 0.0;
    for (int a = 0; a < kRings; ++a) {
        const double s = (a + 0.5) / kRings;
        const auto u = static_cast<float>(std::pow(s, 1.0 / (static_cast<double>(n) + 1.0)));
        for (int b = 0; b < kAzimuths; ++b) {
            const float beta = 2.0f * kPi * (static_cast<float>(b) + 0.5f) / kAzimuths;
            const glm::vec3 d = around(axis, u, beta);
            if (blinn) { // d is H: V is L mirrored about it, and dw_V = 4 (V.H) dw_H
                const float LdotH = glm::dot(L, d);
                if (LdotH <= 0.0f) continue;
                const glm::vec3 V = 2.0f * LdotH * d - L;
                const float NdotV = V.z;
                if (NdotV > 0.0f) sum += static_cast<double>(NdotV) * 4.0 * LdotH;
            } else if (d.z > 0.0f) {
                sum += d.z;
            }
        }
    }
    const double ds = 1.0 / kRings, dBeta = 2.0 * kPi / kAzimuths;
    return sum * ds * dBeta / (static_cast<double>(n) + 1.0) / static_cast<double>(L.z);
}

} // namespace

glm::vec3 reflectedIntensity(const Material& m, ShadingModel shading, bool normalizeEnergy, glm::vec3 L, glm::vec3 V) {
    const float LdotN = glm::dot(L, kNormal);
    // The horizon (theta = +-90) counts as above: cos(pi/2) in floats is a hair below 0.
    if (LdotN <= 0.0f || glm::dot(V, kNormal) < -1e-6f) return glm::vec3(0.0f);
    const LobeScale scale = lobeScale(normalizeEnergy, shading, m.n);
    const float specularCos =
        shading == ShadingModel::BlinnPhong ? glm::dot(kNormal, glm::normalize(L + V)) : glm::dot(2.0f * LdotN * kNormal - L, V);
    return scale.diffuse * m.kd * m.Od * LdotN + scale.specular * m.ks * m.Os * std::pow(std::max(specularCos, 0.0f), m.n);
}

std::vector<LobeSample> sampleLobe(const Material& m, ShadingModel shading, bool normalizeEnergy, float incidenceDeg) {
    const glm::vec3 L = lightFrom(incidenceDeg);
    std::vector<LobeSample> lobe;
    lobe.reserve(181);
    for (int theta = -90; theta <= 90; ++theta) {
        const float t = glm::radians(static_cast<float>(theta));
        lobe.push_back({theta, reflectedIntensity(m, shading, normalizeEnergy, L, {std::sin(t), 0.0f, std::cos(t)})});
    }
    return lobe;
}

std::vector<LobeSample> sampleLobe(const MerlTable& table, float incidenceDeg) {
    const glm::vec3 L = lightFrom(incidenceDeg);
    std::vector<LobeSample> lobe;
    lobe.reserve(181);
    for (int theta = -90; theta <= 90; ++theta) {
        const float t = glm::radians(static_cast<float>(theta));
        const glm::vec3 V(std::sin(t), 0.0f, std::cos(t));
        lobe.push_back({theta, table.lookup(glm::vec3(0.0f, 0.0f, 1.0f), L, V) * std::max(L.z, 0.0f)});
    }
    return lobe;
}

BrdfSlice brdfSlice(const MerlTable& table, const LobeBrdf& fit, int size) {
    BrdfSlice slice;
    slice.size = size;
    slice.measured.reserve(static_cast<std::size_t>(size * size));
    slice.fitted.reserve(static_cast<std::size_t>(size * size));
    const double phiD = std::numbers::pi / 2.0;
    for (int row = 0; row < size; ++row) {
        const double thetaD = (row + 0.5) / size * std::numbers::pi / 2.0;
        for (int column = 0; column < size; ++column) {
            const double thetaH = (column + 0.5) / size * std::numbers::pi / 2.0;
            // The pair of directions: the difference vector turned from the half vector's frame.
            const glm::dvec3 half(std::sin(thetaH), 0.0, std::cos(thetaH));
            const glm::dvec3 d(std::sin(thetaD) * std::cos(phiD), std::sin(thetaD) * std::sin(phiD), std::cos(thetaD));
            const glm::dvec3 in(d.x * half.z + d.z * half.x, d.y, -d.x * half.x + d.z * half.z);
            const glm::dvec3 out = 2.0 * glm::dot(in, half) * half - in;
            if (in.z <= 0.0 || out.z <= 0.0) {
                slice.measured.emplace_back(0.0f);
                slice.fitted.emplace_back(0.0f);
                continue;
            }
            slice.measured.push_back(table.lookup(in, out));
            const glm::dvec3 mirror(-in.x, -in.y, in.z);
            const BrdfSample at{0, 0.0, half.z, glm::dot(mirror, out)};
            slice.fitted.emplace_back(fit.diffuse / std::numbers::pi + fit.specular * fit.lobe(at));
        }
    }
    return slice;
}

glm::vec3 directionalAlbedo(const Material& m, ShadingModel shading, bool normalizeEnergy, float incidenceDeg) {
    const glm::vec3 L = lightFrom(std::clamp(incidenceDeg, 0.0f, 89.0f));
    const LobeScale scale = lobeScale(normalizeEnergy, shading, m.n);
    const auto specular = static_cast<float>(specularIntegral(shading, m.n, L));
    return scale.diffuse * m.kd * m.Od * kPi + scale.specular * m.ks * m.Os * specular;
}

} // namespace phong
