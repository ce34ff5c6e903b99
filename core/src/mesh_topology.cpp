#include "phong/core/mesh.h"

#include <cstring>
#include <glm/geometric.hpp>
#include <unordered_map>

namespace phong {
namespace {

// Vertices at the same position are one corner: primitives and OBJ files repeat positions
// along seams (with other normals), which must not read as holes.
std::vector<std::uint32_t> cornerIds(const MeshData& mesh) {
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> buckets;
    std::vector<std::uint32_t> ids(mesh.vertices.size());
    for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 p = mesh.vertices[i].position + glm::vec3(0.0f); // -0 becomes +0
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof bits);
        const std::uint64_t h = (std::uint64_t(bits[0]) * 73856093u) ^ (std::uint64_t(bits[1]) * 19349663u) ^
                                (std::uint64_t(bits[2]) * 83492791u);
        std::uint32_t id = i;
        for (std::uint32_t other : buckets[h])
            if (mesh.vertices[other].position == p) id = ids[other];
        if (id == i) buckets[h].push_back(i);
        ids[i] = id;
    }
    return ids;
}

} // namespace

bool isClosedOutward(const MeshData& mesh) {
    if (mesh.indices.empty()) return false;
    const std::vector<std::uint32_t> id = cornerIds(mesh);
    // Each directed edge once, and its reverse once: closed and consistently wound.
    std::unordered_map<std::uint64_t, int> directed;
    double volume = 0.0; // six times the signed volume: positive when wound outward
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const std::uint32_t c[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]], id[mesh.indices[t + 2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue; // degenerate: adds no edge
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t edge = (std::uint64_t(c[k]) << 32) | c[(k + 1) % 3];
            if (++directed[edge] > 1) return false;
        }
        const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                         p = mesh.vertices[mesh.indices[t + 2]].position;
        volume += glm::dot(a, glm::cross(b, p));
    }
    for (const auto& [edge, count] : directed) {
        const std::uint64_t reverse = (edge << 32) | (edge >> 32);
        if (directed.find(reverse) == directed.end()) return false;
    }
    return volume > 0.0;
}

} // namespace phong
