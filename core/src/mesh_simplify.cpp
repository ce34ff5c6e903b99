#include "phong/core/mesh_simplify.h"

#include <algorithm>
#include <cstddef>
#include <meshoptimizer.h>

namespace phong {
namespace {

// Collapses may move a surface by up to this fraction of the model's size: a preview while
// dragging can afford a visible 1 % (the target count usually stops it first).
constexpr float kTargetError = 0.01f;
// Where the topology-keeping collapses stop at more than twice the target (a rough surface, whose
// every collapse moves it more than kTargetError), meshoptimizer's sloppy simplifier (a grid of
// cells, topology not kept) reaches the target instead, within this error.
constexpr float kSloppyError = 0.05f;

} // namespace

SimplifiedMesh simplifyForInteraction(const MeshData& mesh, std::size_t aboveTriangles, std::size_t targetTriangles) {
    SimplifiedMesh out;
    const std::size_t triangles = mesh.triangleCount();
    if (triangles <= aboveTriangles || mesh.vertices.empty()) return out;
    // Each index replaced by the first vertex at the same position: the simplifier then sees one
    // connected surface where the loader split vertices for their normals or texture coordinates.
    std::vector<std::uint32_t> welded(mesh.indices.size());
    meshopt_generateShadowIndexBuffer(welded.data(), mesh.indices.data(), mesh.indices.size(), mesh.vertices.data(),
                                      mesh.vertices.size(), sizeof(glm::vec3), sizeof(Vertex));
    const auto* positions = reinterpret_cast<const float*>(&mesh.vertices.front().position);
    const double ratio = static_cast<double>(targetTriangles) / static_cast<double>(triangles);

    std::vector<MeshPart> parts = mesh.parts;
    if (parts.empty()) parts.push_back(MeshPart{"model", {}, 0, static_cast<std::uint32_t>(mesh.indices.size())});
    std::vector<std::uint32_t> part;
    out.indices.reserve(3 * targetTriangles + 3 * parts.size());
    for (MeshPart& p : parts) {
        const std::size_t count = p.indexCount;
        const auto target = std::max<std::size_t>(3, static_cast<std::size_t>(static_cast<double>(count / 3) * ratio) * 3);
        part.resize(count);
        float error = 0.0f;
        std::size_t kept = count <= target
                               ? (std::copy_n(mesh.indices.begin() + p.firstIndex, count, part.begin()), count)
                               : meshopt_simplify(part.data(), welded.data() + p.firstIndex, count, positions,
                                                  mesh.vertices.size(), sizeof(Vertex), target, kTargetError, 0, &error);
        if (kept > 2 * target)
            kept = meshopt_simplifySloppy(part.data(), welded.data() + p.firstIndex, count, positions, mesh.vertices.size(),
                                          sizeof(Vertex), target, kSloppyError, &error);
        out.error = std::max(out.error, error);
        p.firstIndex = static_cast<std::uint32_t>(out.indices.size());
        p.indexCount = static_cast<std::uint32_t>(kept);
        out.indices.insert(out.indices.end(), part.begin(), part.begin() + static_cast<std::ptrdiff_t>(kept));
    }
    if (4 * out.triangleCount() > 3 * triangles) return {}; // not worth a second index buffer
    out.parts = std::move(parts);
    return out;
}

} // namespace phong
