// OBJ loading over the repository's own fixtures (each with its quirk) and, when present, the
// real models in ../shared/models; and the built-in primitives.
#include "phong/core/mesh.h"
#include "support/test_paths.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace phong;
using phong::test::fixtures;

namespace {

ObjModel load(const std::string& name, Diagnostics* d = nullptr) { return loadObj(fixtures() / "obj" / name, d); }

std::string errorOf(const std::string& name) {
    try {
        load(name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

void expectWellFormed(const MeshData& mesh) {
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        ASSERT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z));
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
    }
}

// Counter-clockwise winding seen from outside: each triangle's normal points away from the centre.
void expectOutwardWinding(const MeshData& mesh, glm::vec3 centre) {
    int inward = 0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
                        c = mesh.vertices[mesh.indices[t + 2]].position;
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) < 1e-9f) continue;
        if (glm::dot(n, (a + b + c) / 3.0f - centre) < 0.0f) ++inward;
    }
    EXPECT_EQ(inward, 0);
}

} // namespace

TEST(ObjFixtures, NgonsAreTriangulated) {
    const ObjModel m = load("ngon_faces.obj");
    EXPECT_EQ(m.faceCount, 2u);
    EXPECT_EQ(m.mesh.triangleCount(), 3u + 2u); // pentagon -> 3, quad -> 2
    EXPECT_TRUE(m.normalsGenerated);
    expectWellFormed(m.mesh);
    for (const Vertex& v : m.mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-5f); // all in the XY plane, CCW
}

TEST(ObjFixtures, NegativeIndicesAreRelative) {
    const ObjModel m = load("negative_indices.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 1u + 2u + 1u);
    expectWellFormed(m.mesh);
    EXPECT_EQ(m.mesh.bounds.max, glm::vec3(1, 1, 1));
}

TEST(ObjFixtures, MissingNormalsKeepHardEdgesAtTheCreaseAngle) {
    // A box with no vn and no s: its 90 degree edges are sharper than the default 60, so each
    // face is flat (the Cornell box's walls came out as cylinders when every edge was smoothed).
    const ObjModel m = load("cube_no_normals.obj");
    EXPECT_TRUE(m.normalsGenerated);
    EXPECT_EQ(m.mesh.vertices.size(), 24u); // 4 per face
    expectWellFormed(m.mesh);
    for (const Vertex& v : m.mesh.vertices) // each normal is a face's axis
        EXPECT_NEAR(std::max({std::abs(v.normal.x), std::abs(v.normal.y), std::abs(v.normal.z)}), 1.0f, 1e-6f);
    expectOutwardWinding(m.mesh, glm::vec3(0));
}

TEST(ObjFixtures, ACreaseAngleAboveTheEdgesSmoothsThem) {
    const ObjModel m = loadObj(fixtures() / "obj" / "cube_no_normals.obj", nullptr, 180.0f);
    EXPECT_EQ(m.mesh.vertices.size(), 8u); // one smooth vertex per corner
    expectWellFormed(m.mesh);
    for (const Vertex& v : m.mesh.vertices) // a corner's normal is the diagonal
        EXPECT_NEAR(glm::dot(v.normal, glm::normalize(v.position)), 1.0f, 1e-5f);
    expectOutwardWinding(m.mesh, glm::vec3(0));
    EXPECT_EQ(loadObj(fixtures() / "obj" / "cube_no_normals.obj", nullptr, 89.0f).mesh.vertices.size(), 24u);
    EXPECT_EQ(loadObj(fixtures() / "obj" / "cube_no_normals.obj", nullptr, 91.0f).mesh.vertices.size(), 8u);
}

TEST(ObjFixtures, SmoothingGroupsShareNormalsAndOffFacesStayFlat) {
    const ObjModel m = load("smoothing_groups.obj");
    expectWellFormed(m.mesh);
    // Group 1: 4 vertices; the flat face: 3 of its own (vertices 2 and 3 are duplicated).
    EXPECT_EQ(m.mesh.vertices.size(), 4u + 3u);
    const glm::vec3 flat = m.mesh.vertices[m.mesh.indices[6]].normal;
    EXPECT_EQ(m.mesh.vertices[m.mesh.indices[7]].normal, flat);
    EXPECT_EQ(m.mesh.vertices[m.mesh.indices[8]].normal, flat);
}

TEST(ObjFixtures, SeveralObjectsAreMergedAndAnEmptyObjectIsHarmless) {
    const ObjModel m = load("two_objects.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_EQ(m.positionCount, 7u);
    EXPECT_GE(m.objects.size(), 2u);
    expectWellFormed(m.mesh);
}

TEST(ObjFixtures, MtlMaterialsMapOntoOColoursAndKCoefficients) {
    Diagnostics d;
    const ObjModel m = load("with_mtl.obj", &d);
    EXPECT_FALSE(m.normalsGenerated);
    const MaterialMap materials = modelMaterials(ModelSource{Primitive::Sphere, (fixtures() / "obj" / "with_mtl.obj").string()}, &d);
    ASSERT_EQ(materials.size(), 2u);
    const Material& red = materials.at("shiny_red");
    EXPECT_EQ(red.name, "shiny_red");
    EXPECT_NEAR(red.kd, 0.8f, 1e-6f);
    EXPECT_NEAR(red.Od.g, 0.125f, 1e-6f);
    EXPECT_NEAR(red.ka, 0.1f, 1e-6f);
    EXPECT_NEAR(red.ks, 0.5f, 1e-6f);
    EXPECT_EQ(red.n, 64.0f);
    const Material& bright = materials.at("bright");
    EXPECT_EQ(bright.ka, 1.0f); // Ka 20 scaled into [0,1]
    EXPECT_EQ(bright.n, kShininessMin);
    EXPECT_FALSE(d.warnings.empty());
}

TEST(ObjFixtures, CrlfLineEndsAreRead) {
    const ObjModel m = load("crlf.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 1u);
    expectWellFormed(m.mesh);
    EXPECT_NEAR(m.mesh.vertices[0].normal.z, 1.0f, 1e-6f);
}

TEST(ObjFixtures, BadFilesGiveTheFileTheLineAndTheProblem) {
    EXPECT_NE(errorOf("bad_out_of_range.obj").find("bad_out_of_range.obj:5: index 9 is out of range"), std::string::npos)
        << errorOf("bad_out_of_range.obj");
    EXPECT_NE(errorOf("bad_nan.obj").find("bad_nan.obj:3: \"nan\" in a vertex position is not a finite number"),
              std::string::npos)
        << errorOf("bad_nan.obj");
    EXPECT_NE(errorOf("bad_inf.obj").find("bad_inf.obj:3:"), std::string::npos) << errorOf("bad_inf.obj");
    EXPECT_NE(errorOf("bad_relative.obj").find("bad_relative.obj:4: relative index -3"), std::string::npos)
        << errorOf("bad_relative.obj");
    EXPECT_NE(errorOf("bad_garbage.obj").find("bad_garbage.obj:1: unknown statement"), std::string::npos)
        << errorOf("bad_garbage.obj");
    EXPECT_NE(errorOf("bad_no_faces.obj").find("no faces"), std::string::npos);
    EXPECT_NE(errorOf("absent.obj").find("absent.obj: no such file"), std::string::npos);
}

// --- the real models, when ../shared/models is there ---

class SharedModels : public ::testing::Test {
protected:
    void SetUp() override {
        if (!phong::test::haveSharedModels())
            GTEST_SKIP() << phong::test::sharedModels() << " is not here; the fixtures above still ran";
    }
    static ObjModel model(const std::string& name) { return loadObj(phong::test::sharedModels() / name); }
};

TEST_F(SharedModels, CornellBoxWithMtlAndNegativeIndices) {
    const ObjModel m = model("cornell_box.obj");
    EXPECT_EQ(m.positionCount, 76u);
    EXPECT_EQ(m.faceCount, 18u);
    EXPECT_EQ(m.mesh.triangleCount(), 18u * 2u); // all quads; front_wall's "#f" is a comment
    EXPECT_EQ(modelMaterials(ModelSource{Primitive::Sphere, (phong::test::sharedModels() / "cornell_box.obj").string()}).size(), 5u);
    // Nine objects, one material each, but front_wall has no faces (its "f" lines are comments).
    ASSERT_EQ(m.mesh.parts.size(), 8u);
    EXPECT_EQ(m.mesh.parts[0].name, "floor");
    EXPECT_EQ(m.mesh.parts[0].material, "white");
    EXPECT_EQ(m.mesh.parts[1].name, "light");
    EXPECT_EQ(m.mesh.parts[1].material, "light");
    expectWellFormed(m.mesh);
    EXPECT_NEAR(m.mesh.bounds.max.x, 556.0f, 1.0f);
}

TEST_F(SharedModels, TeapotWithoutNormals) {
    const ObjModel m = model("teapot.obj");
    EXPECT_EQ(m.positionCount, 3644u);
    EXPECT_EQ(m.mesh.triangleCount(), 6320u);
    EXPECT_TRUE(m.normalsGenerated);
    expectWellFormed(m.mesh);
}

TEST_F(SharedModels, TeapotWithNormals) {
    const ObjModel m = model("teapot-normals.obj");
    EXPECT_EQ(m.positionCount, 1202u);
    EXPECT_EQ(m.normalCount, 1202u);
    EXPECT_EQ(m.mesh.triangleCount(), 2256u);
    EXPECT_FALSE(m.normalsGenerated);
    expectWellFormed(m.mesh);
}

TEST_F(SharedModels, StanfordBunny) {
    const ObjModel m = model("stanford-bunny.obj");
    EXPECT_EQ(m.positionCount, 35947u);
    EXPECT_EQ(m.mesh.triangleCount(), 69451u);
    EXPECT_TRUE(m.normalsGenerated);
    expectWellFormed(m.mesh);
}

// --- primitives ---

TEST(Primitives, HaveTheDocumentedSizeUnitNormalsAndOutwardWinding) {
    const MeshData sphere = makePrimitive(Primitive::Sphere);
    expectWellFormed(sphere);
    expectOutwardWinding(sphere, glm::vec3(0));
    EXPECT_NEAR(sphere.bounds.max.x, 1.0f, 1e-5f);
    for (const Vertex& v : sphere.vertices) EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-5f);

    const MeshData cube = makePrimitive(Primitive::Cube);
    expectWellFormed(cube);
    expectOutwardWinding(cube, glm::vec3(0));
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_EQ(cube.bounds.min, glm::vec3(-1));
    EXPECT_EQ(cube.bounds.max, glm::vec3(1));

    const MeshData plane = makePrimitive(Primitive::Plane);
    expectWellFormed(plane);
    EXPECT_EQ(plane.bounds.min, glm::vec3(-1, -1, 0));
    EXPECT_EQ(plane.bounds.max, glm::vec3(1, 1, 0));
    expectOutwardWinding(plane, glm::vec3(0, 0, -1)); // faces +Z

    const MeshData torus = makePrimitive(Primitive::Torus);
    expectWellFormed(torus);
    for (std::size_t t = 0; t < torus.indices.size(); t += 3) { // winding agrees with the normals
        const Vertex &a = torus.vertices[torus.indices[t]], &b = torus.vertices[torus.indices[t + 1]],
                     &c = torus.vertices[torus.indices[t + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(n) > 1e-9f) {
            ASSERT_GT(glm::dot(n, a.normal + b.normal + c.normal), 0.0f);
        }
    }
}

TEST(Primitives, NormalsAgreeWithWindingOnTheSphere) {
    const MeshData sphere = makeSphere(8, 4);
    EXPECT_EQ(sphere.triangleCount(), 8u * 4u * 2u - 2u * 8u); // one triangle per quad at the poles
    expectOutwardWinding(sphere, glm::vec3(0));
}
