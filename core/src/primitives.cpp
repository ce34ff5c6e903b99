#include "phong/core/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace phong {

// In double: the half-diagonal of a model at 1e30 (or 1e-30) overflows (underflows) in float.
float Bounds::radius() const { return static_cast<float>(glm::length(glm::dvec3(max) - glm::dvec3(min)) * 0.5); }

Bounds computeBounds(const std::vector<Vertex>& vertices) {
    if (vertices.empty()) return {};
    Bounds b{vertices.front().position, vertices.front().position};
    for (const Vertex& v : vertices) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

glm::mat4 modelNormalization(const ModelSource& model, const Bounds& bounds) {
    if (!model.isFile()) return glm::mat4(1.0f);
    const float radius = bounds.radius();
    // A model of subnormal extent (1e-44) would scale by an infinity, and every vertex become NaN.
    const float scale = radius > 0.0f && std::isfinite(1.0f / radius) ? 1.0f / radius : 1.0f;
    return glm::scale(glm::mat4(1.0f), glm::vec3(scale)) * glm::translate(glm::mat4(1.0f), -bounds.center());
}

bool hasTranslucentVertices(const MeshData& mesh, const MeshPart& part) {
    if (mesh.colours.size() != mesh.vertices.size()) return false;
    for (std::uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount && i < mesh.indices.size(); ++i)
        if (mesh.colours[mesh.indices[i]].a < 1.0f) return true;
    return false;
}

glm::mat3 normalMatrixUpToScale(const glm::mat4& transform) {
    glm::mat3 m(transform);
    float largest = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(m[c][r]));
    if (largest > 0.0f && std::isfinite(largest)) m /= largest;
    return glm::transpose(glm::inverse(m));
}

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// True when two corners coincide, as they do at a sphere's poles.
bool degenerate(const MeshData& mesh, const std::array<std::uint32_t, 3>& t) {
    const auto near = [&](std::uint32_t p, std::uint32_t q) {
        return glm::distance(mesh.vertices[p].position, mesh.vertices[q].position) < 1e-6f;
    };
    return near(t[0], t[1]) || near(t[1], t[2]) || near(t[0], t[2]);
}

// A (slices+1) x (stacks+1) grid of vertices from `at(u, v)`, u and v in [0,1], as triangles; each
// vertex's texture coordinates are its (u, v), so the seam column is there twice (u = 0 and 1).
template <typename Surface>
MeshData makeGrid(int slices, int stacks, Surface at) {
    MeshData mesh;
    for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i <= slices; ++i) {
            const glm::vec2 uv(static_cast<float>(i) / static_cast<float>(slices), static_cast<float>(j) / static_cast<float>(stacks));
            Vertex vertex = at(uv.x, uv.y);
            vertex.uv = uv;
            mesh.vertices.push_back(vertex);
        }
    const auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * (slices + 1) + i); };
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
            for (const std::array<std::uint32_t, 3> t : {std::array{a, b, c}, std::array{a, c, d}})
                if (!degenerate(mesh, t)) mesh.indices.insert(mesh.indices.end(), t.begin(), t.end());
        }
    }
    mesh.bounds = computeBounds(mesh.vertices);
    mesh.closedOutward = isClosedOutward(mesh);
    mesh.hasTexCoords = true;
    mesh.tangents = computeTangents(mesh);
    return mesh;
}

// Each face is one square of texture, [0,1] x [0,1], upright seen from outside.
MeshData makeCube() {
    MeshData mesh;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // Two axes spanning the face, chosen so (v x u) == n: counter-clockwise seen from outside.
        const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(u, n);
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            mesh.vertices.push_back({n + c.x * v + c.y * u, n, (c + 1.0f) * 0.5f});
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    mesh.bounds = computeBounds(mesh.vertices);
    mesh.closedOutward = isClosedOutward(mesh);
    mesh.hasTexCoords = true;
    mesh.tangents = computeTangents(mesh);
    return mesh;
}

} // namespace

MeshData makeSphere(int slices, int stacks) {
    slices = std::max(slices, 3);
    stacks = std::max(stacks, 2);
    return makeGrid(slices, stacks, [](float u, float v) {
        const float theta = u * 2.0f * kPi, phi = (1.0f - v) * kPi; // v = 0 at the south pole
        const glm::vec3 p{std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta)};
        return Vertex{p, p};
    });
}

namespace {

MeshData primitiveMesh(Primitive primitive) {
    switch (primitive) {
    case Primitive::Sphere: return makeSphere(96, 48);
    case Primitive::Cube: return makeCube();
    case Primitive::Plane: {
        MeshData plane;
        plane.vertices = {{{-1, -1, 0}, {0, 0, 1}, {0, 0}},
                          {{1, -1, 0}, {0, 0, 1}, {1, 0}},
                          {{1, 1, 0}, {0, 0, 1}, {1, 1}},
                          {{-1, 1, 0}, {0, 0, 1}, {0, 1}}};
        plane.indices = {0, 1, 2, 0, 2, 3};
        plane.bounds = computeBounds(plane.vertices);
        plane.hasTexCoords = true;
        plane.tangents = computeTangents(plane);
        return plane;
    }
    case Primitive::Torus:
        return makeGrid(96, 48, [](float u, float v) {
            const float ring = 1.0f, tube = 0.35f;
            const float theta = u * 2.0f * kPi, phi = v * 2.0f * kPi;
            const glm::vec3 centre{std::cos(theta), 0.0f, -std::sin(theta)};
            const glm::vec3 normal = centre * std::cos(phi) + glm::vec3(0, std::sin(phi), 0);
            return Vertex{centre * ring + normal * tube, normal};
        });
    }
    return makeSphere(96, 48);
}

} // namespace

MeshData makePrimitive(Primitive primitive) {
    MeshData mesh = primitiveMesh(primitive);
    mesh.parts = {MeshPart{std::string(toString(primitive)), {}, 0, static_cast<std::uint32_t>(mesh.indices.size())}};
    return mesh;
}

} // namespace phong
