// OBJ files as their authors wrote them: the whole specification's statements, polygons
// triangulated exactly wherever they sit, normals that keep hard edges. Each fixture in
// tests/fixtures/obj says the quirk it tests.
#include "phong/core/mesh.h"
#include "phong/core/obj_export.h"
#include "phong/core/scene.h"
#include "support/test_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

using namespace phong;
using phong::test::fixtures;

namespace {

ObjModel load(const std::string& name, Diagnostics* d = nullptr) { return loadObj(fixtures() / "obj" / name, d); }

std::string joined(const Diagnostics& d) {
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    return all;
}

double totalArea(const MeshData& mesh) {
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                         c = mesh.vertices[mesh.indices[t + 2]].position;
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

std::string errorOf(const std::string& text) {
    try {
        parseObj(text, "t.obj");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(ObjReader, AcceptsEveryStatementOfTheSpecificationWarningOnceForEachNotDrawn) {
    Diagnostics d;
    const ObjModel m = load("spec_statements.obj", &d);
    EXPECT_EQ(m.mesh.triangleCount(), 2u); // the quad continued over two lines
    const std::string all = joined(d);
    for (const char* expected : {"2 \"t\" statements (crease tags) not drawn", "1 \"ctech\" statement", "1 \"stech\" statement",
                                 "1 \"call\" statement", "1 \"csh\" statement", "1 \"l\" statement (lines)",
                                 "1 \"p\" statement (points)"})
        EXPECT_NE(all.find(expected), std::string::npos) << expected << " in\n" << all;
    EXPECT_EQ(d.warnings.size(), 7u) << all;
}

TEST(ObjReader, DanglingNormalIndicesAreAWarningAndGetGeneratedNormals) {
    Diagnostics d;
    const ObjModel m = load("dangling_normals.obj", &d);
    EXPECT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_TRUE(m.normalsGenerated);
    for (const Vertex& v : m.mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("dangling_normals.obj:7: 6 normal indexes out of range (the file has 0 normals)"),
              std::string::npos)
        << d.warnings[0];
}

TEST(ObjReader, ErrorsOnlyWhereTheFileCannotMeanAnything) {
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2 3\n"), "t.obj:3: index 3 is out of range: the file has 2 vertex positions");
    EXPECT_EQ(errorOf("v 0 0 x\n"), "t.obj:1: \"x\" in a vertex position is not a finite number");
    EXPECT_EQ(errorOf("v 0 nan 0\n"), "t.obj:1: \"nan\" in a vertex position is not a finite number");
    EXPECT_EQ(errorOf("v 0 1e39 0\n"), "t.obj:1: \"1e39\" in a vertex position is not a finite number");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"),
              "t.obj:4: index 0 is not allowed (OBJ indices start at 1) for a vertex position");
    EXPECT_EQ(errorOf("v 0 0 0\nf -2 -1 -1\n"), "t.obj:2: relative index -2 reaches before the first of the 1 vertex positions so far");
    EXPECT_EQ(errorOf("\x7f" "ELF\x02\x01\n"), "t.obj:1: unknown statement \"\\x7fELF\\x02\\x01\" (is this an OBJ file?)");
    EXPECT_EQ(errorOf("v 0 0 0\n"), "t.obj: no faces: nothing to draw");
    // A tiny coordinate is a number: 0 as a float.
    EXPECT_EQ(errorOf("v 0 1e-60 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "(no error)");
}

TEST(ObjReader, AConcavePolygonFarFromTheOriginKeepsAllItsTriangles) {
    Diagnostics d;
    const ObjModel m = load("concave_far.obj", &d);
    EXPECT_EQ(m.mesh.triangleCount(), 12u); // k - 2 for k = 8, twice
    EXPECT_NEAR(totalArea(m.mesh), 12.0, 2e-2); // the T shape's area, twice (float positions at 8,000: ~1e-3 each)
    EXPECT_TRUE(d.warnings.empty()) << joined(d);
}

TEST(ObjReader, CollinearAndRepeatedVerticesStillGiveKMinusTwoTrianglesCoveringThePolygon) {
    const ObjModel m = load("collinear_repeated.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 5u);
    EXPECT_NEAR(totalArea(m.mesh), 1.0, 1e-9);
}

TEST(ObjReader, ASelfIntersectingPolygonIsFannedWithAWarningNamingTheLine) {
    Diagnostics d;
    const ObjModel m = load("self_intersecting.obj", &d);
    EXPECT_EQ(m.mesh.triangleCount(), 2u + 3u);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("self_intersecting.obj:12: a polygon of 4 vertices crosses itself"), std::string::npos)
        << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("(2 such polygons)"), std::string::npos) << d.warnings[0];
}

TEST(ObjReader, AHundredThousandGonIsTriangulatedExactly) {
    // A star: every other vertex is reflex, the hard case for ear clipping. Made here, not stored.
    const int k = 100000;
    std::ostringstream text;
    text.precision(17);
    double area = 0.0;
    std::vector<glm::dvec2> points;
    for (int i = 0; i < k; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / k, radius = i % 2 ? 0.9 : 1.0;
        points.push_back({radius * std::cos(angle), radius * std::sin(angle)});
    }
    for (int i = 0; i < k; ++i) {
        const glm::dvec2 a = points[i], b = points[(i + 1) % k];
        area += 0.5 * (a.x * b.y - b.x * a.y);
        text << "v " << a.x << ' ' << a.y << " 0\n";
    }
    text << "f";
    for (int i = 1; i <= k; ++i) text << ' ' << i;
    text << "\n";
    Diagnostics d;
    const ObjModel m = parseObj(text.str(), "star.obj", &d);
    EXPECT_EQ(m.mesh.triangleCount(), static_cast<std::size_t>(k - 2));
    EXPECT_NEAR(totalArea(m.mesh), area, 1e-4); // no overlaps, no gaps (float positions)
    EXPECT_TRUE(d.warnings.empty()) << joined(d);
}

TEST(ObjReader, ASmoothSurfaceWithoutNormalsComesOutSmooth) {
    // A fine UV sphere written without vn: neighbouring faces meet at a few degrees, far under
    // the crease angle, so every position has one normal, its radial direction.
    std::ostringstream text;
    const int slices = 32, stacks = 16;
    for (int j = 1; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const double theta = std::numbers::pi * j / stacks, phi = 2 * std::numbers::pi * i / slices;
            text << "v " << std::sin(theta) * std::cos(phi) << ' ' << std::cos(theta) << ' ' << std::sin(theta) * std::sin(phi) << "\n";
        }
    for (int j = 0; j + 2 < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const int a = j * slices + i + 1, b = j * slices + (i + 1) % slices + 1;
            text << "f " << a << ' ' << b << ' ' << b + slices << ' ' << a + slices << "\n";
        }
    const ObjModel m = parseObj(text.str(), "smooth.obj");
    EXPECT_EQ(m.mesh.vertices.size(), static_cast<std::size_t>(slices * (stacks - 1)));
    for (const Vertex& v : m.mesh.vertices) EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.99f);
}

namespace {

// The average cache miss ratio of an index list: vertices a 16-entry FIFO cache misses, per
// triangle (1 is one new vertex per triangle, as a long strip; 3 is no reuse at all).
double averageCacheMissRatio(const std::vector<std::uint32_t>& indices) {
    std::vector<std::uint32_t> fifo;
    std::size_t misses = 0;
    for (const std::uint32_t i : indices) {
        if (std::find(fifo.begin(), fifo.end(), i) != fifo.end()) continue;
        ++misses;
        fifo.push_back(i);
        if (fifo.size() > 16) fifo.erase(fifo.begin());
    }
    return static_cast<double>(misses) / static_cast<double>(indices.size() / 3);
}

// A triangle by its corner positions, rotated to start at the smallest: the same triangle with
// the same winding compares equal whatever corner it is written from.
std::array<std::array<float, 3>, 3> canonical(const MeshData& mesh, std::size_t t) {
    std::array<std::array<float, 3>, 3> corners;
    for (std::size_t k = 0; k < 3; ++k) {
        const glm::vec3 p = mesh.vertices[mesh.indices[3 * t + k]].position;
        corners[k] = {p.x, p.y, p.z};
    }
    const auto first = std::min_element(corners.begin(), corners.end()) - corners.begin();
    std::rotate(corners.begin(), corners.begin() + first, corners.end());
    return corners;
}

} // namespace

TEST(ObjReader, TrianglesAreOrderedForTheVertexCacheAndStayTheSameTriangles) {
    // A 40x40 grid whose triangles come in a shuffled order (a fixed linear congruential shuffle).
    constexpr int kSide = 41;
    std::ostringstream text;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) text << "v " << x << ' ' << y << " 0\n";
    std::vector<std::array<int, 3>> triangles;
    for (int y = 0; y + 1 < kSide; ++y)
        for (int x = 0; x + 1 < kSide; ++x) {
            const int a = y * kSide + x + 1, b = a + 1, c = a + kSide, d = c + 1;
            triangles.push_back({a, b, d});
            triangles.push_back({a, d, c});
        }
    std::uint32_t state = 12345;
    for (std::size_t i = triangles.size() - 1; i > 0; --i) {
        state = state * 1664525u + 1013904223u;
        std::swap(triangles[i], triangles[state % (i + 1)]);
    }
    std::vector<std::uint32_t> fileOrder;
    for (const auto& t : triangles) {
        text << "f " << t[0] << ' ' << t[1] << ' ' << t[2] << "\n";
        for (const int i : t) fileOrder.push_back(static_cast<std::uint32_t>(i - 1));
    }
    const MeshData mesh = parseObj(text.str(), "grid.obj").mesh;
    ASSERT_EQ(mesh.triangleCount(), triangles.size());
    EXPECT_GT(averageCacheMissRatio(fileOrder), 2.5); // shuffled: almost no reuse
    EXPECT_LT(averageCacheMissRatio(mesh.indices), 0.9); // reordered: each vertex about once

    // The same triangles, each with its winding.
    std::vector<std::array<std::array<float, 3>, 3>> expected, drawn;
    for (const auto& t : triangles) {
        std::array<std::array<float, 3>, 3> corners;
        for (std::size_t k = 0; k < 3; ++k) {
            const int i = t[k] - 1;
            corners[k] = {static_cast<float>(i % kSide), static_cast<float>(i / kSide), 0.0f};
        }
        std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
        expected.push_back(corners);
    }
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) drawn.push_back(canonical(mesh, t));
    std::sort(expected.begin(), expected.end());
    std::sort(drawn.begin(), drawn.end());
    EXPECT_EQ(drawn, expected);
    // And the same order every time.
    EXPECT_EQ(parseObj(text.str(), "grid.obj").mesh.indices, mesh.indices);
}

TEST(ObjReader, AHugeFanIsReorderedWithEveryTriangleAndItsWindingKept) {
    // 2,000 triangles around one hub vertex, in a shuffled order (past the optimiser's valence
    // limit, vertex_cache.h): each triangle is there once, hub first or not, wound as in the file.
    std::ostringstream text;
    text << "v 0 0 0\n";
    constexpr int kRim = 2001;
    for (int i = 0; i < kRim; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kRim;
        text << "v " << std::cos(a) << ' ' << std::sin(a) << " 0\n";
    }
    std::vector<int> rimStart;
    for (int i = 2; i < kRim + 1; ++i) rimStart.push_back(i);
    std::uint32_t state = 777;
    for (std::size_t i = rimStart.size() - 1; i > 0; --i) {
        state = state * 1664525u + 1013904223u;
        std::swap(rimStart[i], rimStart[state % (i + 1)]);
    }
    for (const int i : rimStart) text << "f 1 " << i << ' ' << i + 1 << "\n";
    const ObjModel model = parseObj(text.str(), "fan.obj");
    const MeshData& mesh = model.mesh;
    ASSERT_EQ(mesh.triangleCount(), rimStart.size());
    std::vector<int> seen;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        // Turned so the hub comes first; the next corner names the triangle's rim vertex.
        std::array<glm::vec3, 3> p;
        for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] = mesh.vertices[mesh.indices[3 * t + static_cast<std::size_t>(k)]].position;
        while (glm::length(p[0]) > 1e-6f) std::rotate(p.begin(), p.begin() + 1, p.end());
        const double a = std::atan2(p[1].y, p[1].x);
        const int rim = static_cast<int>(std::lround((a < 0 ? a + 2.0 * std::numbers::pi : a) / (2.0 * std::numbers::pi) * kRim)) % kRim;
        seen.push_back(rim);
        EXPECT_GT(glm::cross(p[1] - p[0], p[2] - p[0]).z, 0.0f) << "triangle " << t << " turned over";
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end()) << "a triangle twice";
}

// "v x y z r g b", as MeshLab, ZBrush and Blender write vertex colours: sRGB per position,
// decoded, white for a "v" without one (and for "v x y z w"), carried through texture seams,
// and written back by the OBJ export.
TEST(ObjReader, VertexColoursAreReadAsSrgbPerPositionAndExportedBack) {
    const std::string text = "v 0 0 0 1 0 0\n"
                             "v 1 0 0 0.5 0.5 0.5\n"
                             "v 1 1 0\n"
                             "v 0 1 0 1\n"
                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                             "f 1/1 2/2 3/3\n"
                             "f 1/5 3/3 4/4\n"; // corner 1 again with other UVs: a seam, two vertices
    const MeshData mesh = parseObj(text, "coloured.obj").mesh;
    ASSERT_EQ(mesh.colours.size(), mesh.vertices.size());
    const auto colourAt = [&](glm::vec3 p) {
        std::vector<glm::vec4> found;
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            if (glm::length(mesh.vertices[i].position - p) < 1e-6f) found.push_back(mesh.colours[i]);
        return found;
    };
    const float half = std::pow((0.5f + 0.055f) / 1.055f, 2.4f); // sRGB 0.5 decoded
    ASSERT_EQ(colourAt({0, 0, 0}).size(), 2u) << "the seam splits the first vertex";
    for (const glm::vec4 c : colourAt({0, 0, 0})) EXPECT_EQ(c, glm::vec4(1, 0, 0, 1));
    ASSERT_EQ(colourAt({1, 0, 0}).size(), 1u);
    EXPECT_NEAR(colourAt({1, 0, 0})[0].g, half, 1e-6f);
    EXPECT_EQ(colourAt({1, 1, 0})[0], glm::vec4(1.0f)) << "a v without a colour is white";
    EXPECT_EQ(colourAt({0, 1, 0})[0], glm::vec4(1.0f)) << "v x y z w has a weight, not a colour";

    EXPECT_TRUE(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "plain.obj").mesh.colours.empty());

    // Exported and read back: each corner keeps its colour.
    const ObjExport out = exportObj(starterScene(), mesh, "coloured.mtl", ".");
    EXPECT_NE(out.obj.find(" 0.5 0.5 0.5\n"), std::string::npos) << out.obj;
    const MeshData back = parseObj(out.obj, "back.obj").mesh;
    ASSERT_EQ(back.colours.size(), back.vertices.size());
    const auto cornerColours = [](const MeshData& m) {
        std::vector<std::array<int, 3>> all;
        for (const std::uint32_t i : m.indices)
            all.push_back({static_cast<int>(std::lround(m.colours[i].r * 1e4f)), static_cast<int>(std::lround(m.colours[i].g * 1e4f)),
                           static_cast<int>(std::lround(m.colours[i].b * 1e4f))});
        std::sort(all.begin(), all.end());
        return all;
    };
    EXPECT_EQ(cornerColours(back), cornerColours(mesh));
}
