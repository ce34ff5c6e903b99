#include "gpu_mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phong {

GpuMesh::GpuMesh(const MeshData& mesh)
    : vertexArray_(gl::VertexArray::create()), vertices_(gl::Buffer::create()), indices_(gl::Buffer::create()),
      indexCount_(static_cast<GLsizei>(mesh.indices.size())) {
    glBindVertexArray(vertexArray_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    if (mesh.vertices.size() <= 0xFFFF) {
        const std::vector<std::uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(narrow.size() * sizeof(std::uint16_t)),
                     narrow.data(), GL_STATIC_DRAW);
        indexType_ = GL_UNSIGNED_SHORT;
    } else {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                     mesh.indices.data(), GL_STATIC_DRAW);
    }
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, uv)));
    if (mesh.tangents.size() == mesh.vertices.size() && !mesh.tangents.empty()) {
        tangents_ = gl::Buffer::create();
        glBindBuffer(GL_ARRAY_BUFFER, tangents_.id());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.tangents.size() * sizeof(glm::vec4)), mesh.tangents.data(),
                     GL_STATIC_DRAW);
        glEnableVertexAttribArray(3);
        glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    }
    glBindVertexArray(0);
}

void GpuMesh::draw() const {
    glBindVertexArray(vertexArray_.id());
    glDrawElements(GL_TRIANGLES, indexCount_, indexType_, nullptr);
    glBindVertexArray(0);
}

void GpuMesh::drawRange(std::uint32_t first, std::uint32_t count) const {
    const std::size_t indexSize = indexType_ == GL_UNSIGNED_SHORT ? sizeof(std::uint16_t) : sizeof(std::uint32_t);
    glBindVertexArray(vertexArray_.id());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), indexType_,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * indexSize));
    glBindVertexArray(0);
}

} // namespace phong
