#pragma once
// The model as every pass draws it: the uploaded mesh, its parts (index ranges of one vertex
// buffer), each part's material index for the current scene, and whether back faces may be culled.
// Uploaded by setMesh() only; the part-to-material table is refreshed by SceneUniforms each draw.
#include "gpu_mesh.h"

#include "phong/core/mesh.h"
#include "phong/core/scene.h"

#include <glm/mat4x4.hpp>
#include <vector>

namespace phong {

class DrawnModel {
public:
    void setMesh(const MeshData& mesh, const glm::mat4& normalization);
    explicit operator bool() const { return static_cast<bool>(mesh_); }

    const GpuMesh& mesh() const { return mesh_; }
    const std::vector<MeshPart>& parts() const { return parts_; }
    const glm::mat4& normalization() const { return normalization_; }
    std::vector<GLint>& partMaterials() { return partMaterial_; }
    const std::vector<GLint>& partMaterials() const { return partMaterial_; }

    bool hasTexCoords() const { return hasTexCoords_; }
    const Bounds& bounds() const { return bounds_; } // model space, before the normalization
    // Counts setMesh calls: what was drawn from an older mesh (a shadow map) is out of date.
    unsigned generation() const { return generation_; }

    // Draws every part's range, setting `materialIndexUniform` to its material first.
    void drawParts(GLint materialIndexUniform) const;
    // The same, calling beforePart(materialIndex) before each part (to bind its maps); a part
    // for which it returns false is not drawn (a blended one, in an opaque pass).
    template <typename BeforePart>
    void drawParts(GLint materialIndexUniform, BeforePart&& beforePart) const {
        for (std::size_t i = 0; i < parts_.size(); ++i) {
            if (!beforePart(partMaterial_[i])) continue;
            glUniform1i(materialIndexUniform, partMaterial_[i]);
            drawPart(i);
        }
    }
    // Each part's centre (the mean of its triangles' corners), in model space: blended parts are
    // drawn back to front by it.
    const std::vector<glm::vec3>& partCentres() const { return centres_; }
    void drawPart(std::size_t part) const;
    // Back-face culling where no back face can show (a closed mesh wound outward, no mirroring).
    void setCulling(const Scene& scene) const;
    bool cullsBackFaces(const Scene& scene) const;

private:
    GpuMesh mesh_;
    std::vector<MeshPart> parts_;
    std::vector<GLint> partMaterial_; // each part's material index, refreshed every draw (no allocation)
    glm::mat4 normalization_{1.0f};
    bool cullBackFaces_ = false; // the mesh is closed and wound outward: its back faces never show
    bool hasTexCoords_ = false;
    Bounds bounds_;
    unsigned generation_ = 0;
    std::vector<glm::vec3> centres_;
};

} // namespace phong
