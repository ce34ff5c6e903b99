#pragma once
// Triangle order for the GPU's vertex cache: within each part (an index range), triangles are
// reordered so that vertices shared by neighbouring triangles are reused while still cached, which
// saves vertex shading and primitive assembly on llvmpipe. meshoptimizer's
// meshopt_optimizeVertexCache (Forsyth's algorithm in its own linear-time form): measured against
// the hand-written Forsyth order it replaced, from the same shuffled triangles, it orders the bunny
// in 17 ms instead of 42 and the 2M-triangle grid in 0.96 s instead of 1.45, with the same or a
// lower miss ratio and the same frame time (docs/speed.md; tests/bench/vertex_order_bench.cpp).
// Deterministic; the set of triangles and each triangle's winding stay as they were. A range
// where one vertex is in more than 1,024 triangles keeps its order: meshoptimizer rescores every
// triangle of a vertex it uses, which made 100,000 faces around three positions take 19 s.
#include <cstdint>
#include <span>

namespace phong {

void optimizeVertexCacheOrder(std::span<std::uint32_t> indices, std::size_t vertexCount);

} // namespace phong
