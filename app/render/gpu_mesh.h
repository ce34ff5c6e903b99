#pragma once
// A mesh in GPU memory: position, normal and texture coordinates interleaved; 16-bit indices where the vertex count
// allows (less to fetch per triangle), 32-bit otherwise. Uploaded once per model. The tangent
// frames (attribute 3), where the mesh has them, are a buffer of their own: an untextured model
// fetches what it did before. So are the vertex colours (attribute 4); a mesh without them draws
// with the attribute's constant white. The second texture coordinates (attribute 5) likewise; a
// mesh without them reads its first set there.
#include "gl_handle.h"
#include "phong/core/mesh.h"

#include <vector>

namespace phong {

class GpuMesh {
public:
    GpuMesh() = default;
    explicit GpuMesh(const MeshData& mesh);

    // Every triangle in one call: the simplified copy's with `simplified` (and one uploaded).
    void draw(bool simplified = false) const;
    // The triangles of indices [first, first + count): one part. With `simplified`, of the
    // simplified copy's indices (setSimplified) instead.
    void drawRange(std::uint32_t first, std::uint32_t count, bool simplified = false) const;
    // Several ranges in one call: counts[i] indices from byte offsets[i] (indexSize() each).
    void drawRanges(const GLsizei* counts, const void* const* offsets, GLsizei ranges, bool simplified = false) const;
    std::size_t indexSize() const { return indexType_ == GL_UNSIGNED_SHORT ? 2u : 4u; }
    // A second index buffer over the same vertices (mesh_simplify.h), drawn by drawRange(..., true).
    void setSimplified(const std::vector<std::uint32_t>& indices);
    GLsizei indexCount() const { return indexCount_; }
    explicit operator bool() const { return static_cast<bool>(vertexArray_); }

private:
    gl::VertexArray vertexArray_;
    gl::Buffer vertices_;
    gl::Buffer indices_;
    gl::Buffer tangents_;
    gl::Buffer colours_;
    gl::Buffer texCoords1_;
    gl::VertexArray simplifiedArray_; // the same vertex buffers, the simplified copy's indices
    gl::Buffer simplifiedIndices_;
    GLsizei indexCount_ = 0;
    GLsizei simplifiedIndexCount_ = 0;
    GLenum indexType_ = GL_UNSIGNED_INT;
};

} // namespace phong
