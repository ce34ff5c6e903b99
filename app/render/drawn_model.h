#pragma once
// The model as every pass draws it: the uploaded mesh, its parts (index ranges of one vertex
// buffer), each part's material index for the current scene, and whether back faces may be culled.
// Uploaded by setMesh() only; the part-to-material table is refreshed by SceneUniforms each draw.
#include "gpu_mesh.h"

#include "phong/core/mesh.h"
#include "phong/core/mesh_simplify.h"
#include "phong/core/scene.h"

#include <glm/mat4x4.hpp>
#include <vector>

namespace phong {

class DrawnModel {
public:
    void setMesh(const MeshData& mesh, const glm::mat4& normalization);
    // The simplified copy of this mesh (mesh_simplify.h; its parts in the same order), drawn by
    // every drawPart while useSimplified(true) holds. Dropped by the next setMesh.
    void setSimplified(const SimplifiedMesh& simplified);
    bool hasSimplified() const { return !simplifiedParts_.empty(); }
    // For one draw's camera passes (PhongRenderer::draw sets it and clears it again).
    void useSimplified(bool on) { drawSimplified_ = on && hasSimplified(); }
    explicit operator bool() const { return static_cast<bool>(mesh_); }

    const GpuMesh& mesh() const { return mesh_; }
    // Every triangle in one call (the wireframe overlay): the simplified copy's while
    // useSimplified(true) holds, as the surface under it is.
    void drawAllTriangles() const { mesh_.draw(drawSimplified_); }
    const std::vector<MeshPart>& parts() const { return parts_; }
    const glm::mat4& normalization() const { return normalization_; }
    std::vector<GLint>& partMaterials() { return partMaterial_; }
    const std::vector<GLint>& partMaterials() const { return partMaterial_; }

    bool hasTexCoords() const { return hasTexCoords_; }
    // The mesh carries vertex colours (MeshData::colours): the textured programs apply them.
    bool hasVertexColours() const { return hasVertexColours_; }
    // Whether a vertex of `part` has a colour whose alpha is below 1 (it is part of the opacity).
    bool partHasTranslucentVertices(std::size_t part) const { return translucentParts_[part] != 0; }
    // The mesh carries a second set of texture coordinates (MeshData::texCoords1).
    bool hasSecondTexCoords() const { return hasSecondTexCoords_; }
    const Bounds& bounds() const { return bounds_; } // of the vertices, model space, before the normalization
    // Counts setMesh calls: what was drawn from an older mesh (a shadow map) is out of date.
    unsigned generation() const { return generation_; }

    // Draws every part, setting `materialIndexUniform` to its material first. Parts are drawn by
    // material, not one by one: each material's parts are one glMultiDrawElements (ranges that
    // follow each other in the index buffer joined into one), so a model of 10,000 objects in a
    // few materials costs a few calls, not 10,000 (docs/speed.md). Within a material the parts keep
    // their order. Call groupByMaterial() after the part materials change (SceneUniforms does).
    void drawParts(GLint materialIndexUniform) const {
        drawParts(materialIndexUniform, [](int) { return true; });
    }
    // The same, calling beforePart(materialIndex) before each material's parts (to bind its maps);
    // a material for which it returns false is not drawn (a blended one, in an opaque pass).
    template <typename BeforePart>
    void drawParts(GLint materialIndexUniform, BeforePart&& beforePart) const {
        for (const MaterialGroup& g : groups_) {
            if (!beforePart(g.material)) continue;
            glUniform1i(materialIndexUniform, g.material);
            drawGroup(g);
        }
    }
    // Sorts the parts into groups_ by their material (partMaterials()); allocates nothing after setMesh.
    void groupByMaterial();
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
    bool hasVertexColours_ = false;
    std::vector<char> translucentParts_; // per part: partHasTranslucentVertices
    bool hasSecondTexCoords_ = false;
    Bounds bounds_;
    unsigned generation_ = 0;
    std::vector<glm::vec3> centres_;
    std::vector<MeshPart> simplifiedParts_; // empty: no simplified copy
    bool drawSimplified_ = false;

    // One material's parts as glMultiDrawElements draws them: [first, first + count) of the
    // full mesh's ranges (counts_, offsets_) and of the simplified copy's.
    struct MaterialGroup {
        GLint material;
        std::size_t first, count, simplifiedFirst, simplifiedCount;
    };
    void drawGroup(const MaterialGroup& g) const;
    // Appends the ranges of `parts` (in `order`) to counts and offsets, joining neighbours.
    void appendRanges(const std::vector<MeshPart>& parts, std::size_t from, std::size_t to, std::size_t& first,
                      std::size_t& count);
    std::vector<MaterialGroup> groups_;
    std::vector<std::uint32_t> order_;  // part indices sorted by material, then by index
    std::vector<GLsizei> counts_;       // index counts, for glMultiDrawElements
    std::vector<const void*> offsets_;  // byte offsets into the element buffer
    std::vector<std::uint32_t> groupStarts_; // the counting sort's buckets, one per material index
};

} // namespace phong
