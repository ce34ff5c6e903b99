#include "image.h"

#include "phong/core/atomic_file.h"
#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"
#include "phong/core/texture_image.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stb_image.h>

namespace phong {

void flipRows(Image& image) {
    const auto stride = static_cast<std::ptrdiff_t>(image.width) * 3;
    for (int y = 0; y < image.height / 2; ++y)
        std::swap_ranges(image.rgb.begin() + y * stride, image.rgb.begin() + (y + 1) * stride,
                         image.rgb.begin() + (image.height - 1 - y) * stride);
}

void writePng(const std::filesystem::path& path, const Image& image) {
    const std::string bytes = encodePng(image.width, image.height, 3, image.rgb.data());
    if (bytes.empty()) throw InputError(located(path.string(), "cannot encode PNG"));
    writeFileAtomically(path, bytes);
}

Image readPng(const std::filesystem::path& path) {
    const std::string bytes = readInputFile(path, InputKind::Image);
    int w = 0, h = 0, channels = 0;
    const int length = static_cast<int>(bytes.size());
    const auto* begin = reinterpret_cast<const stbi_uc*>(bytes.data());
    // The header alone can ask for gigabytes: refuse sizes no render of ours can have.
    if (stbi_info_from_memory(begin, length, &w, &h, &channels) && (w > kMaxImageSide || h > kMaxImageSide))
        throw InputError(located(path.string(), std::to_string(w) + "x" + std::to_string(h) + " is larger than " +
                                                    std::to_string(kMaxImageSide) + " pixels a side"));
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()),
                                          &w, &h, &channels, 3);
    if (!data) throw InputError(located(path.string(), std::string("not a readable image: ") + stbi_failure_reason()));
    Image image(w, h);
    std::copy(data, data + image.rgb.size(), image.rgb.begin());
    stbi_image_free(data);
    return image;
}

std::string ImageComparison::summary() const {
    if (!sizeMatches) return "image sizes differ";
    std::ostringstream s;
    s << pixelsOver << " of " << pixels << " pixels over tolerance ("
      << (pixels ? 100.0 * static_cast<double>(pixelsOver) / static_cast<double>(pixels) : 0.0)
      << " %), max difference " << maxDifference << "/255";
    return s.str();
}

ImageComparison compareImages(const Image& actual, const Image& expected, const ImageTolerance& tolerance, Image* diff) {
    ImageComparison result;
    if (actual.width != expected.width || actual.height != expected.height) {
        result.sizeMatches = false;
        if (diff) *diff = actual;
        return result;
    }
    result.pixels = static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
    if (diff) *diff = Image(actual.width, actual.height);
    for (std::size_t p = 0; p < result.pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(int(actual.rgb[p * 3 + c]) - int(expected.rgb[p * 3 + c])));
        result.maxDifference = std::max(result.maxDifference, worst);
        const bool over = worst > tolerance.channel;
        if (over) ++result.pixelsOver;
        if (diff) {
            std::uint8_t* out = &diff->rgb[p * 3];
            if (over) {
                out[0] = 255, out[1] = 0, out[2] = 0;
            } else {
                const auto grey = static_cast<std::uint8_t>((actual.rgb[p * 3] + actual.rgb[p * 3 + 1] + actual.rgb[p * 3 + 2]) / 9);
                out[0] = out[1] = out[2] = grey;
            }
        }
    }
    result.matches = static_cast<double>(result.pixelsOver) <= tolerance.maxFraction * static_cast<double>(result.pixels);
    return result;
}

Image splitImage(const Image& left, const Image& right, int column) {
    Image out = right;
    column = std::clamp(column, 0, out.width);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < column; ++x) std::copy_n(left.pixel(x, y), 3, out.pixel(x, y));
        for (int x = std::max(0, column - 1); x <= std::min(column, out.width - 1); ++x)
            std::copy_n(kSplitDividerColour, 3, out.pixel(x, y));
    }
    return out;
}

} // namespace phong
