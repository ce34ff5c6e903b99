#include "panorama_thumbnail.h"

#include "phong/core/display.h"
#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>

namespace phong {

Image panoramaThumbnail(const EnvironmentImage& panorama, int width) {
    width = std::max(2, std::min(width, panorama.width));
    const int height = std::max(1, width / 2);
    std::vector<glm::vec3> mean(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), glm::vec3(0.0f));
    // Each thumbnail texel: the mean of the source texels whose centres fall in it.
    for (int y = 0; y < height; ++y) {
        const int y0 = y * panorama.height / height, y1 = std::max(y0 + 1, (y + 1) * panorama.height / height);
        for (int x = 0; x < width; ++x) {
            const int x0 = x * panorama.width / width, x1 = std::max(x0 + 1, (x + 1) * panorama.width / width);
            glm::dvec3 sum(0.0);
            for (int sy = y0; sy < y1; ++sy)
                for (int sx = x0; sx < x1; ++sx) sum += glm::dvec3(panorama.at(sx, sy));
            mean[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
                glm::vec3(sum / static_cast<double>((y1 - y0) * (x1 - x0)));
        }
    }
    double logSum = 0.0;
    for (const glm::vec3& c : mean) logSum += std::log(1e-4 + 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b);
    const double logAverage = std::exp(logSum / static_cast<double>(mean.size()));
    const float exposure = static_cast<float>(0.18 / std::max(logAverage, 1e-6));
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 linear = mean[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
            const glm::vec3 shown = encodeOutput(OutputEncoding::Srgb, applyToneMap(ToneMap::Neutral, linear * exposure));
            std::uint8_t* p = image.pixel(x, y);
            for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::lround(shown[c] * 255.0f));
        }
    return image;
}

} // namespace phong
