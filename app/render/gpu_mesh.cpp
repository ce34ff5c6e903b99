#include "gpu_mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phong {

namespace {

// Position, normal and texture coordinates from `vertices`, and the tangents, colours and second
// texture coordinates where there are some; without a second set, attribute 5 reads the first.
void bindAttributes(GLuint vertices, GLuint tangents, GLuint colours, GLuint texCoords1) {
    glBindBuffer(GL_ARRAY_BUFFER, vertices);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, uv)));
    glEnableVertexAttribArray(5);
    if (texCoords1 != 0) {
        glBindBuffer(GL_ARRAY_BUFFER, texCoords1);
        glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    } else {
        glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, uv)));
    }
    if (tangents != 0) {
        glBindBuffer(GL_ARRAY_BUFFER, tangents);
        glEnableVertexAttribArray(3);
        glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    }
    if (colours != 0) {
        glBindBuffer(GL_ARRAY_BUFFER, colours);
        glEnableVertexAttribArray(4);
        glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    }
}

// A disabled attribute reads the context's current value, not the vertex array's: white, for a
// mesh without colours, set before each of its draws.
void whiteWithoutColours(const gl::Buffer& colours) {
    if (!colours) glVertexAttrib4f(4, 1.0f, 1.0f, 1.0f, 1.0f);
}

// Indices into the bound element buffer: 16-bit where `narrow`.
void uploadIndices(const std::vector<std::uint32_t>& indices, bool narrow) {
    if (narrow) {
        const std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(shorts.size() * sizeof(std::uint16_t)), shorts.data(),
                     GL_STATIC_DRAW);
    } else {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                     GL_STATIC_DRAW);
    }
}

} // namespace

GpuMesh::GpuMesh(const MeshData& mesh)
    : vertexArray_(gl::VertexArray::create()), vertices_(gl::Buffer::create()), indices_(gl::Buffer::create()),
      indexCount_(static_cast<GLsizei>(mesh.indices.size())) {
    glBindVertexArray(vertexArray_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    if (mesh.tangents.size() == mesh.vertices.size() && !mesh.tangents.empty()) {
        tangents_ = gl::Buffer::create();
        glBindBuffer(GL_ARRAY_BUFFER, tangents_.id());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.tangents.size() * sizeof(glm::vec4)), mesh.tangents.data(),
                     GL_STATIC_DRAW);
    }
    if (mesh.colours.size() == mesh.vertices.size() && !mesh.colours.empty()) {
        colours_ = gl::Buffer::create();
        glBindBuffer(GL_ARRAY_BUFFER, colours_.id());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.colours.size() * sizeof(glm::vec4)), mesh.colours.data(),
                     GL_STATIC_DRAW);
    }
    if (mesh.texCoords1.size() == mesh.vertices.size() && !mesh.texCoords1.empty()) {
        texCoords1_ = gl::Buffer::create();
        glBindBuffer(GL_ARRAY_BUFFER, texCoords1_.id());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.texCoords1.size() * sizeof(glm::vec2)), mesh.texCoords1.data(),
                     GL_STATIC_DRAW);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    if (mesh.vertices.size() <= 0xFFFF) indexType_ = GL_UNSIGNED_SHORT;
    uploadIndices(mesh.indices, indexType_ == GL_UNSIGNED_SHORT);
    bindAttributes(vertices_.id(), tangents_ ? tangents_.id() : 0, colours_ ? colours_.id() : 0, texCoords1_ ? texCoords1_.id() : 0);
    glBindVertexArray(0);
}

void GpuMesh::setSimplified(const std::vector<std::uint32_t>& indices) {
    simplifiedArray_ = gl::VertexArray::create();
    simplifiedIndices_ = gl::Buffer::create();
    glBindVertexArray(simplifiedArray_.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, simplifiedIndices_.id());
    uploadIndices(indices, indexType_ == GL_UNSIGNED_SHORT);
    simplifiedIndexCount_ = static_cast<GLsizei>(indices.size());
    bindAttributes(vertices_.id(), tangents_ ? tangents_.id() : 0, colours_ ? colours_.id() : 0, texCoords1_ ? texCoords1_.id() : 0);
    glBindVertexArray(0);
}

void GpuMesh::drawRanges(const GLsizei* counts, const void* const* offsets, GLsizei ranges, bool simplified) const {
    whiteWithoutColours(colours_);
    glBindVertexArray(simplified && simplifiedArray_ ? simplifiedArray_.id() : vertexArray_.id());
    glMultiDrawElements(GL_TRIANGLES, counts, indexType_, offsets, ranges);
    glBindVertexArray(0);
}

void GpuMesh::draw(bool simplified) const {
    const bool copy = simplified && simplifiedArray_;
    whiteWithoutColours(colours_);
    glBindVertexArray(copy ? simplifiedArray_.id() : vertexArray_.id());
    glDrawElements(GL_TRIANGLES, copy ? simplifiedIndexCount_ : indexCount_, indexType_, nullptr);
    glBindVertexArray(0);
}

void GpuMesh::drawRange(std::uint32_t first, std::uint32_t count, bool simplified) const {
    const std::size_t indexSize = indexType_ == GL_UNSIGNED_SHORT ? sizeof(std::uint16_t) : sizeof(std::uint32_t);
    whiteWithoutColours(colours_);
    glBindVertexArray(simplified && simplifiedArray_ ? simplifiedArray_.id() : vertexArray_.id());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), indexType_,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * indexSize));
    glBindVertexArray(0);
}

} // namespace phong
