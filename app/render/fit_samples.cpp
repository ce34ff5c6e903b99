#include "fit_samples.h"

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
        out.samples.push_back({p.position, p.normal, glm::vec3(r[0], r[1], r[2]) / 255.0f});
        out.positions.emplace_back(p.x, p.y);
    }
    return out;
}

} // namespace phong
