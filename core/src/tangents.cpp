#include "phong/core/mesh.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace phong {

// MikkTSpace's convention (the one Blender bakes normal maps in): per vertex a unit tangent T
// along increasing u, orthogonal to the normal, and the sign w of the bitangent, so that
// B = w cross(N, T) runs along increasing v. Each triangle contributes its own tangent and
// bitangent (solved from its edges' position and texture coordinate differences, each
// normalised) weighted by its angle at the corner, as MikkTSpace weights them. Unlike
// MikkTSpace, vertices are not split where the frames of the triangles around them disagree
// (a mirrored UV seam inside one welded vertex): the OBJ loader already keeps corners with
// different texture coordinates apart, which covers the seams real assets have.
std::vector<glm::vec4> computeTangents(const MeshData& mesh) {
    const std::size_t count = mesh.vertices.size();
    std::vector<glm::vec3> tangent(count, glm::vec3(0.0f)), bitangent(count, glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t index[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const Vertex* v[3] = {&mesh.vertices[index[0]], &mesh.vertices[index[1]], &mesh.vertices[index[2]]};
        const glm::vec3 e1 = v[1]->position - v[0]->position, e2 = v[2]->position - v[0]->position;
        const glm::vec2 d1 = v[1]->uv - v[0]->uv, d2 = v[2]->uv - v[0]->uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20f)) continue; // no texture area: the triangle says nothing
        glm::vec3 faceT = (e1 * d2.y - e2 * d1.y) / det;
        glm::vec3 faceB = (e2 * d1.x - e1 * d2.x) / det;
        const float lengthT = glm::length(faceT), lengthB = glm::length(faceB);
        if (!(lengthT > 0.0f && lengthB > 0.0f) || !std::isfinite(lengthT) || !std::isfinite(lengthB)) continue;
        faceT /= lengthT;
        faceB /= lengthB;
        for (int c = 0; c < 3; ++c) {
            const glm::vec3 a = v[(c + 1) % 3]->position - v[c]->position, b = v[(c + 2) % 3]->position - v[c]->position;
            const float la = glm::length(a), lb = glm::length(b);
            if (!(la > 0.0f && lb > 0.0f)) continue;
            const float angle = std::acos(glm::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
            tangent[index[c]] += angle * faceT;
            bitangent[index[c]] += angle * faceB;
        }
    }
    std::vector<glm::vec4> result(count);
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 N = mesh.vertices[i].normal;
        glm::vec3 T = tangent[i] - N * glm::dot(N, tangent[i]); // Gram-Schmidt: orthogonal to N
        float length = glm::length(T);
        if (!(length > 1e-12f)) { // no texture direction here: any tangent, so the frame is whole
            T = std::abs(N.x) < 0.9f ? glm::cross(N, glm::vec3(1, 0, 0)) : glm::cross(N, glm::vec3(0, 1, 0));
            length = glm::length(T);
        }
        T /= length;
        const float w = glm::dot(glm::cross(N, T), bitangent[i]) < 0.0f ? -1.0f : 1.0f;
        result[i] = glm::vec4(T, w);
    }
    return result;
}

} // namespace phong
