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

void DrawnModel::setCulling(const Scene& scene) const {
    // Open meshes are drawn two-sided (their inside shows, lit with the flipped normal); closed
    // ones cull back faces, which halves llvmpipe's triangle setup. A mirroring transform would
    // turn the winding inside out, so it draws two-sided too.
    if (cullBackFaces_ && glm::determinant(glm::mat3(scene.transform.matrix())) > 0.0f) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
}

} // namespace phong
