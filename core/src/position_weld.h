#pragma once
// Welding by exact position: for each of `count` positions, the index of the first one equal to
// it (-0 and +0 alike). Files such as the Utah teapot, and the primitives, repeat positions along
// seams with other normals; smoothing and closedness both need them treated as one corner.
// Sorting indices by position costs O(n log n) with two arrays, no per-position allocation: a
// 2-million-triangle scan welds in a fraction of a second.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <glm/vec3.hpp>
#include <numeric>
#include <tuple>
#include <vector>

namespace phong {

template <typename PositionAt> // glm::vec3 (std::uint32_t index)
std::vector<std::uint32_t> weldExactPositions(std::size_t count, PositionAt positionAt) {
    const auto key = [&](std::uint32_t i) {
        const glm::vec3 p = positionAt(i) + glm::vec3(0.0f); // -0 becomes +0, so both compare alike
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof bits);
        return std::make_tuple(bits[0], bits[1], bits[2]);
    };
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), 0u);
    // Equal positions end up adjacent, lowest index first.
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const auto ka = key(a), kb = key(b);
        return ka != kb ? ka < kb : a < b;
    });
    std::vector<std::uint32_t> first(count);
    for (std::size_t i = 0; i < count; ++i)
        first[order[i]] = i > 0 && key(order[i]) == key(order[i - 1]) ? first[order[i - 1]] : order[i];
    return first;
}

} // namespace phong
