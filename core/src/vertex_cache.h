#pragma once
// Triangle order for the GPU's vertex cache: within each part (an index range), triangles are
// reordered so that vertices shared by neighbouring triangles are reused while still cached, which
// saves vertex shading and primitive assembly on llvmpipe. Tom Forsyth's greedy algorithm
// ("Linear-Speed Vertex Cache Optimisation", 2006), deterministic. The set of triangles and each
// triangle's winding stay as they were. A range where one vertex is in more than 1024 triangles
// (the hub of a huge fan) keeps its order: each step looks at every triangle of the cached
// vertices, which would make it quadratic there.
#include <cstdint>
#include <span>

namespace phong {

void optimizeVertexCacheOrder(std::span<std::uint32_t> indices, std::size_t vertexCount);

} // namespace phong
