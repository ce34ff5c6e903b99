#include "phong/core/mesh.h"

#include "position_weld.h"

#include <glm/geometric.hpp>
#include <algorithm>
#include <vector>

namespace phong {

bool isClosedOutward(const MeshData& mesh) {
    if (mesh.indices.empty()) return false;
    const std::vector<std::uint32_t> id =
        weldExactPositions(mesh.vertices.size(), [&](std::uint32_t i) { return mesh.vertices[i].position; });
    // Closed and consistently wound: every directed edge once, and its reverse once.
    std::vector<std::uint64_t> edges;
    edges.reserve(mesh.indices.size());
    double volume = 0.0; // six times the signed volume: positive when wound outward
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const std::uint32_t c[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]], id[mesh.indices[t + 2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue; // degenerate: adds no edge
        for (int k = 0; k < 3; ++k) {
            edges.push_back((std::uint64_t(c[k]) << 32) | c[(k + 1) % 3]);
        }
        const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                         p = mesh.vertices[mesh.indices[t + 2]].position;
        volume += glm::dot(a, glm::cross(b, p));
    }
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
    for (const std::uint64_t edge : edges)
        if (!std::binary_search(edges.begin(), edges.end(), (edge << 32) | (edge >> 32))) return false;
    return volume > 0.0;
}

} // namespace phong
