#pragma once
// 8-bit RGB images, PNG files and the golden-image comparison used by --expect and the tests
// (after Filament's presubmit: a per-channel tolerance plus a fraction of pixels allowed over it).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace phong {

// The largest image side the program renders or reads (the headless --size limit, too).
inline constexpr int kMaxImageSide = 16384;

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; // row 0 at the top, 3 bytes per pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}
    std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
    const std::uint8_t* pixel(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

// Turns the image upside down in place: GL reads rows bottom first, images start at the top.
void flipRows(Image& image);

// The A/B split view: `left` in the columns before `column`, `right` from it on, and a divider
// of kSplitDividerColour over the two columns that meet there (at most 2 pixels wide; 1 at an
// image's edge). Both images have the same size.
inline constexpr std::uint8_t kSplitDividerColour[3] = {255, 255, 255};
Image splitImage(const Image& left, const Image& right, int column);

// Written atomically (temporary file, then rename). InputError naming the file on failure.
void writePng(const std::filesystem::path& path, const Image& image);
// InputError naming the file when it is missing or not a PNG.
Image readPng(const std::filesystem::path& path);

struct ImageTolerance {
    int channel = 2;             // a pixel differs when a channel differs by more than this (of 255)
    double maxFraction = 0.001;  // the images match while at most this fraction of pixels differ
};

struct ImageComparison {
    bool sizeMatches = true;
    std::size_t pixelsOver = 0; // pixels with a channel over the tolerance
    std::size_t pixels = 0;
    int maxDifference = 0;      // the largest channel difference seen
    bool matches = false;

    std::string summary() const; // "3 of 262144 pixels over 2/255 (0.0011 %), max difference 7"
};

// `diff`, when given, shows matching pixels as a dim grey copy and the ones over in red.
ImageComparison compareImages(const Image& actual, const Image& expected, const ImageTolerance& tolerance,
                              Image* diff = nullptr);

} // namespace phong
