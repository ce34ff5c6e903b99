#pragma once
// The copy of a large model the viewport draws while the user drags (DrawOptions::interactive):
// the same vertices, fewer triangles. meshoptimizer's simplifier collapses edges part by part, so
// each part keeps its material and its place, over the positions alone (the loader's vertices
// split at creases and texture seams, which would otherwise stop it there); the vertex kept at a
// collapse brings its normal and texture coordinates. A rough surface that those collapses cannot
// take near the target (every one moves it more than 1 %) gets meshoptimizer's sloppy simplifier
// instead (cells of a grid merged, topology not kept): a preview, drawn only while dragging. Made once per model, off the main thread
// (model_upload.h); the full mesh is drawn whenever nothing is being dragged.
#include "phong/core/mesh.h"

#include <cstdint>
#include <vector>

namespace phong {

// Models with more triangles than this are simplified: below it, a frame of any model drawn here
// costs less than a drag's frame budget on llvmpipe (docs/speed.md).
inline constexpr std::size_t kSimplifyAboveTriangles = 250'000;
// About how many triangles the simplified copy has.
inline constexpr std::size_t kSimplifiedTriangles = 100'000;

struct SimplifiedMesh {
    std::vector<std::uint32_t> indices; // into the model's own vertices
    std::vector<MeshPart> parts;        // the model's parts in order, with their ranges in `indices`
    float error = 0.0f;                 // meshoptimizer's largest relative error over the parts
    std::size_t triangleCount() const { return indices.size() / 3; }
    bool empty() const { return indices.empty(); }
};

// The simplified copy of `mesh` aiming at `targetTriangles`, or an empty one where `mesh` has at
// most `aboveTriangles` triangles, or where simplifying would not remove a quarter of them.
SimplifiedMesh simplifyForInteraction(const MeshData& mesh, std::size_t aboveTriangles = kSimplifyAboveTriangles,
                                      std::size_t targetTriangles = kSimplifiedTriangles);

} // namespace phong
