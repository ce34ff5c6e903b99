#include "vertex_cache.h"

#include <algorithm>
#include <meshoptimizer.h>
#include <vector>

namespace phong {
namespace {

// A vertex in more triangles than this (the hub of a huge fan, one face repeated) makes the
// optimiser slow: each triangle it emits rescores every triangle of its vertices, so 100,000
// faces around three positions took 19 s. Such a range keeps its order, as it did with the
// hand-written optimiser.
constexpr std::uint32_t kMaxValence = 1024;

void optimize(std::span<std::uint32_t> indices, std::size_t vertexCount) {
    std::vector<std::uint32_t> valence(vertexCount, 0);
    for (const std::uint32_t i : indices)
        if (++valence[i] > kMaxValence) return;
    meshopt_optimizeVertexCache(indices.data(), indices.data(), indices.size(), vertexCount);
}

} // namespace

void optimizeVertexCacheOrder(std::span<std::uint32_t> indices, std::size_t vertexCount) {
    if (indices.size() < 6) return;
    // A range that uses few of the mesh's vertices (one of many parts) is numbered with its own
    // vertices, so its cost is the range's and not the mesh's: 100,000 one-triangle parts would
    // otherwise each allocate state for every vertex. The numbering keeps the vertices' order, so
    // the triangle order that comes out is the same.
    if (vertexCount > indices.size()) {
        std::vector<std::uint32_t> vertices(indices.begin(), indices.end());
        std::sort(vertices.begin(), vertices.end());
        vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
        for (std::uint32_t& i : indices)
            i = static_cast<std::uint32_t>(std::lower_bound(vertices.begin(), vertices.end(), i) - vertices.begin());
        optimize(indices, vertices.size());
        for (std::uint32_t& i : indices) i = vertices[i];
        return;
    }
    optimize(indices, vertexCount);
}

} // namespace phong
