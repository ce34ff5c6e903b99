// KHR_draco_mesh_compression: a grid compressed at test time with libdraco's encoder (quantized,
// as every Draco exporter writes it) reads as the same triangles as the grid uncompressed; a
// stream that does not decode, or decodes to other counts than its accessors say, is refused
// naming the primitive's extension.
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/gltf.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <vector>

using namespace phong;
using phong::test::inputErrorOf;
using phong::test::TempDir;
using phong::test::writeText;
using Json = nlohmann::json;

namespace {

constexpr int kCells = 3; // a 3 x 3 grid of quads: 18 triangles

struct Grid {
    std::vector<std::array<glm::vec3, 3>> positions; // per triangle
    std::vector<std::array<glm::vec2, 3>> uvs;       // glTF's: v down the image
};

Grid grid() {
    Grid g;
    for (int y = 0; y < kCells; ++y)
        for (int x = 0; x < kCells; ++x) {
            const auto p = [](int i, int j) { return glm::vec3(float(i) * 0.5f - 0.75f, float(j) * 0.5f - 0.75f, 0.1f * float(i * j)); };
            const auto t = [](int i, int j) { return glm::vec2(float(i) / kCells, 1.0f - float(j) / kCells); };
            g.positions.push_back({p(x, y), p(x + 1, y), p(x + 1, y + 1)});
            g.uvs.push_back({t(x, y), t(x + 1, y), t(x + 1, y + 1)});
            g.positions.push_back({p(x, y), p(x + 1, y + 1), p(x, y + 1)});
            g.uvs.push_back({t(x, y), t(x + 1, y + 1), t(x, y + 1)});
        }
    return g;
}

struct Encoded {
    std::string bytes;
    int positionId = -1, uvId = -1;
    std::size_t points = 0, triangles = 0;
};

// The grid as a Draco stream: positions quantized to 14 bits, texture coordinates to 12
// (gltf-transform's and Blender's defaults), Edgebreaker connectivity.
Encoded encode(const Grid& g) {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(static_cast<int>(g.positions.size()));
    const int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    for (std::size_t f = 0; f < g.positions.size(); ++f) {
        const draco::FaceIndex face(static_cast<std::uint32_t>(f));
        builder.SetAttributeValuesForFace(position, face, &g.positions[f][0], &g.positions[f][1], &g.positions[f][2]);
        builder.SetAttributeValuesForFace(uv, face, &g.uvs[f][0], &g.uvs[f][1], &g.uvs[f][2]);
    }
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 12);
    draco::EncoderBuffer buffer;
    EXPECT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
    Encoded out;
    out.bytes.assign(buffer.data(), buffer.size());
    out.positionId = static_cast<int>(mesh->attribute(position)->unique_id());
    out.uvId = static_cast<int>(mesh->attribute(uv)->unique_id());
    // What the stream decodes to (Edgebreaker may split vertices): the accessors' counts.
    draco::DecoderBuffer in;
    in.Init(out.bytes.data(), out.bytes.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&in);
    EXPECT_TRUE(decoded.ok());
    out.points = decoded.value()->num_points();
    out.triangles = decoded.value()->num_faces();
    return out;
}

// A glTF naming the stream as the extension says: accessors without buffer views, the
// extension's buffer view and attribute ids.
Json dracoGltf(const Encoded& e, std::size_t positionCount, std::size_t indexCount) {
    Json doc{{"asset", {{"version", "2.0"}}},
             {"extensionsUsed", {"KHR_draco_mesh_compression"}},
             {"extensionsRequired", {"KHR_draco_mesh_compression"}},
             {"buffers", {{{"byteLength", e.bytes.size()}, {"uri", "grid.bin"}}}},
             {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", e.bytes.size()}}}},
             {"accessors",
              {{{"componentType", 5126}, {"count", positionCount}, {"type", "VEC3"}, {"min", {-0.75, -0.75, 0.0}}, {"max", {0.75, 0.75, 0.9}}},
               {{"componentType", 5126}, {"count", positionCount}, {"type", "VEC2"}},
               {{"componentType", 5123}, {"count", indexCount}, {"type", "SCALAR"}}}},
             {"meshes",
              {{{"name", "grid"},
                {"primitives",
                 {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
                   {"indices", 2},
                   {"extensions",
                    {{"KHR_draco_mesh_compression",
                      {{"bufferView", 0}, {"attributes", {{"POSITION", e.positionId}, {"TEXCOORD_0", e.uvId}}}}}}}}}}}}},
             {"nodes", {{{"name", "grid"}, {"mesh", 0}}}},
             {"scenes", {{{"nodes", {0}}}}},
             {"scene", 0}};
    return doc;
}

void write(const std::filesystem::path& dir, const Json& doc, const std::string& bin) {
    writeText(dir / "grid.gltf", doc.dump(1));
    std::ofstream(dir / "grid.bin", std::ios::binary) << bin;
}

// Each triangle as its three corners (position and texture coordinates), rounded to the
// quantization's step, turned to start at its least corner: the same triangles in any order.
std::vector<std::array<std::array<long, 5>, 3>> triangles(const MeshData& mesh, float step) {
    std::vector<std::array<std::array<long, 5>, 3>> out;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        std::array<std::array<long, 5>, 3> tri;
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[mesh.indices[t + static_cast<std::size_t>(k)]];
            tri[static_cast<std::size_t>(k)] = {std::lround(v.position.x / step), std::lround(v.position.y / step),
                                                std::lround(v.position.z / step), std::lround(v.uv.x / step), std::lround(v.uv.y / step)};
        }
        std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
        out.push_back(tri);
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(GltfDraco, ACompressedGridReadsAsTheSameTrianglesAsTheGridUncompressed) {
    TempDir dir;
    const Grid g = grid();
    const Encoded e = encode(g);
    ASSERT_EQ(e.triangles, g.positions.size());
    write(dir.path(), dracoGltf(e, e.points, 3 * e.triangles), e.bytes);
    Diagnostics d;
    const GltfModel compressed = loadGltf(dir / "grid.gltf", &d);
    for (const std::string& w : d.warnings) EXPECT_EQ(w.find("draco"), std::string::npos) << w;

    // The same grid as plain triangles, one vertex per corner.
    MeshData plain;
    for (std::size_t f = 0; f < g.positions.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            plain.indices.push_back(static_cast<std::uint32_t>(plain.vertices.size()));
            const glm::vec2 uv = g.uvs[f][static_cast<std::size_t>(k)];
            plain.vertices.push_back({g.positions[f][static_cast<std::size_t>(k)], {0, 0, 1}, {uv.x, 1.0f - uv.y}});
        }
    // 14 bits over the grid's 1.5 units: steps of 1e-4; 12 bits of a unit: 2.4e-4.
    EXPECT_EQ(triangles(compressed.mesh, 1e-2f), triangles(plain, 1e-2f));
    EXPECT_TRUE(compressed.mesh.hasTexCoords);
}

TEST(GltfDraco, AStreamThatDoesNotDecodeOrDisagreesWithItsAccessorsIsRefusedByPointer) {
    TempDir dir;
    const Encoded e = encode(grid());
    const std::string at = "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression";

    write(dir.path(), dracoGltf(e, e.points + 1, 3 * e.triangles), e.bytes);
    std::string error = inputErrorOf([&] { loadGltf(dir / "grid.gltf"); });
    EXPECT_NE(error.find(at + ": buffer view 0 decodes to " + std::to_string(e.points) + " points, but POSITION's accessor holds " +
                         std::to_string(e.points + 1)),
              std::string::npos)
        << error;

    write(dir.path(), dracoGltf(e, e.points, 3 * e.triangles + 3), e.bytes);
    error = inputErrorOf([&] { loadGltf(dir / "grid.gltf"); });
    EXPECT_NE(error.find("but the indices' accessor holds"), std::string::npos) << error;

    std::string garbage = e.bytes;
    for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>(i * 37);
    write(dir.path(), dracoGltf(e, e.points, 3 * e.triangles), garbage);
    error = inputErrorOf([&] { loadGltf(dir / "grid.gltf"); });
    EXPECT_NE(error.find(at + ": buffer view 0 is not a Draco stream"), std::string::npos) << error;

    std::string cut = e.bytes.substr(0, e.bytes.size() / 2);
    cut.resize(e.bytes.size(), '\0');
    write(dir.path(), dracoGltf(e, e.points, 3 * e.triangles), cut);
    error = inputErrorOf([&] { loadGltf(dir / "grid.gltf"); });
    EXPECT_NE(error.find(at + ": buffer view 0 "), std::string::npos) << error;

    Json noView = dracoGltf(e, e.points, 3 * e.triangles);
    noView["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"].erase("bufferView");
    write(dir.path(), noView, e.bytes);
    error = inputErrorOf([&] { loadGltf(dir / "grid.gltf"); });
    EXPECT_NE(error.find(at + "/bufferView: is missing"), std::string::npos) << error;
}
