#include "drawn_model.h"

#include <glm/mat3x3.hpp>

namespace phong {

void DrawnModel::setMesh(const MeshData& mesh, const glm::mat4& normalization) {
    mesh_ = GpuMesh(mesh);
    parts_ = mesh.parts;
    if (parts_.empty()) parts_.push_back(MeshPart{"model", {}, 0, static_cast<std::uint32_t>(mesh.indices.size())});
    partMaterial_.assign(parts_.size(), 0);
    normalization_ = normalization;
    hasTexCoords_ = mesh.hasTexCoords;
    bounds_ = mesh.bounds;
    ++generation_;
    centres_.assign(parts_.size(), glm::vec3(0.0f));
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        glm::dvec3 sum(0.0);
        const MeshPart& part = parts_[p];
        for (std::uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount && i < mesh.indices.size(); ++i)
            sum += glm::dvec3(mesh.vertices[mesh.indices[i]].position);
        if (part.indexCount > 0) centres_[p] = glm::vec3(sum / static_cast<double>(part.indexCount));
    }
    // Culling is safe only where no back face can show; a mirroring normalization would flip it.
    cullBackFaces_ = mesh.closedOutward && glm::determinant(glm::mat3(normalization)) > 0.0f;
}

void DrawnModel::drawParts(GLint materialIndexUniform) const {
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        glUniform1i(materialIndexUniform, partMaterial_[i]);
        drawPart(i);
    }
}

void DrawnModel::drawPart(std::size_t part) const {
    mesh_.drawRange(parts_[part].firstIndex, parts_[part].indexCount);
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
