#include "drawn_model.h"

#include "phong/core/material.h"

#include <algorithm>
#include <glm/mat3x3.hpp>

namespace phong {

void DrawnModel::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    mesh_ = GpuMesh(mesh);
    simplifiedParts_.clear();
    drawSimplified_ = false;
    parts_ = mesh.parts;
    if (parts_.empty()) parts_.push_back(MeshPart{"model", {}, 0, static_cast<std::uint32_t>(mesh.indices.size())});
    partMaterial_.assign(parts_.size(), 0);
    // Room for every part in its own group and range, full and simplified: grouping never allocates.
    groups_.clear();
    groups_.reserve(parts_.size());
    order_.assign(parts_.size(), 0);
    counts_.clear();
    counts_.reserve(2 * parts_.size());
    offsets_.clear();
    offsets_.reserve(2 * parts_.size());
    groupStarts_.assign(static_cast<std::size_t>(kMaxMaterials) + 1, 0);
    groupByMaterial();
    normalization_ = normalization;
    hasTexCoords_ = mesh.hasTexCoords;
    hasVertexColours_ = !mesh.colours.empty() && mesh.colours.size() == mesh.vertices.size();
    hasSecondTexCoords_ = !mesh.texCoords1.empty() && mesh.texCoords1.size() == mesh.vertices.size();
    // From the vertices themselves, not mesh.bounds: the deferred passes are cut to these bounds'
    // image (RenderFrame::coverageOf), so a MeshData whose maker left its bounds unset would lose
    // pixels.
    bounds_ = computeBounds(mesh.vertices);
    ++generation_;
    centres_.assign(parts_.size(), glm::vec3(0.0f));
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        glm::dvec3 sum(0.0);
        const MeshPart& part = parts_[p];
        for (std::uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount && i < mesh.indices.size(); ++i)
            sum += glm::dvec3(mesh.vertices[mesh.indices[i]].position);
        if (part.indexCount > 0) centres_[p] = glm::vec3(sum / static_cast<double>(part.indexCount));
    }
    translucentParts_.assign(parts_.size(), 0);
    for (std::size_t p = 0; p < parts_.size(); ++p) translucentParts_[p] = hasTranslucentVertices(mesh, parts_[p]) ? 1 : 0;
    // Culling is safe only where no back face can show; a mirroring normalization would flip it.
    cullBackFaces_ = mesh.closedOutward && glm::determinant(glm::mat3(normalization)) > 0.0f;
}

void DrawnModel::setSimplified(const SimplifiedMesh& simplified) {
    if (!mesh_ || simplified.parts.size() != parts_.size()) return; // made for another mesh
    mesh_.setSimplified(simplified.indices);
    simplifiedParts_ = simplified.parts;
    groupByMaterial(); // with the simplified ranges
}

void DrawnModel::groupByMaterial() {
    // A counting sort of the parts by material: stable, so each material's parts keep their order.
    const auto materialOf = [&](std::size_t part) {
        return static_cast<std::size_t>(std::clamp(partMaterial_[part], 0, kMaxMaterials - 1));
    };
    std::fill(groupStarts_.begin(), groupStarts_.end(), 0u);
    for (std::size_t i = 0; i < parts_.size(); ++i) ++groupStarts_[materialOf(i) + 1];
    for (std::size_t m = 1; m < groupStarts_.size(); ++m) groupStarts_[m] += groupStarts_[m - 1];
    for (std::size_t i = 0; i < parts_.size(); ++i) order_[groupStarts_[materialOf(i)]++] = static_cast<std::uint32_t>(i);
    // (groupStarts_[m] is now where material m's parts end.)
    groups_.clear();
    counts_.clear();
    offsets_.clear();
    for (std::size_t from = 0; from < order_.size();) {
        const GLint material = partMaterial_[order_[from]];
        std::size_t to = from + 1;
        while (to < order_.size() && partMaterial_[order_[to]] == material) ++to;
        MaterialGroup g{material, 0, 0, 0, 0};
        appendRanges(parts_, from, to, g.first, g.count);
        if (hasSimplified()) appendRanges(simplifiedParts_, from, to, g.simplifiedFirst, g.simplifiedCount);
        groups_.push_back(g);
        from = to;
    }
}

void DrawnModel::appendRanges(const std::vector<MeshPart>& parts, std::size_t from, std::size_t to, std::size_t& first,
                              std::size_t& count) {
    first = counts_.size();
    std::uint32_t start = 0, end = 0; // the range being joined: [start, end)
    for (std::size_t k = from; k < to; ++k) {
        const MeshPart& p = parts[order_[k]];
        if (p.indexCount == 0) continue;
        if (counts_.size() > first && p.firstIndex == end) {
            end += p.indexCount; // follows the last one: the same range
            counts_.back() = static_cast<GLsizei>(end - start);
            continue;
        }
        start = p.firstIndex, end = p.firstIndex + p.indexCount;
        counts_.push_back(static_cast<GLsizei>(p.indexCount));
        offsets_.push_back(reinterpret_cast<const void*>(static_cast<std::uintptr_t>(start) * mesh_.indexSize()));
    }
    count = counts_.size() - first;
}

void DrawnModel::drawGroup(const MaterialGroup& g) const {
    const std::size_t first = drawSimplified_ ? g.simplifiedFirst : g.first;
    const std::size_t count = drawSimplified_ ? g.simplifiedCount : g.count;
    if (count > 0) mesh_.drawRanges(counts_.data() + first, offsets_.data() + first, static_cast<GLsizei>(count), drawSimplified_);
}

void DrawnModel::drawPart(std::size_t part) const {
    const MeshPart& p = drawSimplified_ ? simplifiedParts_[part] : parts_[part];
    mesh_.drawRange(p.firstIndex, p.indexCount, drawSimplified_);
}

bool DrawnModel::cullsBackFaces(const Scene& scene) const {
    return cullBackFaces_ && glm::determinant(glm::mat3(scene.transform.matrix())) > 0.0f;
}

void DrawnModel::setCulling(const Scene& scene) const {
    // Open meshes are drawn two-sided (their inside shows, lit with the flipped normal); closed
    // ones cull back faces, which halves llvmpipe's triangle setup. A mirroring transform would
    // turn the winding inside out, so it draws two-sided too.
    if (cullsBackFaces(scene)) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
}

} // namespace phong
