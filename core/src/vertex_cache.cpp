#include "vertex_cache.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace phong {
namespace {

constexpr int kCacheSize = 32;
constexpr std::uint32_t kMaxValence = 1024;
constexpr float kLastTriangleScore = 0.75f; // the three vertices of the triangle just added
constexpr float kCacheDecayPower = 1.5f;
constexpr float kValenceBoostScale = 2.0f; // vertices with few triangles left go first,
constexpr float kValenceBoostPower = 0.5f; // so no lone triangles are left behind

struct VertexState {
    int cachePosition = -1; // -1: not in the simulated cache
    std::uint32_t trianglesLeft = 0;
    std::uint32_t firstTriangle = 0; // into `triangleLists`
    float score = 0.0f;
};

float vertexScore(const VertexState& v) {
    if (v.trianglesLeft == 0) return -1.0f;
    float score = 0.0f;
    if (v.cachePosition >= 0) {
        if (v.cachePosition < 3) {
            score = kLastTriangleScore;
        } else {
            const float scaled = 1.0f - static_cast<float>(v.cachePosition - 3) / static_cast<float>(kCacheSize - 3);
            score = std::pow(scaled, kCacheDecayPower);
        }
    }
    return score + kValenceBoostScale * std::pow(static_cast<float>(v.trianglesLeft), -kValenceBoostPower);
}

void optimizeInPlace(std::span<std::uint32_t> indices, std::size_t vertexCount);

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
        optimizeInPlace(indices, vertices.size());
        for (std::uint32_t& i : indices) i = vertices[i];
        return;
    }
    optimizeInPlace(indices, vertexCount);
}

namespace {

void optimizeInPlace(std::span<std::uint32_t> indices, std::size_t vertexCount) {
    const std::size_t triangleCount = indices.size() / 3;
    if (triangleCount < 2) return;
    std::vector<VertexState> vertices(vertexCount);
    for (const std::uint32_t i : indices)
        if (++vertices[i].trianglesLeft > kMaxValence) return; // a hub: keep the order (see the header)
    // Each vertex's triangles, as one flat list; entries of added triangles are removed by
    // swapping them past the end of the vertex's live range.
    std::vector<std::uint32_t> triangleLists(indices.size());
    std::uint32_t offset = 0;
    for (VertexState& v : vertices) {
        v.firstTriangle = offset;
        offset += v.trianglesLeft;
        v.trianglesLeft = 0;
    }
    for (std::size_t t = 0; t < triangleCount; ++t)
        for (int k = 0; k < 3; ++k) {
            VertexState& v = vertices[indices[3 * t + k]];
            triangleLists[v.firstTriangle + v.trianglesLeft++] = static_cast<std::uint32_t>(t);
        }
    for (VertexState& v : vertices) v.score = vertexScore(v);
    std::vector<float> triangleScore(triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t)
        triangleScore[t] = vertices[indices[3 * t]].score + vertices[indices[3 * t + 1]].score + vertices[indices[3 * t + 2]].score;

    std::vector<bool> added(triangleCount, false);
    std::vector<std::uint32_t> order;
    order.reserve(triangleCount);
    std::array<std::uint32_t, kCacheSize + 3> cache{};
    int cacheUsed = 0;
    std::size_t scan = 0; // the next triangle to look at when the cache offers none
    std::int64_t best = -1;
    while (order.size() < triangleCount) {
        if (best < 0) { // nothing in the cache's triangles: the first triangle not yet added
            while (added[scan]) ++scan;
            best = static_cast<std::int64_t>(scan);
        }
        const auto t = static_cast<std::uint32_t>(best);
        added[t] = true;
        order.push_back(t);
        // The triangle's vertices go to the front of the cache; the rest move back.
        std::array<std::uint32_t, kCacheSize + 3> next{};
        int nextUsed = 0;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t index = indices[3 * t + k];
            next[static_cast<std::size_t>(nextUsed++)] = index;
            VertexState& v = vertices[index];
            // Remove t from the vertex's live triangles.
            for (std::uint32_t i = 0; i < v.trianglesLeft; ++i)
                if (triangleLists[v.firstTriangle + i] == t) {
                    std::swap(triangleLists[v.firstTriangle + i], triangleLists[v.firstTriangle + v.trianglesLeft - 1]);
                    --v.trianglesLeft;
                    break;
                }
        }
        for (int i = 0; i < cacheUsed; ++i) {
            const std::uint32_t index = cache[static_cast<std::size_t>(i)];
            if (index != next[0] && index != next[1] && index != next[2]) next[static_cast<std::size_t>(nextUsed++)] = index;
        }
        for (int i = 0; i < nextUsed; ++i) vertices[next[static_cast<std::size_t>(i)]].cachePosition = i < kCacheSize ? i : -1;
        // Rescore what is (or just fell out of) the cache, and the triangles around it; the best
        // of those is next.
        for (int i = 0; i < nextUsed; ++i) {
            VertexState& v = vertices[next[static_cast<std::size_t>(i)]];
            const float before = v.score;
            v.score = vertexScore(v);
            for (std::uint32_t j = 0; j < v.trianglesLeft; ++j) triangleScore[triangleLists[v.firstTriangle + j]] += v.score - before;
        }
        best = -1;
        float bestScore = -1.0f;
        for (int i = 0; i < std::min(nextUsed, kCacheSize); ++i) {
            const VertexState& v = vertices[next[static_cast<std::size_t>(i)]];
            for (std::uint32_t j = 0; j < v.trianglesLeft; ++j) {
                const std::uint32_t u = triangleLists[v.firstTriangle + j];
                if (triangleScore[u] > bestScore) {
                    bestScore = triangleScore[u];
                    best = u;
                }
            }
        }
        cacheUsed = std::min(nextUsed, kCacheSize);
        std::copy_n(next.begin(), cacheUsed, cache.begin());
    }
    std::vector<std::uint32_t> reordered(indices.size());
    for (std::size_t i = 0; i < triangleCount; ++i) std::copy_n(indices.begin() + 3 * order[i], 3, reordered.begin() + 3 * i);
    std::copy(reordered.begin(), reordered.end(), indices.begin());
}

} // namespace
} // namespace phong
