#include "fit_samples.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phong {

bool maskAdmits(const Image& mask, int x, int y) {
    const std::uint8_t* m = mask.pixel(x, y);
    return static_cast<int>(m[0]) + m[1] + m[2] >= 3 * 128;
}

FitPixels fitPixels(const std::vector<PhongRenderer::SurfacePixel>& surfaces, int material, const Image& reference,
                    const Image* mask) {
    FitPixels out;
    out.samples.reserve(surfaces.size());
    out.positions.reserve(surfaces.size());
    for (const PhongRenderer::SurfacePixel& p : surfaces) {
        if (p.material != material || (mask && !maskAdmits(*mask, p.x, p.y))) continue;
        const std::uint8_t* r = reference.pixel(p.x, p.y);
        out.samples.push_back({p.position, p.normal, glm::vec3(r[0], r[1], r[2]) / 255.0f, p.ambientMap, p.diffuseMap, p.specularMap,
                               p.shininessMap});
        out.positions.emplace_back(p.x, p.y);
    }
    return out;
}

namespace {

Image boxFiltered(const Image& image, int factor) {
    Image out(image.width / factor, image.height / factor);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            int sum[3] = {0, 0, 0};
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx) {
                    const std::uint8_t* p = image.pixel(x * factor + dx, y * factor + dy);
                    for (int c = 0; c < 3; ++c) sum[c] += p[c];
                }
            const int n = factor * factor;
            for (int c = 0; c < 3; ++c) out.pixel(x, y)[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
        }
    return out;
}

} // namespace

FitImages boundedFitImages(Image reference, Image mask) {
    const int side = std::max(reference.width, reference.height);
    const int factor = (side + kMaxFitSide - 1) / kMaxFitSide;
    if (factor <= 1) return {std::move(reference), std::move(mask), 1};
    FitImages out{boxFiltered(reference, factor), Image(), factor};
    if (!mask.rgb.empty()) out.mask = boxFiltered(mask, factor);
    return out;
}

std::string fitTrustWarning(const std::vector<PhongRenderer::SurfacePixel>& surfaces, const Scene& scene, const Image& reference,
                            const Image* mask, double rmse) {
    std::string silhouette;
    if (!mask && !surfaces.empty()) {
        std::vector<bool> covered(static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height), false);
        for (const PhongRenderer::SurfacePixel& p : surfaces)
            covered[static_cast<std::size_t>(p.y) * static_cast<std::size_t>(reference.width) + static_cast<std::size_t>(p.x)] = true;
        const glm::vec3 background = encodeOutput(scene.output, scene.background) * 255.0f;
        std::size_t differing = 0;
        for (int y = 0; y < reference.height; ++y)
            for (int x = 0; x < reference.width; ++x) {
                const std::uint8_t* r = reference.pixel(x, y);
                bool unlikeBackground = false;
                for (int c = 0; c < 3; ++c) unlikeBackground |= std::abs(static_cast<float>(r[c]) - background[c]) > 2.5f;
                differing += unlikeBackground != covered[static_cast<std::size_t>(y) * static_cast<std::size_t>(reference.width) +
                                                         static_cast<std::size_t>(x)];
            }
        const double fraction = static_cast<double>(differing) / static_cast<double>(surfaces.size());
        if (fraction > kMaxSilhouetteMismatch) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "the reference's silhouette differs from the model's in %.0f %% of its pixels: the camera, the model "
                          "or its transform is not the reference's (or give a mask)",
                          fraction * 100.0);
            silhouette = text;
        }
    }
    if (!silhouette.empty()) return silhouette;
    if (rmse > kMaxTrustedRmse) {
        char text[240];
        std::snprintf(text, sizeof text,
                      "the fit's error (RMSE %.1f/255) is far above an 8-bit image's rounding: the lights, the shading model or "
                      "the output encoding is not the reference's, or the reference is not of one Phong material",
                      rmse);
        return text;
    }
    return "";
}

} // namespace phong
