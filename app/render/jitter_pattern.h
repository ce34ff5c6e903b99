#pragma once
// The sub-pixel camera offsets the viewport accumulates once the view is still
// (viewport_renderer.h). The pattern is the 16 cells of a 4x4 grid over the pixel, each sampled
// at its centre, visited in the order of the 4x4 Bayer matrix
//
//      0  8  2 10
//     12  4 14  6        (row 0 at the pixel's bottom, column 0 at its left)
//      3 11  1  9
//     15  7 13  5
//
// so that every prefix is spread over the pixel (the first four are one per quadrant). All
// sixteen, averaged, are exactly a 4x4 supersampled render box-filtered down: the centres of a
// four-times-larger image's pixels. That is the image the tests compare the converged one with.
#include <array>
#include <glm/vec2.hpp>

namespace phong {

inline constexpr int kAccumulationSamples = 16;

// The grid cell (column, row) of each sample, in the order drawn.
inline constexpr std::array<std::array<int, 2>, kAccumulationSamples> kJitterCells = {{
    {0, 0}, {2, 2}, {2, 0}, {0, 2}, {1, 1}, {3, 3}, {3, 1}, {1, 3},
    {1, 0}, {3, 2}, {3, 0}, {1, 2}, {0, 1}, {2, 3}, {2, 1}, {0, 3},
}};

// Sample `k`'s offset from the pixel's centre, in pixels (each coordinate +-1/8 or +-3/8).
constexpr glm::vec2 accumulationJitter(int k) {
    const auto& cell = kJitterCells[static_cast<std::size_t>(k % kAccumulationSamples)];
    return {(static_cast<float>(cell[0]) + 0.5f) / 4.0f - 0.5f, (static_cast<float>(cell[1]) + 0.5f) / 4.0f - 0.5f};
}

} // namespace phong
