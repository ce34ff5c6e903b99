#pragma once
// Welding by exact position: for each of `count` positions, the index of the first one equal to
// it (-0 and +0 alike). Files such as the Utah teapot, and the primitives, repeat positions along
// seams with other normals; smoothing and closedness both need them treated as one corner.
#include <cstdint>
#include <cstring>
#include <glm/vec3.hpp>
#include <unordered_map>
#include <vector>

namespace phong {

template <typename PositionAt> // glm::vec3 (std::uint32_t index)
std::vector<std::uint32_t> weldExactPositions(std::size_t count, PositionAt positionAt) {
    std::vector<std::uint32_t> first(count);
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> buckets;
    for (std::uint32_t i = 0; i < count; ++i) {
        const glm::vec3 p = positionAt(i) + glm::vec3(0.0f); // -0 becomes +0, so both hash alike
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof bits);
        const std::uint64_t h = (std::uint64_t(bits[0]) * 73856093u) ^ (std::uint64_t(bits[1]) * 19349663u) ^
                                (std::uint64_t(bits[2]) * 83492791u);
        std::uint32_t id = i;
        for (const std::uint32_t other : buckets[h])
            if (positionAt(other) == p) id = first[other];
        if (id == i) buckets[h].push_back(i);
        first[i] = id;
    }
    return first;
}

} // namespace phong
