// The simplified copy a large model is dragged with (mesh_simplify.h): fewer triangles over the
// same vertices, every part kept in its order with its own range, and none for a small model.
#include "phong/core/mesh_simplify.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phong;

namespace {

// A bumpy n x n grid of quads in two parts (the left and right halves), each vertex split in two
// along the middle column as a loader splits them at a crease.
MeshData bumpyGrid(int n) {
    MeshData mesh;
    const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = static_cast<float>(i) / static_cast<float>(n), y = static_cast<float>(j) / static_cast<float>(n);
            mesh.vertices.push_back(Vertex{{x, y, 0.02f * std::sin(9.0f * x) * std::cos(7.0f * y)}, {0, 0, 1}, {x, y}});
        }
    // The middle column's vertices again, for the right half: a seam of split vertices.
    const auto seamStart = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int j = 0; j <= n; ++j) mesh.vertices.push_back(mesh.vertices[at(n / 2, j)]);
    for (int half = 0; half < 2; ++half) {
        const auto first = static_cast<std::uint32_t>(mesh.indices.size());
        for (int j = 0; j < n; ++j)
            for (int i = half * n / 2; i < (half + 1) * n / 2; ++i) {
                const auto v = [&](int a, int b) { return half == 1 && a == n / 2 ? seamStart + static_cast<std::uint32_t>(b) : at(a, b); };
                mesh.indices.insert(mesh.indices.end(), {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1)});
            }
        mesh.parts.push_back(MeshPart{half ? "right" : "left", half ? "blue" : "red", first,
                                      static_cast<std::uint32_t>(mesh.indices.size()) - first});
    }
    mesh.bounds = computeBounds(mesh.vertices);
    return mesh;
}

} // namespace

TEST(MeshSimplify, ALargeMeshGetsAboutTheTargetTrianglesPartByPartOverItsOwnVertices) {
    const MeshData mesh = bumpyGrid(200); // 80,000 triangles
    const SimplifiedMesh s = simplifyForInteraction(mesh, 10'000, 8'000);
    ASSERT_FALSE(s.empty());
    EXPECT_LE(s.triangleCount(), 8'800u);
    EXPECT_GE(s.triangleCount(), 4'000u);
    EXPECT_LT(s.error, 0.01f);
    ASSERT_EQ(s.parts.size(), mesh.parts.size());
    std::uint32_t next = 0;
    for (std::size_t p = 0; p < s.parts.size(); ++p) {
        EXPECT_EQ(s.parts[p].name, mesh.parts[p].name);
        EXPECT_EQ(s.parts[p].material, mesh.parts[p].material);
        EXPECT_EQ(s.parts[p].firstIndex, next) << "the parts' ranges follow each other";
        EXPECT_EQ(s.parts[p].indexCount % 3, 0u);
        EXPECT_GT(s.parts[p].indexCount, 0u);
        next += s.parts[p].indexCount;
        // Each part's triangles stay on its own half of the grid.
        for (std::uint32_t k = s.parts[p].firstIndex; k < next; ++k) {
            const float x = mesh.vertices[s.indices[k]].position.x;
            EXPECT_TRUE(p == 0 ? x <= 0.5f : x >= 0.5f) << s.parts[p].name << " reaches x " << x;
        }
    }
    EXPECT_EQ(next, s.indices.size());
    for (const std::uint32_t i : s.indices) ASSERT_LT(i, mesh.vertices.size());
    // No triangle collapsed to a line.
    for (std::size_t t = 0; t < s.triangleCount(); ++t)
        EXPECT_TRUE(s.indices[3 * t] != s.indices[3 * t + 1] && s.indices[3 * t + 1] != s.indices[3 * t + 2] &&
                    s.indices[3 * t] != s.indices[3 * t + 2]);
}

TEST(MeshSimplify, ASmallMeshOrOneThatWillNotSimplifyHasNoCopy) {
    const MeshData mesh = bumpyGrid(40); // 3,200 triangles
    EXPECT_TRUE(simplifyForInteraction(mesh).empty()) << "under the default threshold";
    EXPECT_TRUE(simplifyForInteraction(mesh, 3'200, 100).empty()) << "at the threshold";
    EXPECT_TRUE(simplifyForInteraction(mesh, 1'000, 3'000).empty()) << "a copy of more than three quarters is not worth it";
    EXPECT_FALSE(simplifyForInteraction(mesh, 1'000, 800).empty());
}
