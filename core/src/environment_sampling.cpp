#include "phong/core/environment_sampling.h"

#include "phong/core/environment_lighting.h"
#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace phong {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// The brightest luminance the bilinear radiance reaches over texel (x, y): its own and its eight
// neighbours' (across u wrapping, clamped at the poles). A dark texel beside the sun is drawn
// bright by the bilinear filter; weighting it by its own value alone would leave it to the lobe's
// samples, each then worth thousands of times the mean (a firefly in the converged view).
float footprintLuminance(const EnvironmentImage& image, int x, int y) {
    float brightest = 0.0f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int column = ((x + dx) % image.width + image.width) % image.width;
            const int row = std::clamp(y + dy, 0, image.height - 1);
            brightest = std::max(brightest, luminance(image.at(column, row)));
        }
    return brightest;
}

EnvironmentImage fitted(const EnvironmentImage& image) {
    int halvings = 0;
    while ((image.width >> halvings) > EnvironmentDistribution::kMaxWidth && (image.height >> halvings) > 1) ++halvings;
    return halvings > 0 ? downsampled(image, halvings) : image;
}

// An orthonormal frame with `axis` as its third vector (Duff et al. 2017, branchless).
glm::mat3 frameAbout(glm::vec3 axis) {
    const float sign = std::copysign(1.0f, axis.z);
    const float a = -1.0f / (sign + axis.z), b = axis.x * axis.y * a;
    return {glm::vec3(1.0f + sign * axis.x * axis.x * a, sign * b, -sign * axis.x), glm::vec3(b, sign + axis.y * axis.y * a, -axis.y),
            axis};
}

// A direction at cos(theta) = `cosTheta` from `axis`, at azimuth 2pi u.
glm::vec3 around(glm::vec3 axis, float cosTheta, float u) {
    const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta)), phi = 2.0f * kPi * u;
    return glm::normalize(frameAbout(axis) * glm::vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta));
}

// The first index whose CDF value exceeds u (the last when none does: u at 1 after rounding).
int firstAbove(const float* cdf, int count, float u) {
    const int i = static_cast<int>(std::upper_bound(cdf, cdf + count, u) - cdf);
    return std::min(i, count - 1);
}

} // namespace

EnvironmentDistribution::EnvironmentDistribution(const EnvironmentImage& image) : radiance_(fitted(image)) {
    const int w = radiance_.width, h = radiance_.height;
    const std::vector<float> omega = rowSolidAngles(w, h);
    probability_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    double total = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float weight = footprintLuminance(radiance_, x, y) * omega[static_cast<std::size_t>(y)];
            probability_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = weight;
            total += weight;
        }
    if (!(total > 0.0)) { // all black: by solid angle alone (uniform over the sphere)
        total = 0.0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                probability_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = omega[static_cast<std::size_t>(y)];
                total += omega[static_cast<std::size_t>(y)];
            }
    }
    for (float& p : probability_) p = static_cast<float>(p / total);
    rowCdf_.resize(static_cast<std::size_t>(h));
    columnCdf_.resize(probability_.size());
    double rows = 0.0;
    for (int y = 0; y < h; ++y) {
        double row = 0.0;
        const std::size_t first = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        for (int x = 0; x < w; ++x) row += probability_[first + static_cast<std::size_t>(x)];
        double running = 0.0;
        for (int x = 0; x < w; ++x) {
            running += probability_[first + static_cast<std::size_t>(x)];
            // A row that cannot be picked still gets a CDF (uniform), so every lookup is defined.
            columnCdf_[first + static_cast<std::size_t>(x)] =
                row > 0.0 ? static_cast<float>(running / row) : static_cast<float>(x + 1) / static_cast<float>(w);
        }
        columnCdf_[first + static_cast<std::size_t>(w - 1)] = 1.0f;
        rows += row;
        rowCdf_[static_cast<std::size_t>(y)] = static_cast<float>(rows);
    }
    rowCdf_.back() = 1.0f;
}

DirectionSample EnvironmentDistribution::sample(glm::vec2 u) const {
    const int w = radiance_.width, h = radiance_.height;
    const int y = firstAbove(rowCdf_.data(), h, u.y);
    const float rowBelow = y > 0 ? rowCdf_[static_cast<std::size_t>(y - 1)] : 0.0f;
    const float ty = std::clamp((u.y - rowBelow) / std::max(rowCdf_[static_cast<std::size_t>(y)] - rowBelow, 1e-30f), 0.0f, 1.0f);
    const float* row = columnCdf_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    const int x = firstAbove(row, w, u.x);
    const float columnBelow = x > 0 ? row[x - 1] : 0.0f;
    const float tx = std::clamp((u.x - columnBelow) / std::max(row[x] - columnBelow, 1e-30f), 0.0f, 1.0f);
    // Uniformly within the texel (in u and v): row y spans v from 1 - (y + 1) / h to 1 - y / h.
    const glm::vec2 uv((static_cast<float>(x) + tx) / static_cast<float>(w), 1.0f - (static_cast<float>(y) + ty) / static_cast<float>(h));
    const glm::vec3 d = equirectDirection(uv);
    return {d, pdf(d)};
}

float EnvironmentDistribution::pdf(glm::vec3 d) const {
    const int w = radiance_.width, h = radiance_.height;
    const glm::vec2 uv = equirectUv(d);
    const int x = std::clamp(static_cast<int>(uv.x * static_cast<float>(w)), 0, w - 1);
    const int y = std::clamp(static_cast<int>((1.0f - uv.y) * static_cast<float>(h)), 0, h - 1);
    const float p = probability_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
    // Uniform in (u, v) over the texel: dw = cos(latitude) 2pi du pi dv.
    const float cosLatitude = std::sqrt(std::max(0.0f, 1.0f - d.y * d.y));
    return p * static_cast<float>(w) * static_cast<float>(h) / (2.0f * kPi * kPi * std::max(cosLatitude, 1e-6f));
}

DirectionSample sampleCosine(glm::vec3 N, glm::vec2 u) {
    const glm::vec3 w = around(N, std::sqrt(1.0f - u.x), u.y);
    return {w, cosinePdf(N, w)};
}

float cosinePdf(glm::vec3 N, glm::vec3 w) { return std::max(glm::dot(N, w), 0.0f) / kPi; }

DirectionSample samplePhongLobe(glm::vec3 R, float n, glm::vec2 u) {
    const glm::vec3 w = around(R, std::pow(1.0f - u.x, 1.0f / (n + 1.0f)), u.y);
    return {w, phongLobePdf(R, n, w)};
}

float phongLobePdf(glm::vec3 R, float n, glm::vec3 w) {
    return (n + 1.0f) / (2.0f * kPi) * std::pow(std::max(glm::dot(R, w), 0.0f), n);
}

DirectionSample sampleBlinnLobe(glm::vec3 N, glm::vec3 V, float n, glm::vec2 u) {
    const glm::vec3 H = around(N, std::pow(1.0f - u.x, 1.0f / (n + 1.0f)), u.y);
    const glm::vec3 w = glm::normalize(2.0f * glm::dot(V, H) * H - V);
    return {w, blinnLobePdf(N, V, n, w)};
}

float blinnLobePdf(glm::vec3 N, glm::vec3 V, float n, glm::vec3 w) {
    const glm::vec3 sum = w + V;
    if (glm::dot(sum, sum) < 1e-12f) return 0.0f;
    const glm::vec3 H = glm::normalize(sum);
    const float NdotH = glm::dot(N, H), VdotH = glm::dot(V, H);
    if (NdotH <= 0.0f || VdotH <= 0.0f) return 0.0f;
    return (n + 1.0f) / (2.0f * kPi) * std::pow(NdotH, n) / (4.0f * VdotH);
}

std::vector<glm::vec2> stratifiedPoints(int count, std::uint32_t seed) {
    const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(std::max(count, 1)))));
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<glm::vec2> points;
    points.reserve(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i)
            points.emplace_back(std::min((static_cast<float>(i) + unit(random)) / static_cast<float>(side), 0.99999994f),
                                std::min((static_cast<float>(j) + unit(random)) / static_cast<float>(side), 0.99999994f));
    std::shuffle(points.begin(), points.end(), random);
    return points;
}

SampledEnvironmentLight sampleEnvironmentLight(const EnvironmentDistribution& distribution, const Scene& scene, glm::vec3 N,
                                               glm::vec3 V, float n, int samples, std::uint32_t seed) {
    const glm::mat3 toImage = unrotation(scene.environment.rotationDeg), toWorld = glm::transpose(toImage);
    const bool blinn = scene.shading == ShadingModel::BlinnPhong;
    const glm::vec3 R = 2.0f * glm::dot(N, V) * N - V;
    const auto radiance = [&](glm::vec3 world) { return distribution.radiance().sample(equirectUv(toImage * world)); };
    const auto environmentPdf = [&](glm::vec3 world) { return distribution.pdf(toImage * world); };
    const auto diffuseLobe = [&](glm::vec3 w) { return std::max(glm::dot(N, w), 0.0f); };
    const auto specularLobe = [&](glm::vec3 w) {
        if (glm::dot(N, w) <= 0.0f) return 0.0f;
        if (!blinn) return std::pow(std::max(glm::dot(R, w), 0.0f), n);
        return std::pow(std::max(glm::dot(N, glm::normalize(w + V)), 0.0f), n);
    };
    const auto lobePdf = [&](glm::vec3 w) { return blinn ? blinnLobePdf(N, V, n, w) : phongLobePdf(R, n, w); };

    const std::vector<glm::vec2> byImage = stratifiedPoints(samples, seed), byCosine = stratifiedPoints(samples, seed + 1),
                                 byLobe = stratifiedPoints(samples, seed + 2);
    glm::dvec3 diffuse(0.0), specular(0.0);
    for (std::size_t i = 0; i < byImage.size(); ++i) {
        const DirectionSample e = distribution.sample(byImage[i]);
        const glm::vec3 we = toWorld * e.direction;
        const glm::vec3 le = radiance(we);
        if (e.pdf > 0.0f) {
            diffuse += glm::dvec3(le * (diffuseLobe(we) / (e.pdf + cosinePdf(N, we))));
            specular += glm::dvec3(le * (specularLobe(we) / (e.pdf + lobePdf(we))));
        }
        const DirectionSample c = sampleCosine(N, byCosine[i]);
        if (c.pdf > 0.0f) diffuse += glm::dvec3(radiance(c.direction) * (diffuseLobe(c.direction) / (c.pdf + environmentPdf(c.direction))));
        const DirectionSample l = blinn ? sampleBlinnLobe(N, V, n, byLobe[i]) : samplePhongLobe(R, n, byLobe[i]);
        if (l.pdf > 0.0f)
            specular += glm::dvec3(radiance(l.direction) * (specularLobe(l.direction) / (l.pdf + environmentPdf(l.direction))));
    }
    const double scale = static_cast<double>(environmentFactor(scene)) / static_cast<double>(byImage.size());
    return {glm::vec3(diffuse * scale), glm::vec3(specular * scale)};
}

glm::vec3 sampleEnvironmentReflection(const EnvironmentDistribution& distribution, const Scene& scene, glm::vec3 N,
                                      const std::function<glm::vec3(glm::vec3 w)>& reflectance, int samples, std::uint32_t seed) {
    const glm::mat3 toImage = unrotation(scene.environment.rotationDeg), toWorld = glm::transpose(toImage);
    const auto radiance = [&](glm::vec3 world) { return distribution.radiance().sample(equirectUv(toImage * world)); };
    const auto reflected = [&](glm::vec3 w) {
        const float cosine = glm::dot(N, w);
        return cosine > 0.0f ? reflectance(w) * cosine : glm::vec3(0.0f);
    };
    const std::vector<glm::vec2> byImage = stratifiedPoints(samples, seed), byCosine = stratifiedPoints(samples, seed + 1);
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < byImage.size(); ++i) {
        const DirectionSample e = distribution.sample(byImage[i]);
        const glm::vec3 we = toWorld * e.direction;
        if (e.pdf > 0.0f) sum += glm::dvec3(radiance(we) * reflected(we) / (e.pdf + cosinePdf(N, we)));
        const DirectionSample c = sampleCosine(N, byCosine[i]);
        if (c.pdf > 0.0f)
            sum += glm::dvec3(radiance(c.direction) * reflected(c.direction) / (c.pdf + distribution.pdf(toImage * c.direction)));
    }
    return glm::vec3(sum * (static_cast<double>(environmentFactor(scene)) / static_cast<double>(byImage.size())));
}

EnvironmentShare SampledEnvironment::share(const Scene& scene, const Material& material, glm::vec3 N, glm::vec3 V) const {
    const SampledEnvironmentLight l = sampleEnvironmentLight(distribution_, scene, N, V, material.n, samples_, seed_);
    const LobeScale scale = lobeScale(scene.normalizeEnergy, scene.shading, material.n);
    return {scale.diffuse * material.kd * material.Od * l.diffuse, scale.specular * material.ks * material.Os * l.specular};
}

} // namespace phong
