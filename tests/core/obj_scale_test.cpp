// OBJ files whose structure once made the reader quadratic: many faces around one position
// (generated normals), many parts (part keys, names and the vertex-cache order per part). Each
// loads 100,000 of its kind; ctest gives each case 20 s, far above what a near-linear reader needs
// here (under half a second each in release; a Debug ASan build gets 180 s) and below what the
// quadratic one took (35 to 195 s each). tests/bench/obj_scale.sh measures the scaling from 1 to 100,000.
#include "phong/core/mesh.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

using namespace phong;

namespace {

constexpr int kCount = 100000;

TEST(ObjScale, OneFaceRepeatedAroundThreePositions) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < kCount; ++i) text += "f 1 2 3\n";
    const ObjModel model = parseObj(text, "repeated.obj");
    EXPECT_EQ(model.mesh.triangleCount(), static_cast<std::size_t>(kCount));
    EXPECT_EQ(model.mesh.vertices.size(), 3u); // every face agrees: one vertex per position
    for (const Vertex& v : model.mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
}

TEST(ObjScale, AFanOfTrianglesAroundOneVertexInAPlane) {
    std::string text = "v 0 0 0\n";
    for (int i = 0; i <= kCount; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kCount;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    for (int i = 0; i < kCount; ++i) text += "f 1 " + std::to_string(i + 2) + " " + std::to_string(i + 3) + "\n";
    const ObjModel model = parseObj(text, "fan.obj");
    EXPECT_EQ(model.mesh.triangleCount(), static_cast<std::size_t>(kCount));
    EXPECT_NEAR(model.mesh.vertices[model.mesh.indices[0]].normal.z, 1.0f, 1e-5f);
}

// A cone: every face has its own normal, so merging equal normals does not help; the hub's
// normals are merged by direction (about 2 degrees) and still point where the exact mean does.
TEST(ObjScale, AConeOfTrianglesWithDistinctNormalsAroundOneVertex) {
    std::string text = "v 0 0 1\n";
    for (int i = 0; i <= kCount; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kCount;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    for (int i = 0; i < kCount; ++i) text += "f 1 " + std::to_string(i + 2) + " " + std::to_string(i + 3) + "\n";
    Diagnostics d;
    const ObjModel model = parseObj(text, "cone.obj", &d, 180.0f);
    EXPECT_EQ(model.mesh.triangleCount(), static_cast<std::size_t>(kCount));
    // Smooth across every edge: the hub's normal is the cone's axis.
    const Vertex& hub = model.mesh.vertices[model.mesh.indices[0]];
    ASSERT_EQ(hub.position, glm::vec3(0, 0, 1));
    EXPECT_NEAR(hub.normal.z, 1.0f, 1e-3f);
}

TEST(ObjScale, ManyObjectsOfOneTriangle) {
    std::string text;
    for (int i = 0; i < kCount; ++i) {
        const std::string x = std::to_string(i);
        text += "o part" + x + "\nv " + x + " 0 0\nv " + x + " 1 0\nv " + x + ".5 0 1\nf -3 -2 -1\n";
    }
    const ObjModel model = parseObj(text, "parts.obj");
    ASSERT_EQ(model.mesh.parts.size(), static_cast<std::size_t>(kCount));
    EXPECT_EQ(model.mesh.parts[12345].name, "part12345");
    EXPECT_EQ(model.mesh.parts[12345].indexCount, 3u);
}

TEST(ObjScale, ManyObjectsOfTwoTrianglesWithRepeatedNames) {
    std::string text;
    for (int i = 0; i < kCount; ++i) {
        const std::string x = std::to_string(i);
        // Every name used twice in a row under another material: parts "same (a)", "same (b)", ...
        text += "o obj" + std::to_string(i / 2) + "\nusemtl m" + std::to_string(i % 2) + "\nv " + x + " 0 0\nv " + x +
                " 1 0\nv " + x + ".5 0 1\nv " + x + ".5 1 1\nf -4 -3 -2\nf -3 -1 -2\n";
    }
    const ObjModel model = parseObj(text, "parts.obj");
    ASSERT_EQ(model.mesh.parts.size(), static_cast<std::size_t>(kCount));
    EXPECT_EQ(model.mesh.parts[1].name, "obj0 (m1)");
    EXPECT_EQ(model.mesh.triangleCount(), static_cast<std::size_t>(2 * kCount));
}

// Parts whose names collide get numbered; the numbering stays linear when thousands collide.
TEST(ObjScale, ManyPartsOfOneName) {
    std::string text;
    for (int i = 0; i < kCount; ++i) {
        const std::string x = std::to_string(i);
        text += "o same\nusemtl m" + x + "\nv " + x + " 0 0\nv " + x + " 1 0\nv " + x + ".5 0 1\nf -3 -2 -1\n";
    }
    const ObjModel model = parseObj(text, "same.obj");
    ASSERT_EQ(model.mesh.parts.size(), static_cast<std::size_t>(kCount));
    EXPECT_EQ(model.mesh.parts[0].name, "same (m0)");
    EXPECT_EQ(model.mesh.parts[kCount - 1].name, "same (m" + std::to_string(kCount - 1) + ")");
}

} // namespace
