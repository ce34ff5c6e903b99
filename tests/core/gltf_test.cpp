// glTF 2.0 in and out: files made at test time (each with the quirk it tests), the documented
// conversion of materials, lights and texture transforms, broken files refused with the JSON
// pointer of what is wrong, and the round trips (glTF import, export, import; OBJ export, import).
// The Khronos sample assets in ../shared/models/gltf are read where they exist.
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/gltf.h"
#include "phong/core/gltf_materials.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/obj_export.h"
#include "phong/core/scene_json.h"
#include "phong/core/texture_image.h"
#include "phong/core/three_export.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <cstring>
#include <functional>
#include <limits>
#include <fstream>
#include <sys/stat.h>

using namespace phong;
using phong::test::inputErrorOf;
using phong::test::TempDir;
using phong::test::readText;
using phong::test::writeText;
using Json = nlohmann::json;

namespace {

// A glTF file under construction: accessors over one binary buffer, written beside the JSON.
struct GltfBuilder {
    Json doc{{"asset", {{"version", "2.0"}}}, {"bufferViews", Json::array()}, {"accessors", Json::array()}};
    std::string bin;

    int view(const void* data, std::size_t bytes) {
        while (bin.size() % 4) bin.push_back('\0');
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
        bin.append(static_cast<const char*>(data), bytes);
        return static_cast<int>(doc["bufferViews"].size() - 1);
    }
    int floats(const std::vector<float>& values, const char* type, int components) {
        Json a{{"bufferView", view(values.data(), values.size() * 4)}, {"componentType", 5126},
               {"count", values.size() / static_cast<std::size_t>(components)}, {"type", type}};
        if (components == 3) {
            glm::vec3 lo(1e30f), hi(-1e30f);
            for (std::size_t i = 0; i < values.size(); i += 3)
                for (int c = 0; c < 3; ++c) {
                    lo[c] = std::min(lo[c], values[i + static_cast<std::size_t>(c)]);
                    hi[c] = std::max(hi[c], values[i + static_cast<std::size_t>(c)]);
                }
            a["min"] = {lo.x, lo.y, lo.z};
            a["max"] = {hi.x, hi.y, hi.z};
        }
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size() - 1);
    }
    int indices(const std::vector<std::uint16_t>& values) {
        doc["accessors"].push_back({{"bufferView", view(values.data(), values.size() * 2)}, {"componentType", 5123},
                                    {"count", values.size()}, {"type", "SCALAR"}});
        return static_cast<int>(doc["accessors"].size() - 1);
    }
    // A primitive over positions (and normals, uvs when given).
    Json primitive(const std::vector<float>& positions, const std::vector<std::uint16_t>& index, int mode = 4,
                   const std::vector<float>& normals = {}, const std::vector<float>& uvs = {}) {
        Json p{{"attributes", {{"POSITION", floats(positions, "VEC3", 3)}}}, {"mode", mode}};
        if (!normals.empty()) p["attributes"]["NORMAL"] = floats(normals, "VEC3", 3);
        if (!uvs.empty()) p["attributes"]["TEXCOORD_0"] = floats(uvs, "VEC2", 2);
        if (!index.empty()) p["indices"] = indices(index);
        return p;
    }
    // One node "n" placing one mesh "m" of `primitive`.
    void placeOne(const Json& primitive) {
        doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", {primitive}}}});
        doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    }
    // The same as one GLB: the buffer is its BIN chunk.
    void writeGlb(const std::filesystem::path& path) {
        while (bin.size() % 4) bin.push_back('\0');
        doc["buffers"] = Json::array({{{"byteLength", bin.size()}}});
        writeText(path, glbBytes(GltfExport{doc.dump(), bin, {}})); // the container the export writes
    }
    void write(const std::filesystem::path& path) {
        const std::string binName = path.stem().string() + ".bin";
        doc["buffers"] = Json::array({{{"byteLength", bin.size()}, {"uri", binName}}});
        writeText(path, doc.dump(1));
        std::ofstream(path.parent_path() / binName, std::ios::binary) << bin;
    }
};

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};
const std::vector<float> kTriangleNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
const std::vector<float> kQuad = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}; // a strip: 0 1 2, 2 1 3

// The colour of kTriangle's `corner` in `part`: found by position, since the vertex-cache
// reordering keeps the corners' order only per triangle; (-1, -1, -1, -1) where none is there.
glm::vec4 triangleCornerColour(const MeshData& mesh, std::size_t part, std::size_t corner) {
    const MeshPart& p = mesh.parts[part];
    for (std::uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i)
        if (mesh.vertices[mesh.indices[i]].position == glm::vec3(kTriangle[3 * corner], kTriangle[3 * corner + 1], kTriangle[3 * corner + 2]))
            return mesh.colours[mesh.indices[i]];
    return glm::vec4(-1.0f);
}

std::string allWarnings(const Diagnostics& d) {
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    return all;
}

glm::vec3 geometricNormal(const MeshData& mesh, std::size_t triangle) {
    const glm::vec3 a = mesh.vertices[mesh.indices[3 * triangle]].position, b = mesh.vertices[mesh.indices[3 * triangle + 1]].position,
                    c = mesh.vertices[mesh.indices[3 * triangle + 2]].position;
    return glm::normalize(glm::cross(b - a, c - a));
}

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, tolerance) << what;
    EXPECT_NEAR(a.y, b.y, tolerance) << what;
    EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

} // namespace

TEST(GltfImport, EveryTrianglePrimitiveOfEveryNodeIsAPartWithItsNodeTransform) {
    TempDir dir;
    GltfBuilder g;
    g.doc["meshes"] = Json::array({
        {{"name", "tri"}, {"primitives", {g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals)}}},
        {{"name", "quad"},
         {"primitives", {g.primitive(kQuad, {0, 1, 2, 3}, 5), g.primitive(kQuad, {0, 1, 3, 2}, 6), g.primitive(kQuad, {0, 1}, 1)}}},
    });
    g.doc["nodes"] = Json::array({
        {{"name", "left"}, {"mesh", 0}, {"translation", {2, 0, 0}}, {"scale", {2, 2, 2}}},
        {{"name", "right"}, {"children", {2}}, {"rotation", {0, 1, 0, 0}}}, // half a turn about Y
        {{"name", "mirror"}, {"mesh", 1}, {"scale", {-1, 1, 1}}},
    });
    g.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    g.write(dir / "nodes.gltf");

    Diagnostics d;
    const GltfModel model = loadGltf(dir / "nodes.gltf", &d);
    const MeshData& mesh = model.mesh;
    ASSERT_EQ(mesh.parts.size(), 3u);
    EXPECT_EQ(mesh.parts[0].name, "left/tri");
    EXPECT_EQ(mesh.parts[1].name, "mirror/quad");
    EXPECT_EQ(mesh.parts[2].name, "mirror/quad (2)");
    EXPECT_EQ(mesh.triangleCount(), 1u + 2u + 2u); // the strip and the fan, 2 triangles each; the lines skipped
    EXPECT_NE(allWarnings(d).find("1 primitives of points or lines skipped"), std::string::npos) << allWarnings(d);
    // Node transforms applied: left's second vertex at 2 (1,0,0) + (2,0,0).
    bool found = false;
    for (std::uint32_t i = mesh.parts[0].firstIndex; i < mesh.parts[0].firstIndex + 3; ++i)
        found = found || glm::length(mesh.vertices[mesh.indices[i]].position - glm::vec3(4, 0, 0)) < 1e-6f;
    EXPECT_TRUE(found);
    // The mirror under a half turn: x flipped twice, z flipped once. Its triangles, generated flat
    // (no NORMAL), still face their normals: the mirroring swapped their winding back.
    for (std::size_t t = 1; t < mesh.triangleCount(); ++t) {
        const glm::vec3 n = mesh.vertices[mesh.indices[3 * t]].normal;
        EXPECT_GT(glm::dot(n, geometricNormal(mesh, t)), 0.99f) << "triangle " << t;
        // The quad faced +Z; mirrored in x and turned, it faces -Z, as the normal matrix says.
        EXPECT_NEAR(n.z, -1.0f, 1e-5f) << "triangle " << t;
    }
    // The file's own normals go through the normal matrix too.
    EXPECT_GT(glm::dot(mesh.vertices[mesh.indices[0]].normal, geometricNormal(mesh, 0)), 0.99f);
}

TEST(GltfMaterials, MetallicRoughnessSpecularAndIorConvertByTheDocumentedMapping) {
    PbrMaterial dielectric;
    dielectric.baseColor = {0.8f, 0.4f, 0.2f, 0.5f};
    dielectric.metallic = 0.0f;
    dielectric.roughness = 0.5f;
    Material m = phongFromPbr(dielectric, "paint");
    expectNear(m.kd * m.Od, {0.8f, 0.4f, 0.2f}, 1e-6f, "kd Od is the base colour");
    expectNear(m.ka * m.Oa, m.kd * m.Od, 1e-6f, "ka Oa is kd Od");
    expectNear(m.ks * m.Os, glm::vec3(0.04f), 1e-6f, "ks Os is f0(1.5)");
    EXPECT_NEAR(m.n, 2.0f / (0.25f * 0.25f) - 2.0f, 1e-3f); // alpha = 0.25: n = 30
    EXPECT_EQ(m.d, 1.0f) << "OPAQUE ignores the alpha";
    dielectric.blended = true;
    EXPECT_EQ(phongFromPbr(dielectric, "paint").d, 0.5f);

    PbrMaterial metal = dielectric;
    metal.metallic = 1.0f;
    m = phongFromPbr(metal, "gold");
    EXPECT_EQ(m.kd, 0.0f);
    expectNear(m.ks * m.Os, {0.8f, 0.4f, 0.2f}, 1e-6f, "a metal's specular is its base colour");

    PbrMaterial specular = dielectric;
    specular.specular = 0.5f;
    specular.specularColor = {10.0f, 5.0f, 50.0f}; // above 1, as KHR_materials_specular allows
    specular.ior = 2.0f;
    m = phongFromPbr(specular, "coated");
    const float f0 = (1.0f / 3.0f) * (1.0f / 3.0f);
    expectNear(m.ks * m.Os, glm::vec3(std::min(10 * f0, 1.0f), 5 * f0, 1.0f) * 0.5f, 1e-6f, "min(f0 colour, 1) factor");

    // n and roughness: inverse functions of each other over the slider's range.
    for (const float n : {1.0f, 2.0f, 10.0f, 32.0f, 128.0f, 1000.0f, 2048.0f})
        EXPECT_NEAR(shininessFromRoughness(roughnessFromShininess(n)) / n, 1.0f, 1e-4f) << n;
    EXPECT_EQ(shininessFromRoughness(0.0f), kShininessMax);
    EXPECT_EQ(shininessFromRoughness(1.0f), kShininessMin);
}

TEST(GltfImport, MaterialsWithTheirMapsTransformsAndWhatHasNoPhongMeaningSaidOnce) {
    TempDir dir;
    // A 4x4 image of distinct texels (a binary PPM: the decoder reads it whatever the name says).
    {
        std::ofstream out(dir / "tex image.png", std::ios::binary);
        out << "P6\n4 4\n255\n";
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) out.put(static_cast<char>(40 + 60 * x)).put(static_cast<char>(40 + 60 * y)).put('\x80');
    }
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "tex%20image.png"}}});
    g.doc["samplers"] = Json::array({{{"wrapS", 33071}, {"wrapT", 33648}}}); // clamped in s, mirrored in t
    g.doc["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}});
    g.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_specular"};
    g.doc["materials"] = Json::array({
        {{"name", "Shifted Paint"},
         {"pbrMetallicRoughness",
          {{"baseColorTexture",
            {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.25, 0.5}}, {"scale", {0.5, 0.25}}, {"rotation", 0.3}}}}}}},
           {"metallicFactor", 0.0}}},
         {"normalTexture", {{"index", 0}}},
         {"occlusionTexture", {{"index", 0}}}},
        {{"name", "rough"},
         {"occlusionTexture", {{"index", 0}}},
         {"emissiveTexture", {{"index", 0}}},
         {"emissiveFactor", {1, 0, 0}},
         {"extensions", {{"KHR_materials_specular", {{"specularColorTexture", {{"index", 0}}}}}}}},
    });
    const std::vector<float> uvs = {0.1f, 0.2f, 0.9f, 0.3f, 0.4f, 0.95f};
    Json prim = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, uvs);
    prim["material"] = 0;
    Json second = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, uvs);
    second["material"] = 1;
    g.doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", {prim, second}}}});
    g.doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    g.write(dir / "maps.gltf");

    Diagnostics d;
    const GltfModel model = loadGltf(dir / "maps.gltf", &d);
    ASSERT_EQ(model.materials.size(), 2u);
    const std::string id = materialIdFromName("Shifted Paint");
    ASSERT_TRUE(model.materials.count(id)) << id;
    EXPECT_EQ(model.mesh.parts[0].material, id);
    const Material& paint = model.materials.at(id);
    ASSERT_TRUE(paint.maps[MapSlot::Diffuse]);
    const TextureMap& map = *paint.maps[MapSlot::Diffuse];
    // glTF has no ambient term: the ambient light sees the base colour texture too (issue 37).
    ASSERT_TRUE(paint.maps[MapSlot::Ambient]);
    EXPECT_EQ(paint.maps[MapSlot::Ambient]->path, map.path);
    EXPECT_EQ(map.path, (std::filesystem::absolute(dir.path()) / "tex image.png").lexically_normal().string());
    EXPECT_TRUE(map.clamp);
    EXPECT_EQ(map.scale, glm::vec2(0.5f, 0.25f));
    EXPECT_NEAR(map.rotationDeg, glm::degrees(0.3f), 1e-5f);
    EXPECT_NEAR(map.offset.x, 0.25f + std::sin(0.3f) * 0.25f, 1e-6f);
    EXPECT_NEAR(map.offset.y, 1.0f - 0.5f - std::cos(0.3f) * 0.25f, 1e-6f);
    ASSERT_TRUE(model.materials.at("rough").maps[MapSlot::Specular]);

    // What the renderer samples at each vertex is the texel glTF's rule picks: (u', v') =
    // offset + R scale (u, v), v' down the image, R = (cos r, sin r; -sin r, cos r) (what the
    // TextureTransformTest sample's markers call right).
    const TextureImage image = loadTextureImage(map.path);
    for (int i = 0; i < 3; ++i) {
        const glm::vec2 gltf(uvs[static_cast<std::size_t>(2 * i)], uvs[static_cast<std::size_t>(2 * i + 1)]);
        const glm::vec2 scaled = glm::vec2(0.5f, 0.25f) * gltf;
        const float c = std::cos(0.3f), s = std::sin(0.3f);
        const glm::vec2 picked = glm::vec2(0.25f, 0.5f) + glm::vec2(c * scaled.x + s * scaled.y, -s * scaled.x + c * scaled.y);
        const int x = static_cast<int>(picked.x * 4), yFromTop = static_cast<int>(picked.y * 4);
        const Vertex& v = model.mesh.vertices[model.mesh.indices[static_cast<std::size_t>(i)]];
        // Read as data (not colour): the texel's red and green say which it is.
        const glm::vec3 red = sampleTexels(image, map, TexelRead::Rgb, mapCoordinates(map, v.uv), TextureFilter::Nearest);
        EXPECT_NEAR(red.r * 255.0f, 40 + 60 * x, 0.5f) << "vertex " << i;
        EXPECT_NEAR(red.g * 255.0f, 40 + 60 * yFromTop, 0.5f) << "vertex " << i;
    }
    // Each feature with no Phong meaning named once, with how many materials have it.
    const std::string warnings = allWarnings(d);
    // The mirrored sampler is used by six maps of two materials: counted by material. The
    // emission and the occlusion are drawn, so they are not named.
    EXPECT_NE(warnings.find("no Phong meaning, left out: MIRRORED_REPEAT wrapping (2 materials), different wrapping in s "
                            "and t (2 materials)"),
              std::string::npos)
        << warnings;
    const Material& glowing = model.materials.at("rough");
    EXPECT_EQ(glowing.Ke, glm::vec3(1.0f, 0.0f, 0.0f));
    ASSERT_TRUE(glowing.maps[MapSlot::Emission]);
    EXPECT_EQ(glowing.maps[MapSlot::Emission]->path, map.path);
    EXPECT_EQ(d.warnings.size(), 1u) << warnings;
}

TEST(GltfImport, PunctualLightsBecomeLightsWithTheirKindsPlacesAndRelativeStrengths) {
    TempDir dir;
    GltfBuilder g;
    g.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    g.doc["extensions"]["KHR_lights_punctual"]["lights"] = Json::array({
        {{"name", "key light"}, {"type", "point"}, {"color", {1.0, 0.5, 0.0}}, {"intensity", 10.0}},
        {{"name", "spot"}, {"type", "spot"}, {"intensity", 5.0}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.4}}}},
        {{"type", "directional"}, {"intensity", 2.0}},
    });
    g.doc["meshes"] = Json::array({{{"primitives", {g.primitive(kTriangle, {0, 1, 2})}}}});
    const float s = std::sqrt(0.5f);
    g.doc["nodes"] = Json::array({
        {{"mesh", 0}},
        {{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
        // Rotated a quarter turn about X: -Z turns to -Y, straight down.
        {{"translation", {0, 5, 0}}, {"rotation", {-s, 0, 0, s}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}},
        {{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}},
    });
    g.write(dir / "lights.gltf");
    const GltfModel model = loadGltf(dir / "lights.gltf");
    ASSERT_EQ(model.lights.size(), 3u);
    const Light& point = model.lights[0];
    EXPECT_EQ(point.id, "key_light");
    EXPECT_EQ(point.kind, LightKind::Point);
    expectNear(point.position, {1, 2, 3}, 1e-6f, "point position");
    expectNear(point.ld, {1.0f, 0.5f, 0.0f}, 1e-6f, "the brightest light is 1");
    const Light& spot = model.lights[1];
    EXPECT_EQ(spot.kind, LightKind::Spot);
    expectNear(spot.ld, glm::vec3(0.5f), 1e-6f, "half the point's intensity");
    expectNear(spot.direction, {0, -1, 0}, 1e-5f, "the spot looks down its node's -Z");
    EXPECT_NEAR(spot.innerDeg, glm::degrees(0.2f), 1e-4f);
    EXPECT_NEAR(spot.outerDeg, glm::degrees(0.4f), 1e-4f);
    EXPECT_EQ(model.lights[2].kind, LightKind::Directional);
    expectNear(model.lights[2].direction, {0, 0, -1}, 1e-6f, "directional");
    EXPECT_EQ(model.lights[2].id, "light2");
}

TEST(GltfImport, BrokenFilesAreRefusedNamingTheFileAndTheJsonPointer) {
    TempDir dir;
    const auto file = (dir / "broken.gltf").string();
    const auto refused = [&](const std::function<void(GltfBuilder&)>& breakIt) {
        GltfBuilder g;
        g.doc["meshes"] = Json::array({{{"primitives", {g.primitive(kTriangle, {0, 1, 2})}}}});
        g.doc["nodes"] = Json::array({{{"mesh", 0}}});
        breakIt(g);
        g.write(dir / "broken.gltf");
        return inputErrorOf([&] { loadGltf(file); });
    };
    EXPECT_EQ(refused([](GltfBuilder&) {}), "(no error)");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["accessors"][0]["count"] = 100; }),
              file + ": /accessors/0: 100 elements read past the end of buffer view 0 (36 bytes)");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["accessors"][1]["byteOffset"] = 4; }),
              file + ": /accessors/1: 3 elements read past the end of buffer view 1 (6 bytes)");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7; }),
              file + ": /meshes/0/primitives/0/attributes/POSITION: accessor 7 does not exist (the file has 2)");
    EXPECT_EQ(refused([](GltfBuilder& g) {
                  const std::uint16_t bad[3] = {0, 1, 9};
                  std::memcpy(&g.bin[36], bad, 6);
              }),
              file + ": /meshes/0/primitives/0/indices: index 9 (element 2) is past the 3 vertices");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["bufferViews"][1]["byteLength"] = 600; }),
              file + ": /bufferViews/1: bytes 36 to 636 lie past the end of buffer 0 (42 bytes)");
    EXPECT_EQ(refused([](GltfBuilder& g) { 
                  g.doc["nodes"][0]["children"] = {0};
                  g.doc["scenes"] = Json::array({{{"nodes", {0}}}});
              }), file + ": /nodes/0: is reached twice: nodes must form trees");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["meshes"][0]["primitives"][0]["material"] = 3; }),
              file + ": /meshes/0/primitives/0/material: material 3 does not exist");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["extensionsRequired"] = {"EXT_texture_webp"}; }),
              file + ": requires the extension \"EXT_texture_webp\", which this program does not read");
    EXPECT_EQ(refused([](GltfBuilder& g) { g.doc["meshes"][0]["primitives"][0]["mode"] = 0; }), file + ": holds no triangles");
    EXPECT_EQ(refused([](GltfBuilder& g) {
                  g.doc["images"] = Json::array({{{"bufferView", 0}, {"mimeType", "image/png"}}});
                  g.doc["bufferViews"][0]["byteOffset"] = 40;
              }),
              file + ": /bufferViews/0: the image's bytes lie past the end of buffer 0");
    // The buffer file missing: readInputFile's words, naming it.
    {
        GltfBuilder g;
        g.doc["meshes"] = Json::array({{{"primitives", {g.primitive(kTriangle, {0, 1, 2})}}}});
        g.write(dir / "lost.gltf");
        std::filesystem::remove(dir / "lost.bin");
        const std::string message = inputErrorOf([&] { loadGltf(dir / "lost.gltf"); });
        EXPECT_NE(message.find((dir / "lost.gltf").string() + ": not a readable glTF file:"), std::string::npos) << message;
        EXPECT_NE(message.find("lost.bin"), std::string::npos) << message;
    }
    // Not JSON, not a GLB, a FIFO.
    writeText(dir / "text.gltf", "{ not json");
    EXPECT_NE(inputErrorOf([&] { loadGltf(dir / "text.gltf"); }).find((dir / "text.gltf").string() + ": not a readable glTF file"),
              std::string::npos);
    writeText(dir / "wrong.glb", "glTX and then some bytes of nothing");
    EXPECT_EQ(inputErrorOf([&] { loadGltf(dir / "wrong.glb"); }),
              (dir / "wrong.glb").string() + ": does not start with \"glTF\": not a GLB file");
    ASSERT_EQ(::mkfifo((dir / "pipe.glb").c_str(), 0600), 0);
    EXPECT_NE(inputErrorOf([&] { loadGltf(dir / "pipe.glb"); }).find("not a regular file (a FIFO)"), std::string::npos);
}

// Issue 37: geometry as real pipelines write it. A sparse accessor (core glTF 2.0: a base, or
// zeros, with some elements replaced) and KHR_mesh_quantization's integer attributes (gltfpack's
// default) are read, not refused; a sparse accessor's indices and values are checked as every
// buffer view is.
TEST(GltfImport, SparseAccessorsAndQuantizedAttributesAreRead) {
    TempDir dir;
    const auto positionsOf = [](const MeshData& mesh) {
        std::vector<glm::vec3> p;
        for (std::uint32_t i = 0; i < 3; ++i) p.push_back(mesh.vertices[mesh.indices[i]].position);
        return p;
    };
    // kTriangle with vertex 2 moved from (0, 1, 0) to (0, 2, 0.5) by a sparse substitution, over
    // the base's buffer view and over zeros (vertices 1 and 2 given, 0 left at the origin).
    for (const bool overZeros : {false, true}) {
        GltfBuilder g;
        Json p = g.primitive(kTriangle, {0, 1, 2});
        Json& positions = g.doc["accessors"][p["attributes"]["POSITION"].get<int>()];
        const std::vector<std::uint8_t> which = overZeros ? std::vector<std::uint8_t>{1, 2} : std::vector<std::uint8_t>{2};
        const std::vector<float> values = overZeros ? std::vector<float>{1, 0, 0, 0, 2, 0.5f} : std::vector<float>{0, 2, 0.5f};
        positions["sparse"] = {{"count", which.size()},
                               {"indices", {{"bufferView", g.view(which.data(), which.size())}, {"componentType", 5121}}},
                               {"values", {{"bufferView", g.view(values.data(), values.size() * 4)}}}};
        positions["max"] = {1, 2, 0.5};
        if (overZeros) positions.erase("bufferView");
        g.doc["meshes"] = Json::array({{{"primitives", {p}}}});
        g.doc["nodes"] = Json::array({{{"mesh", 0}}});
        g.write(dir / "sparse.gltf");
        const MeshData mesh = loadGltf(dir / "sparse.gltf").mesh;
        ASSERT_EQ(mesh.triangleCount(), 1u);
        const std::vector<glm::vec3> expected = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0.5f}};
        EXPECT_EQ(positionsOf(mesh), expected) << (overZeros ? "over zeros" : "over its buffer view");
    }
    // Quantized: POSITION as shorts scaled back by the node, NORMAL as normalised bytes,
    // TEXCOORD_0 as normalised unsigned shorts, the extension required.
    {
        GltfBuilder g;
        const std::int16_t position[9] = {0, 0, 0, 100, 0, 0, 0, 100, 0};
        const std::int8_t normal[12] = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0}; // each padded to 4 bytes
        const std::uint16_t uv[6] = {0, 0, 65535, 0, 0, 65535};
        const std::uint16_t index[3] = {0, 1, 2};
        g.doc["accessors"] = Json::array({
            {{"bufferView", g.view(position, sizeof position)}, {"componentType", 5122}, {"count", 3}, {"type", "VEC3"},
             {"min", {0, 0, 0}}, {"max", {100, 100, 0}}},
            {{"bufferView", g.view(normal, sizeof normal)}, {"componentType", 5120}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}},
            {{"bufferView", g.view(uv, sizeof uv)}, {"componentType", 5123}, {"normalized", true}, {"count", 3}, {"type", "VEC2"}},
            {{"bufferView", g.view(index, sizeof index)}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}},
        });
        g.doc["bufferViews"][1]["byteStride"] = 4;
        g.doc["meshes"] = Json::array({{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}}}}}});
        g.doc["nodes"] = Json::array({{{"mesh", 0}, {"scale", {0.01, 0.01, 0.01}}}});
        g.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
        g.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
        g.write(dir / "quantized.gltf");
        const MeshData mesh = loadGltf(dir / "quantized.gltf").mesh;
        ASSERT_EQ(mesh.triangleCount(), 1u);
        for (std::uint32_t i = 0; i < 3; ++i) {
            const Vertex& v = mesh.vertices[mesh.indices[i]];
            expectNear(v.position, glm::vec3(kTriangle[3 * i], kTriangle[3 * i + 1], kTriangle[3 * i + 2]), 1e-6f, "position");
            expectNear(v.normal, glm::vec3(0, 0, 1), 1e-6f, "normal");
        }
        EXPECT_NEAR(mesh.vertices[mesh.indices[1]].uv.x, 1.0f, 1e-6f);
        EXPECT_NEAR(mesh.vertices[mesh.indices[2]].uv.y, 0.0f, 1e-6f); // glTF's v down, ours up: 1 - 1
    }
    // A sparse accessor's parts are checked like any buffer view's.
    const auto file = (dir / "broken.gltf").string();
    const auto refused = [&](const std::function<void(GltfBuilder&, Json&)>& breakIt) {
        GltfBuilder g;
        Json p = g.primitive(kTriangle, {0, 1, 2});
        const std::uint8_t which[1] = {2};
        const float values[3] = {0, 2, 0};
        Json& positions = g.doc["accessors"][p["attributes"]["POSITION"].get<int>()];
        positions["sparse"] = {{"count", 1},
                               {"indices", {{"bufferView", g.view(which, 1)}, {"componentType", 5121}}},
                               {"values", {{"bufferView", g.view(values, sizeof values)}}}};
        breakIt(g, positions);
        g.doc["meshes"] = Json::array({{{"primitives", {p}}}});
        g.doc["nodes"] = Json::array({{{"mesh", 0}}});
        g.write(dir / "broken.gltf");
        return inputErrorOf([&] { loadGltf(file); });
    };
    EXPECT_EQ(refused([](GltfBuilder&, Json&) {}), "(no error)");
    EXPECT_EQ(refused([](GltfBuilder& g, Json&) { g.bin[44] = 7; }), // the sparse index, after 36 + 6 + 2 bytes
              file + ": /accessors/0/sparse/indices: index 7 (item 0) is past the accessor's 3 elements");
    EXPECT_EQ(refused([](GltfBuilder&, Json& a) { a["sparse"]["count"] = 4; }),
              file + ": /accessors/0/sparse/count: 4: must be 1 to the accessor's count (3)");
    EXPECT_EQ(refused([](GltfBuilder&, Json& a) { a["sparse"]["values"]["byteOffset"] = 8; }),
              file + ": /accessors/0/sparse/values: 1 items of 12 bytes from byte 8 read past the end of buffer view 3 (12 bytes)");
    EXPECT_EQ(refused([](GltfBuilder&, Json& a) { a["sparse"]["indices"]["componentType"] = 5126; }),
              file + ": /accessors/0/sparse/indices/componentType: must be 5121, 5123 or 5125 (unsigned byte, short or int)");
    EXPECT_EQ(refused([](GltfBuilder&, Json& a) {
                  a.erase("bufferView");
                  a["count"] = 30000000;
              }),
              file + ": /accessors/0/sparse: 30000000 elements: a sparse accessor is made dense, and a model holds at most 20000000 vertices");
    // Many of them, each allowed alone, are not together: two primitives' positions and normals,
    // each zero-based and 6,000,000 elements (72 MB): the fourth is refused before it is made.
    {
        GltfBuilder g;
        const std::vector<float> values(3, 0.5f);
        const std::uint8_t which[1] = {0};
        Json sparse{{"count", 1},
                    {"indices", {{"bufferView", g.view(which, 1)}, {"componentType", 5121}}},
                    {"values", {{"bufferView", g.view(values.data(), values.size() * 4)}}}};
        Json primitives = Json::array();
        for (int k = 0; k < 4; ++k)
            g.doc["accessors"].push_back({{"componentType", 5126}, {"count", 6000000}, {"type", "VEC3"}, {"sparse", sparse},
                                          {"min", {0, 0, 0}}, {"max", {1, 1, 1}}});
        for (int k = 0; k < 2; ++k) primitives.push_back({{"attributes", {{"POSITION", 2 * k}, {"NORMAL", 2 * k + 1}}}});
        g.doc["meshes"] = Json::array({{{"primitives", primitives}}});
        g.doc["nodes"] = Json::array({{{"mesh", 0}}});
        g.write(dir / "dense.gltf");
        EXPECT_EQ(inputErrorOf([&] { loadGltf(dir / "dense.gltf"); }),
                  (dir / "dense.gltf").string() +
                      ": /accessors/3/sparse: the file's sparse accessors made dense would take 274 MiB, more than 256 MiB and 64 times its buffers");
    }
}

// Issue 37: EXT_meshopt_compression (gltfpack -cc): the triangle's positions and indices
// encoded here with meshoptimizer's own encoder, in a buffer beside the "fallback" buffer that
// holds no data (which tinygltf alone refuses), are decoded into it; broken data, an unknown mode
// and a fallback declaring far more than the file could hold are refused by name.
TEST(GltfImport, MeshoptCompressedViewsAreDecodedAndBrokenOnesRefused) {
    TempDir dir;
    const unsigned int triangle[3] = {0, 1, 2};
    std::vector<unsigned char> vertices(meshopt_encodeVertexBufferBound(3, 12)), indices(meshopt_encodeIndexBufferBound(3, 3));
    vertices.resize(meshopt_encodeVertexBuffer(vertices.data(), vertices.size(), kTriangle.data(), 3, 12));
    indices.resize(meshopt_encodeIndexBuffer(indices.data(), indices.size(), triangle, 3));
    const auto write = [&](const std::function<void(Json&, std::string&)>& breakIt, bool glb) {
        std::string bin(vertices.begin(), vertices.end());
        while (bin.size() % 4) bin.push_back('\0');
        const std::size_t indicesAt = bin.size();
        bin.append(indices.begin(), indices.end());
        Json doc{{"asset", {{"version", "2.0"}}},
                 {"extensionsUsed", {"EXT_meshopt_compression"}},
                 {"extensionsRequired", {"EXT_meshopt_compression"}},
                 {"buffers", Json::array({{{"byteLength", bin.size()}},
                                          {{"byteLength", 48}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}})},
                 {"bufferViews", Json::array({
                      {{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 36}, {"byteStride", 12},
                       {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", vertices.size()},
                                                                     {"byteStride", 12}, {"count", 3}, {"mode", "ATTRIBUTES"}}}}}},
                      {{"buffer", 1}, {"byteOffset", 36}, {"byteLength", 12},
                       {"extensions", {{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", indicesAt}, {"byteLength", indices.size()},
                                                                     {"byteStride", 4}, {"count", 3}, {"mode", "TRIANGLES"}}}}}}})},
                 {"accessors", Json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                             {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                                            {{"bufferView", 1}, {"componentType", 5125}, {"count", 3}, {"type", "SCALAR"}}})},
                 {"meshes", Json::array({{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}})},
                 {"nodes", Json::array({{{"mesh", 0}}})}};
        breakIt(doc, bin);
        const std::filesystem::path path = dir / (glb ? "packed.glb" : "packed.gltf");
        if (!glb) {
            doc["buffers"][0]["uri"] = "packed.bin";
            writeText(path, doc.dump());
            std::ofstream(dir / "packed.bin", std::ios::binary) << bin;
            return path;
        }
        while (bin.size() % 4) bin.push_back('\0');
        writeText(path, glbBytes(GltfExport{doc.dump(), bin, {}}));
        return path;
    };
    for (const bool glb : {false, true}) {
        const MeshData mesh = loadGltf(write([](Json&, std::string&) {}, glb)).mesh;
        ASSERT_EQ(mesh.triangleCount(), 1u) << (glb ? "glb" : "gltf");
        for (std::uint32_t i = 0; i < 3; ++i)
            expectNear(mesh.vertices[mesh.indices[i]].position, glm::vec3(kTriangle[3 * i], kTriangle[3 * i + 1], kTriangle[3 * i + 2]),
                       0.0f, glb ? "glb" : "gltf");
    }
    const std::string at = (dir / "packed.gltf").string() + ": /bufferViews/0/extensions/EXT_meshopt_compression: ";
    EXPECT_EQ(inputErrorOf([&] { loadGltf(write([](Json&, std::string& bin) { bin[0] = '\x55'; }, false)); }),
              at + "meshoptimizer could not decode it (error -1): the data is broken");
    EXPECT_EQ(inputErrorOf([&] {
                  loadGltf(write([](Json& doc, std::string&) { doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["mode"] = "POINTS"; }, false));
              }),
              at + "mode \"POINTS\" is not one of ATTRIBUTES, TRIANGLES, INDICES");
    EXPECT_EQ(inputErrorOf([&] {
                  loadGltf(write([](Json& doc, std::string&) { doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = 4; }, false));
              }),
              at + "4 elements of 12 bytes do not fit the view's 36 bytes in its buffer");
    const std::string huge =
        inputErrorOf([&] { loadGltf(write([](Json& doc, std::string&) { doc["buffers"][1]["byteLength"] = 1ull << 40; }, false)); });
    EXPECT_EQ(huge, (dir / "packed.gltf").string() + ": /buffers/1: its compressed data would decode to 1099511627776 bytes, more than 64 "
                                                    "times the file's " + std::to_string(std::filesystem::file_size(dir / "packed.gltf")) +
                        ": no data compresses that far");
}

// Issue 38: tinygltf converts JSON to its own values recursively, so a file nested 20,000 deep
// (40 kB) overflowed the stack (SIGSEGV); and it checks a GLB's BIN chunk without the chunk's
// header, so a chunk claiming 8 bytes past the file's end was read. Both refused by name first.
TEST(GltfImport, DeepNestingAndAGlbChunkPastTheFilesEndAreRefusedBeforeTinygltfReadsThem) {
    TempDir dir;
    GltfBuilder g;
    g.doc["meshes"] = Json::array({{{"primitives", {g.primitive(kTriangle, {0, 1, 2})}}}});
    g.doc["nodes"] = Json::array({{{"mesh", 0}}});
    g.write(dir / "deep.gltf");
    std::string text = readText(dir / "deep.gltf");
    const std::string deep = "\"extras\": " + std::string(20000, '[') + std::string(20000, ']') + ",";
    text.insert(text.find("\"version\""), deep); // inside "asset"
    writeText(dir / "deep.gltf", text);
    std::string where = "asset.extras";
    for (int i = 0; i < 62; ++i) where += "[0]"; // the root and "asset" are the first two of the 64
    EXPECT_EQ(inputErrorOf([&] { loadGltf(dir / "deep.gltf"); }), (dir / "deep.gltf").string() + ": " + where + ": nested more than 64 deep");

    // A GLB of the same triangle, then its BIN chunk's length raised by 8.
    GltfBuilder b;
    b.doc["meshes"] = Json::array({{{"primitives", {b.primitive(kTriangle, {0, 1, 2})}}}});
    b.doc["nodes"] = Json::array({{{"mesh", 0}}});
    while (b.bin.size() % 4) b.bin.push_back('\0');
    b.doc["buffers"] = Json::array({{{"byteLength", b.bin.size()}}});
    std::string json = b.doc.dump();
    while (json.size() % 4) json.push_back(' ');
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const auto glb = [&](std::uint32_t binLength) {
        const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + b.bin.size());
        return "glTF" + u32(2) + u32(total) + u32(static_cast<std::uint32_t>(json.size())) + "JSON" + json + u32(binLength) +
               std::string("BIN\0", 4) + b.bin;
    };
    writeText(dir / "ok.glb", glb(static_cast<std::uint32_t>(b.bin.size())));
    EXPECT_EQ(inputErrorOf([&] { loadGltf(dir / "ok.glb"); }), "(no error)");
    writeText(dir / "long.glb", glb(static_cast<std::uint32_t>(b.bin.size() + 8)));
    EXPECT_EQ(inputErrorOf([&] { loadGltf(dir / "long.glb"); }),
              (dir / "long.glb").string() + ": its BIN chunk (" + std::to_string(b.bin.size() + 8) +
                  " bytes) runs past the end of the file");
}

// Issue 38: each node placing a mesh copies its vertices, so 1,000 nodes over a 12 MB buffer
// needed 36 GB. The nodes' vertices are counted from the accessors before any is copied.
TEST(GltfImport, NodesPlacingMoreVerticesThanAModelMayHaveAreRefusedBeforeAnyIsCopied) {
    TempDir dir;
    const auto file = [&](int nodes) {
        GltfBuilder g;
        std::vector<float> positions, normals;
        for (int i = 0; i < 60000; ++i) {
            positions.insert(positions.end(), {static_cast<float>(i % 300), static_cast<float>(i / 300), 0.0f});
            normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
        }
        g.doc["meshes"] = Json::array({{{"primitives", {g.primitive(positions, {0, 1, 2}, 4, normals)}}}});
        g.doc["nodes"] = Json::array();
        for (int i = 0; i < nodes; ++i) g.doc["nodes"].push_back({{"mesh", 0}, {"translation", {0, 0, i}}});
        const auto path = dir / ("nodes" + std::to_string(nodes) + ".gltf");
        g.write(path);
        return path;
    };
    const auto many = file(340); // 340 x 60,000 = 20,400,000
    EXPECT_EQ(inputErrorOf([&] { loadGltf(many); }),
              many.string() + ": /nodes: its nodes place 20400000 vertices (each node its mesh's): more than the 20000000 a model may have");
    const auto few = file(3);
    EXPECT_EQ(inputErrorOf([&] { loadGltf(few); }), "(no error)");
    EXPECT_EQ(loadGltf(few).mesh.vertices.size(), 180000u) << "each node's copy, as before";
}

// Issue 38: NaN, Inf and 1e39 in positions, normals, UVs, node transforms and light intensities
// loaded (and exported as null or nan); a model of subnormal extent (1e-44) exported -nan.
// Checked as an OBJ's numbers are.
TEST(GltfImport, NumbersThatAreNotFiniteAreRefusedAndATinyModelStaysFinite) {
    TempDir dir;
    const auto file = (dir / "values.gltf").string();
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const auto refused = [&](std::vector<float> positions, std::vector<float> normals, std::vector<float> uvs,
                             const std::function<void(GltfBuilder&)>& more = {}) {
        GltfBuilder g;
        g.doc["meshes"] = Json::array({{{"primitives", {g.primitive(positions, {0, 1, 2}, 4, normals, uvs)}}}});
        g.doc["nodes"] = Json::array({{{"mesh", 0}}});
        if (more) more(g);
        // min/max of a NaN accessor are not what is tested: written as the finite triangle's.
        g.doc["accessors"][0]["min"] = {0, 0, 0};
        g.doc["accessors"][0]["max"] = {1, 1, 0};
        g.write(dir / "values.gltf");
        return inputErrorOf([&] { loadGltf(file); });
    };
    const std::string notFinite = " is not a finite number (NaN, an infinity or past a float's range)";
    EXPECT_EQ(refused({0, 0, 0, 1, nan, 0, 0, 1, 0}, {}, {}), file + ": /meshes/0/primitives/0/attributes/POSITION: element 1" + notFinite);
    EXPECT_EQ(refused(kTriangle, {0, 0, 1, 0, 0, inf, 0, 0, 1}, {}), file + ": /meshes/0/primitives/0/attributes/NORMAL: element 1" + notFinite);
    EXPECT_EQ(refused(kTriangle, {}, {0, 0, 1, 0, 0, nan}), file + ": /meshes/0/primitives/0/attributes/TEXCOORD_0: element 2" + notFinite);
    EXPECT_EQ(refused(kTriangle, {}, {}, [](GltfBuilder& g) { g.doc["nodes"][0]["translation"] = {1e39, 0, 0}; }),
              file + ": /nodes/0: its transform is not finite (NaN, an infinity or past a float's range in matrix, translation, "
                     "rotation or scale, or their product with its parents')");
    EXPECT_EQ(refused(kTriangle, {}, {}, [](GltfBuilder& g) {
                  g.doc["extensionsUsed"] = {"KHR_lights_punctual"};
                  g.doc["extensions"]["KHR_lights_punctual"]["lights"] = Json::array({{{"type", "point"}, {"intensity", 1e39}}});
                  g.doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
              }),
              file + ": /extensions/KHR_lights_punctual/lights/0: its color, intensity or cone angles are not finite numbers");
    // A triangle 1e-44 across (subnormal floats): loaded, and its normalization stays finite.
    EXPECT_EQ(refused({0, 0, 0, 1e-44f, 0, 0, 0, 1e-44f, 0}, {}, {}), "(no error)");
    ModelSource tiny;
    tiny.filePath = file;
    const glm::mat4 normalization = modelNormalization(tiny, loadGltf(file).mesh.bounds);
    for (int i = 0; i < 16; ++i) EXPECT_TRUE(std::isfinite(glm::value_ptr(normalization)[i])) << i;
    // And its OBJ export reads back. One 5.8e-39 across is normalised by a finite 3.4e38 whose
    // normal matrix (the inverse, scale^3) overflowed: every normal went out as -nan, which the
    // OBJ reader refuses (the export fuzz target's first find). A node scaled by 1e-30 likewise.
    for (const float extent : {1e-44f, 5.8e-39f, 1.0f}) {
        EXPECT_EQ(refused({0, 0, 0, extent, 0, 0, 0, extent, 0}, {0, 1, 0, 0, 1, 0, 0, 1, 0}, {},
                          [&](GltfBuilder& g) {
                              if (extent == 1.0f) g.doc["nodes"][0]["scale"] = {1e-30, 1e-30, 1e-30};
                          }),
                  "(no error)");
        Scene scene;
        scene.model.filePath = file;
        const MeshData mesh = loadGltf(file).mesh;
        for (const Vertex& v : mesh.vertices) EXPECT_NEAR(v.normal.y, 1.0f, 1e-6f) << extent << " (the file's normals, +Y)";
        writeObj(scene, mesh, dir / "tiny.obj");
        EXPECT_EQ(inputErrorOf([&] { loadObj(dir / "tiny.obj"); }), "(no error)") << extent;
    }
}

// Issue 38: "pct%41.gltf" wrote the buffer URI "pct%41.bin" unescaped, which every reader
// (tinygltf, three.js, the validator) decodes to "pctA.bin": the export did not open again.
TEST(GltfRoundTrip, ABufferUriIsPercentEncodedSoTheExportOpensAgain) {
    TempDir dir;
    Scene scene;
    scene.model.primitive = Primitive::Cube;
    const MeshData mesh = makePrimitive(Primitive::Cube);
    writeGltf(scene, mesh, dir / "pct%41 box.gltf");
    const Json doc = Json::parse(readText(dir / "pct%41 box.gltf"));
    EXPECT_EQ(doc["buffers"][0]["uri"], "pct%2541%20box.bin");
    EXPECT_TRUE(std::filesystem::exists(dir / "pct%41 box.bin"));
    EXPECT_EQ(loadGltf(dir / "pct%41 box.gltf").mesh.triangleCount(), mesh.triangleCount());
}

namespace {

// A scene over `model` as opening it gives: its materials and lights.
Scene sceneOf(const std::filesystem::path& model) {
    Scene scene;
    scene.model.filePath = model.string();
    scene.materials = modelMaterials(scene.model);
    scene.materials.emplace(std::string(kDefaultMaterialId), Material{});
    scene.lights = modelLights(scene.model);
    return scene;
}

void expectSameMaterial(const Material& a, const Material& b, const std::string& id) {
    expectNear(a.kd * a.Od, b.kd * b.Od, 1e-5f, id + " kd Od");
    expectNear(a.ks * a.Os, b.ks * b.Os, 1e-5f, id + " ks Os");
    expectNear(a.ka * a.Oa, b.ka * b.Oa, 1e-5f, id + " ka Oa");
    EXPECT_NEAR(a.n / b.n, 1.0f, 1e-4f) << id;
    EXPECT_EQ(a.d, b.d) << id;
    for (const MapSlotInfo& slot : kMapSlots) {
        ASSERT_EQ(a.maps[slot.slot].has_value(), b.maps[slot.slot].has_value()) << id << " " << slot.key;
        if (!a.maps[slot.slot]) continue;
        EXPECT_EQ(a.maps[slot.slot]->clamp, b.maps[slot.slot]->clamp) << id;
        EXPECT_NEAR(a.maps[slot.slot]->scale.y, b.maps[slot.slot]->scale.y, 1e-6f) << id;
        EXPECT_NEAR(a.maps[slot.slot]->offset.x, b.maps[slot.slot]->offset.x, 1e-5f) << id;
        EXPECT_NEAR(a.maps[slot.slot]->offset.y, b.maps[slot.slot]->offset.y, 1e-5f) << id;
        EXPECT_NEAR(a.maps[slot.slot]->rotationDeg, b.maps[slot.slot]->rotationDeg, 1e-4f) << id;
    }
}

} // namespace

TEST(GltfRoundTrip, ImportExportImportGivesTheSameModelMaterialsAndLights) {
    TempDir dir;
    {
        // A real PNG (2x2, grey 127): a .glb carries its bytes, and an OBJ export writes them out.
        static const char kGreyPng[] =
            "\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x00\x02\x00\x00\x00\x02\x08\x02\x00\x00\x00\xfd\xd4\x9a\x73"
            "\x00\x00\x00\x0eIDAT\x78\xda\x63\xa8\x07\x03\x06\x08\x05\x00\x29\xba\x05\xf5\x0a\x9c\xa7\x4c"
            "\x00\x00\x00\x00IEND\xae\x42\x60\x82";
        std::ofstream out(dir / "grid.png", std::ios::binary);
        out.write(kGreyPng, sizeof kGreyPng - 1);
    }
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "grid.png"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    g.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_specular", "KHR_lights_punctual"};
    g.doc["extensions"]["KHR_lights_punctual"]["lights"] = Json::array(
        {{{"type", "spot"}, {"color", {1, 0.25, 0.5}}, {"spot", {{"outerConeAngle", 0.6}}}}});
    g.doc["materials"] = Json::array({
        {{"name", "metal"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.6, 0.2, 1}}, {"roughnessFactor", 0.3}}}},
        {{"name", "glass"},
         {"alphaMode", "BLEND"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.2, 0.3, 0.9, 0.4}},
           {"metallicFactor", 0.0},
           {"roughnessFactor", 0.05},
           {"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {3, 2}}, {"offset", {0.5, 0.1}}, {"rotation", -0.7}}}}}}}}},
         {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.7}, {"specularColorFactor", {20, 10, 5}}}}}}},
    });
    Json a = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
    a["material"] = 0;
    Json b = g.primitive(kQuad, {0, 1, 2, 3}, 5, {}, {0, 0, 1, 0, 0, 1, 1, 1});
    b["material"] = 1;
    g.doc["meshes"] = Json::array({{{"name", "body"}, {"primitives", {a}}}, {{"name", "pane"}, {"primitives", {b}}}});
    g.doc["nodes"] = Json::array({{{"name", "body"}, {"mesh", 0}, {"translation", {0, 0, 1}}},
                                  {{"name", "window"}, {"mesh", 1}, {"scale", {3, 1, 1}}},
                                  {{"translation", {0, 3, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}});
    g.write(dir / "first.gltf");

    Scene first = sceneOf(dir / "first.gltf");
    // An ambient term unlike the diffuse one, which glTF has no place for: it travels in
    // extras.phong, which import prefers.
    first.materials.at("metal").Oa = {0.1f, 0.2f, 0.9f};
    first.materials.at("metal").ka = 0.3f;
    // And a light's own diffuse and specular colours, which glTF's one colour cannot hold.
    first.lights[0].ld = {0.3f, 0.2f, 0.1f};
    first.lights[0].ls = {0.9f, 0.9f, 0.9f};
    // The environment and the display, which glTF has no place for, in the scene's extras.phong.
    first.environment.file = (dir / "room.hdr").string();
    first.environment.intensity = 0.7f;
    first.environment.rotationDeg = 30.0f;
    first.exposure = 0.5f;
    first.toneMap = ToneMap::Agx;
    const MeshData mesh = loadModelMesh(first.model);
    for (const char* name : {"again.gltf", "again.glb"}) {
        SCOPED_TRACE(name);
        writeGltf(first, mesh, dir / name);
        if (std::string(name) == "again.gltf") {
            const Json written = Json::parse(test::readText(dir / name));
            const Json& phong = written["scenes"][0]["extras"]["phong"];
            EXPECT_EQ(phong["environment"]["file"], "room.hdr") << "relative to the export, as a session keeps it";
            EXPECT_EQ(phong["environment"]["intensity"], 0.7f);
            EXPECT_EQ(phong["environment"]["rotation_deg"], 30.0f);
            EXPECT_EQ(phong["exposure"], 0.5f);
            EXPECT_EQ(phong["tone_map"], "agx");
            EXPECT_EQ(phong["output"], toString(first.output));
        }
        const Scene again = sceneOf(dir / name);
        const MeshData back = loadModelMesh(again.model);
        ASSERT_EQ(back.parts.size(), mesh.parts.size());
        for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
            EXPECT_EQ(back.parts[p].name, mesh.parts[p].name);
            EXPECT_EQ(back.parts[p].material, mesh.parts[p].material);
            EXPECT_EQ(back.parts[p].indexCount, mesh.parts[p].indexCount);
        }
        // The same shape in the scene: each model drawn normalised into the unit sphere.
        const glm::mat4 toWorldFirst = modelNormalization(first.model, mesh.bounds);
        const glm::mat4 toWorldBack = modelNormalization(again.model, back.bounds);
        for (std::size_t i = 0; i < mesh.indices.size(); ++i)
            expectNear(glm::vec3(toWorldBack * glm::vec4(back.vertices[back.indices[i]].position, 1.0f)),
                       glm::vec3(toWorldFirst * glm::vec4(mesh.vertices[mesh.indices[i]].position, 1.0f)), 1e-5f, "corner");
        for (std::size_t i = 0; i < mesh.indices.size(); ++i)
            EXPECT_EQ(back.vertices[back.indices[i]].uv, mesh.vertices[mesh.indices[i]].uv) << "corner " << i;
        ASSERT_EQ(again.materials.size(), first.materials.size());
        for (const auto& [id, m] : first.materials)
            if (id != kDefaultMaterialId) {
                ASSERT_TRUE(again.materials.count(id)) << id;
                expectSameMaterial(again.materials.at(id), m, id);
            }
        // Maps keep their image: a file beside a .gltf, the bytes inside a .glb.
        const TextureMap& map = *again.materials.at("glass").maps[MapSlot::Diffuse];
        EXPECT_EQ(gltfImageReference(map.path).has_value(), std::string(name) == "again.glb") << map.path;
        EXPECT_EQ(loadTextureImage(map.path).rgba, loadTextureImage((dir / "grid.png").string()).rgba);
        ASSERT_EQ(again.lights.size(), 1u);
        expectNear(again.lights[0].position, first.lights[0].position, 1e-5f, "light");
        expectNear(again.lights[0].direction, first.lights[0].direction, 1e-5f, "light direction");
        expectNear(again.lights[0].ld, first.lights[0].ld, 1e-6f, "light colour");
        expectNear(again.lights[0].ls, first.lights[0].ls, 1e-6f, "light specular colour");

        // And on to OBJ: MTL names only files, so a .glb's image is written out beside the MTL
        // (once, however many maps use it), and the OBJ opens with the same picture.
        const std::filesystem::path obj = dir / (std::string(name) + ".obj");
        Scene twice = again; // the image under two maps: one file, one note
        twice.materials.at("glass").maps[MapSlot::Specular] = twice.materials.at("glass").maps[MapSlot::Diffuse];
        const std::vector<std::string> notes = writeObj(twice, back, obj);
        if (std::string(name) == "again.glb") {
            ASSERT_EQ(notes.size(), 1u);
            EXPECT_EQ(notes[0], "material \"glass\": \"again.glb#/images/0\" is inside a glTF file, which an MTL cannot name: "
                                "written out as again.glb-again-image0.png");
        } else {
            EXPECT_TRUE(notes.empty()) << notes.front();
        }
        ModelSource objSource;
        objSource.filePath = obj.string();
        const MaterialMap objMaterials = modelMaterials(objSource);
        ASSERT_TRUE(objMaterials.count("glass"));
        ASSERT_TRUE(objMaterials.at("glass").maps[MapSlot::Diffuse].has_value());
        const TextureMap& objMap = *objMaterials.at("glass").maps[MapSlot::Diffuse];
        EXPECT_FALSE(gltfImageReference(objMap.path).has_value()) << objMap.path;
        EXPECT_EQ(std::filesystem::path(objMap.path).parent_path(), dir.path()) << objMap.path;
        EXPECT_EQ(loadTextureImage(objMap.path).rgba, loadTextureImage((dir / "grid.png").string()).rgba);
        ASSERT_TRUE(objMaterials.at("glass").maps[MapSlot::Specular].has_value());
        EXPECT_EQ(objMaterials.at("glass").maps[MapSlot::Specular]->path, objMap.path);
        if (std::string(name) == "again.glb") {
            EXPECT_EQ(std::filesystem::path(objMap.path).filename(), "again.glb-again-image0.png");
        }
    }
}

TEST(ObjExport, AMapWhoseImageInsideAGlbCannotBeReadIsLeftOutWithANote) {
    TempDir dir;
    writeText(dir / "broken.glb", "glTF and not much more");
    Scene scene;
    scene.model.primitive = Primitive::Torus;
    Material mapped;
    TextureMap map;
    map.path = (dir / "broken.glb").string() + "#/images/0";
    mapped.maps[MapSlot::Diffuse] = map;
    scene.materials = {{std::string(kDefaultMaterialId), mapped}};
    const std::vector<std::string> notes = writeObj(scene, makePrimitive(Primitive::Torus), dir / "torus.obj");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("broken.glb#/images/0\" left out, its image cannot be read"), std::string::npos) << notes[0];
    EXPECT_EQ(readText(dir / "torus.mtl").find("map_Kd"), std::string::npos);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 3u); // broken.glb, torus.obj, torus.mtl: no image
}

TEST(GltfImport, ExtrasPhongReplacesTheConversionOnlyWhenWholeAndIsClampedIntoRange) {
    TempDir dir;
    GltfBuilder g;
    g.doc["materials"] = Json::array({
        {{"name", "whole"},
         {"extras", {{"phong", {{"Oa", {0.1, 0.2, 0.3}}, {"Od", {0.4, 0.5, 0.6}}, {"Os", {2, 1, 1}}, {"ka", 0.25}, {"kd", 0.5},
                                {"ks", -1}, {"n", 1e9}, {"d", 0.75}}}}}},
        {{"name", "partial"}, {"extras", {{"phong", {{"Oa", {0.1, 0.2, 0.3}}, {"ka", 0.25}}}}}},
    });
    Json a = g.primitive(kTriangle, {0, 1, 2});
    a["material"] = 0;
    Json b = g.primitive(kTriangle, {0, 1, 2});
    b["material"] = 1;
    g.doc["meshes"] = Json::array({{{"primitives", {a, b}}}});
    g.doc["nodes"] = Json::array({{{"mesh", 0}}});
    g.write(dir / "extras.gltf");
    const GltfModel model = loadGltf(dir / "extras.gltf");
    const Material& whole = model.materials.at("whole");
    EXPECT_EQ(whole.Oa, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(whole.Os, glm::vec3(1.0f));
    EXPECT_EQ(whole.ka, 0.25f);
    EXPECT_EQ(whole.ks, 0.0f);
    EXPECT_EQ(whole.n, kShininessMax);
    EXPECT_EQ(whole.d, 0.75f);
    // Half an extras block is not trusted: the conversion of the (default) PBR values stands.
    const Material& partial = model.materials.at("partial");
    EXPECT_EQ(partial, phongFromPbr(PbrMaterial{}, "partial"));
}

TEST(ObjExport, TheExportedObjAndMtlReadBackWithTheSameMaterialsPartsAndTriangles) {
    TempDir dir;
    Scene scene;
    scene.model.primitive = Primitive::Torus;
    Material glossy = materialFromReflectances("glossy", {0.1f, 0.1f, 0.1f}, {0.6f, 0.2f, 0.1f}, {0.5f, 0.5f, 0.5f}, 77.0f);
    glossy.d = 0.5f;
    scene.materials = {{"my glossy", glossy}, {std::string(kDefaultMaterialId), Material{}}};
    scene.assign["torus"] = "my glossy";
    const MeshData mesh = makePrimitive(Primitive::Torus);
    writeObj(scene, mesh, dir / "torus.obj");
    ModelSource back;
    back.filePath = (dir / "torus.obj").string();
    const MaterialMap materials = modelMaterials(back);
    const MeshData read = loadModelMesh(back);
    EXPECT_EQ(read.triangleCount(), mesh.triangleCount());
    ASSERT_EQ(read.parts.size(), 1u);
    EXPECT_EQ(read.parts[0].name, "torus");
    EXPECT_EQ(read.parts[0].material, "my_glossy"); // MTL names are one token
    ASSERT_TRUE(materials.count("my_glossy"));
    expectSameMaterial(materials.at("my_glossy"), glossy, "my glossy");
    EXPECT_TRUE(read.hasTexCoords);
}

// Issue 38: names written into OBJ and MTL lines injected lines (a glTF node named
// "a\nmtllib /etc/passwd" added a library, a vertex and a face), and "My Model.obj" wrote
// "mtllib My Model.mtl", read back as two libraries. Every name is kept on its line and one token
// where the format splits on whitespace; the export reads back whole.
TEST(ObjExport, NamesCannotAddLinesAndAFileNameWithSpacesKeepsItsMaterials) {
    TempDir dir;
    Scene scene;
    scene.model.primitive = Primitive::Cube;
    Material paint = materialFromReflectances("paint\nnewmtl evil\vKd 1 0 0", {0.1f, 0.1f, 0.1f}, {0.6f, 0.2f, 0.1f},
                                              {0.5f, 0.5f, 0.5f}, 20.0f);
    scene.materials = {{"paint", paint}, {std::string(kDefaultMaterialId), Material{}}};
    MeshData mesh = makePrimitive(Primitive::Cube);
    ASSERT_EQ(mesh.parts.size(), 1u);
    mesh.parts[0].name = "a\nmtllib /etc/passwd\nv 9 9 9\nf 1 2 3\r";
    scene.assign[mesh.parts[0].name] = "paint";
    writeObj(scene, mesh, dir / "My Model.obj");
    const std::string obj = readText(dir / "My Model.obj");
    EXPECT_EQ(obj.find("/etc/passwd\n"), std::string::npos) << obj.substr(0, 300);
    EXPECT_NE(obj.find("\nmtllib My_Model.mtl\n"), std::string::npos) << obj.substr(0, 300);
    EXPECT_NE(obj.find("\no a_mtllib /etc/passwd_v 9 9 9_f 1 2 3_\n"), std::string::npos) << obj.substr(0, 300);
    ASSERT_TRUE(std::filesystem::exists(dir / "My_Model.mtl"));
    const std::string mtl = readText(dir / "My_Model.mtl");
    EXPECT_EQ(mtl.find("newmtl evil"), std::string::npos) << mtl;
    ModelSource back;
    back.filePath = (dir / "My Model.obj").string();
    const MaterialMap materials = modelMaterials(back);
    const MeshData read = loadModelMesh(back);
    EXPECT_EQ(read.vertices.size(), mesh.vertices.size());
    ASSERT_EQ(read.parts.size(), 1u);
    ASSERT_TRUE(materials.count(read.parts[0].material)) << read.parts[0].material;
    EXPECT_EQ(materials.size(), 1u) << "one material, no injected one";
}

// The Khronos sample assets (../shared/models/gltf): one box in three containers, a textured box
// with its image in a file, a data URI and a GLB's buffer view, the specular test's materials.
TEST(GltfSamples, TheBoxInThreeContainersAndTheTexturedBoxImportAlike) {
    if (!phong::test::haveSharedModels()) GTEST_SKIP() << "../shared/models is not here";
    const auto gltf = phong::test::sharedModels() / "gltf";
    const GltfModel file = loadGltf(gltf / "Box/glTF/Box.gltf");
    for (const char* other : {"Box/glTF-Embedded/Box.gltf", "Box/glTF-Binary/Box.glb"}) {
        const GltfModel model = loadGltf(gltf / other);
        EXPECT_EQ(model.mesh.indices, file.mesh.indices) << other;
        ASSERT_EQ(model.mesh.vertices.size(), file.mesh.vertices.size()) << other;
        for (std::size_t i = 0; i < file.mesh.vertices.size(); ++i)
            EXPECT_EQ(model.mesh.vertices[i].position, file.mesh.vertices[i].position) << other;
    }
    EXPECT_EQ(file.mesh.triangleCount(), 12u);
    ASSERT_EQ(file.materials.size(), 1u);
    EXPECT_EQ(file.materials.begin()->first, "Red");
    // The root node's matrix turns Z-up into Y-up: the box's extent is the same on every axis.
    EXPECT_NEAR(file.mesh.bounds.max.y, 0.5f, 1e-6f);

    const GltfModel textured = loadGltf(gltf / "BoxTextured/glTF/BoxTextured.gltf");
    const std::string filePath = textured.materials.begin()->second.maps[MapSlot::Diffuse]->path;
    const TextureImage png = loadTextureImage(filePath);
    for (const char* other : {"BoxTextured/glTF-Embedded/BoxTextured.gltf", "BoxTextured/glTF-Binary/BoxTextured.glb"}) {
        const GltfModel model = loadGltf(gltf / other);
        const std::string path = model.materials.begin()->second.maps[MapSlot::Diffuse]->path;
        ASSERT_TRUE(gltfImageReference(path)) << path;
        EXPECT_EQ(loadTextureImage(path).rgba, png.rgba) << other;
    }
}

TEST(GltfSamples, TheSpecularTestsMaterialsKeepTheirSpecularColours) {
    if (!phong::test::haveSharedModels()) GTEST_SKIP() << "../shared/models is not here";
    Diagnostics d;
    const GltfModel model = loadGltf(phong::test::sharedModels() / "gltf/SpecularTest/glTF/SpecularTest.gltf", &d);
    EXPECT_EQ(model.mesh.parts.size(), 24u);
    EXPECT_EQ(model.materials.size(), 24u);
    // Each part has its own material (none left at the default).
    for (const MeshPart& part : model.mesh.parts) EXPECT_FALSE(part.material.empty()) << part.name;
}

// The most common real glTF material: factors left at 1 and the metal and roughness painted in a
// metallicRoughnessTexture (B metal, G rough). Read as map_Pm and map_Pr on that image, each
// texel is the Khronos conversion of its own values, and export writes the texture back.
TEST(GltfImport, AMetallicRoughnessTextureIsConvertedPerTexelAndExportedBackAsOne) {
    TempDir dir;
    // 4x4: metal (B) rising to the right, roughness (G) rising down the image (glTF's v).
    const auto metalOf = [](int x) { return 255 * x / 3; };
    const auto roughOf = [](int yFromTop) { return 30 + 70 * yFromTop; };
    {
        std::ofstream out(dir / "mr.ppm", std::ios::binary);
        out << "P6\n4 4\n255\n";
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) out.put('\x11').put(static_cast<char>(roughOf(y))).put(static_cast<char>(metalOf(x)));
    }
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "mr.ppm"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    g.doc["extensionsUsed"] = {"KHR_texture_transform"};
    g.doc["materials"] = Json::array({
        {{"name", "painted metal"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.9, 0.6, 0.2, 1}},
           {"metallicFactor", 0.8},
           {"roughnessFactor", 0.7},
           {"metallicRoughnessTexture",
            {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.25, 0}}, {"scale", {0.5, 1}}}}}}}}}}},
    });
    Json prim = g.primitive(kQuad, {0, 1, 2, 3}, 5, {}, {0, 0, 1, 0, 0, 1, 1, 1});
    prim["material"] = 0;
    g.placeOne(prim);
    g.write(dir / "mr.gltf");

    Diagnostics d;
    const GltfModel model = loadGltf(dir / "mr.gltf", &d);
    EXPECT_EQ(allWarnings(d).find("metallicRoughnessTexture"), std::string::npos) << allWarnings(d);
    const Material& m = model.materials.at(materialIdFromName("painted metal"));
    ASSERT_TRUE(m.maps[MapSlot::Metalness] && m.maps[MapSlot::Roughness]);
    const TextureMap& metal = *m.maps[MapSlot::Metalness];
    const TextureMap& rough = *m.maps[MapSlot::Roughness];
    EXPECT_EQ(metal.path, rough.path);
    EXPECT_EQ(metal.channel, MapChannel::Blue);
    EXPECT_EQ(rough.channel, MapChannel::Green);
    EXPECT_FLOAT_EQ(metal.gain, 0.8f);
    EXPECT_FLOAT_EQ(rough.gain, 0.7f);
    EXPECT_EQ(metal.scale, glm::vec2(0.5f, 1.0f));
    // The material itself is the dielectric base: kd Od the base colour, ks Os glTF's F0 of 0.04.
    expectNear(m.kd * m.Od, {0.9f, 0.6f, 0.2f}, 1e-6f, "base colour");
    expectNear(m.ks * m.Os, glm::vec3(0.04f), 1e-6f, "F0");
    EXPECT_NEAR(m.n, shininessFromRoughness(0.7f), 1e-3f);

    // Per texel, the Khronos conversion of that texel's metal and roughness times the factors.
    TextureLibrary textures;
    for (int x = 0; x < 2; ++x) // the transform shows the image's columns 1 and 2
        for (int yFromTop = 0; yFromTop < 4; ++yFromTop) {
            // The middle of image texel (1 + x, yFromTop) in this program's (u, v), v up.
            const glm::vec2 st((1.5f + static_cast<float>(x)) / 4.0f, 1.0f - (static_cast<float>(yFromTop) + 0.5f) / 4.0f);
            const glm::vec2 uv((st.x - 0.25f) / 0.5f, st.y);
            const Material at = materialAt(m, uv, textures, TextureFilter::Nearest);
            const float metalness = 0.8f * static_cast<float>(metalOf(1 + x)) / 255.0f;
            const float roughness = 0.7f * static_cast<float>(roughOf(yFromTop)) / 255.0f;
            PbrMaterial pbr;
            pbr.baseColor = {0.9f, 0.6f, 0.2f, 1.0f};
            pbr.metallic = metalness;
            pbr.roughness = roughness;
            const Material expected = phongFromPbr(pbr, "expected");
            const std::string where = "texel " + std::to_string(1 + x) + ", " + std::to_string(yFromTop);
            expectNear(at.kd * at.Od, expected.kd * expected.Od, 1e-5f, where + " diffuse");
            expectNear(at.ka * at.Oa, expected.kd * expected.Od, 1e-5f, where + " ambient (glTF's: the diffuse)");
            expectNear(at.ks * at.Os, expected.ks * expected.Os, 1e-5f, where + " specular");
            EXPECT_NEAR(at.n / expected.n, 1.0f, 1e-4f) << where;
        }

    // Export: one metallicRoughnessTexture again, with the factors, and the same maps on import.
    Scene scene = sceneOf(dir / "mr.gltf");
    writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    const Json& pbrJson = written["materials"][0]["pbrMetallicRoughness"];
    ASSERT_TRUE(pbrJson.contains("metallicRoughnessTexture")) << pbrJson.dump();
    EXPECT_FLOAT_EQ(pbrJson["metallicFactor"].get<float>(), 0.8f);
    EXPECT_FLOAT_EQ(pbrJson["roughnessFactor"].get<float>(), 0.7f);
    const Scene again = sceneOf(dir / "again.gltf");
    const std::string id = materialIdFromName("painted metal");
    expectSameMaterial(again.materials.at(id), scene.materials.at(id), id);
    EXPECT_EQ(again.materials.at(id).maps[MapSlot::Metalness]->channel, MapChannel::Blue);
    EXPECT_FLOAT_EQ(again.materials.at(id).maps[MapSlot::Roughness]->gain, 0.7f);
    EXPECT_EQ(loadTextureImage(again.materials.at(id).maps[MapSlot::Metalness]->path).rgba,
              loadTextureImage((dir / "mr.ppm").string()).rgba);
}

// MTL's PBR extension as Blender 4 writes it: map_Pm and map_Pr beside Pm and Pr. The map is the
// value; Pm is not applied a second time (Kd stays the base colour).
TEST(MtlPbr, MapPmAndMapPrAreTheValuesAndKdStaysTheBase) {
    TempDir dir;
    {
        std::ofstream out(dir / "m.ppm", std::ios::binary);
        out << "P6\n1 1\n255\n" << '\x00' << '\x80' << '\xff';
    }
    writeText(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl gold\nf 1/1 2/2 3/3\n");
    writeText(dir / "m.mtl", "newmtl gold\nKd 0.9 0.6 0.2\nPm 1.0\nPr 0.5\nmap_Pm -imfchan b m.ppm\nmap_Pr -imfchan g m.ppm\n");
    ModelSource source;
    source.filePath = (dir / "m.obj").string();
    const MaterialMap materials = modelMaterials(source);
    const Material& gold = materials.at("gold");
    ASSERT_TRUE(gold.maps[MapSlot::Metalness] && gold.maps[MapSlot::Roughness]);
    expectNear(gold.kd * gold.Od, {0.9f, 0.6f, 0.2f}, 1e-6f, "Kd the base, not (1 - Pm) Kd");
    TextureLibrary textures;
    const Material at = materialAt(gold, {0.5f, 0.5f}, textures, TextureFilter::Nearest);
    expectNear(at.kd * at.Od, glm::vec3(0.0f), 1e-6f, "all metal: no diffuse");
    expectNear(at.ks * at.Os, {0.9f, 0.6f, 0.2f}, 1e-5f, "a metal's specular is its base colour");
    EXPECT_NEAR(at.n, shininessFromRoughness(128.0f / 255.0f), 1e-2f);
}

// Blender 4 writes every statement of the PBR extension, 0 where unused: sheen and clearcoat
// that are there are named once as not drawn; zeros are not worth a word.
TEST(MtlPbr, SheenAndClearcoatAreNamedOnceWhereTheyAreThere) {
    TempDir dir;
    writeText(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n");
    writeText(dir / "m.mtl", "newmtl a\nKd 0.8 0.8 0.8\nPr 0.5\nPm 0\nPs 0\nPc 0\nPcr 0.03\naniso 0\nanisor 0\n"
                             "newmtl b\nKd 0.8 0.8 0.8\nPr 0.5\nPs 0.2\nPc 1\nPc 1\nPcr 0.1\n");
    ModelSource source;
    source.filePath = (dir / "m.obj").string();
    Diagnostics d;
    modelMaterials(source, &d);
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    EXPECT_NE(all.find("material \"b\": Ps (sheen), Pc (clearcoat), Pcr (clearcoat roughness) not drawn (no Phong meaning)"),
              std::string::npos) << all;
    EXPECT_EQ(all.find("material \"a\": P"), std::string::npos) << "Pcr 0.03 beside Pc 0 is Blender's default, not a coat: " << all;
}

// COLOR_0 in each kind the specification allows (float RGB, normalised unsigned byte RGBA,
// normalised unsigned short RGBA), a primitive without it (white), one without normals (flat
// vertices of their own), one kind it does not allow (refused by pointer); and export keeps it.
TEST(GltfImport, VertexColoursAreReadInEveryKindAndExportedBack) {
    TempDir dir;
    GltfBuilder g;
    const auto withColours = [&](Json prim, int accessor) {
        prim["attributes"]["COLOR_0"] = accessor;
        return prim;
    };
    const std::vector<std::uint8_t> bytes = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0};
    const std::vector<std::uint16_t> shorts = {65535, 32768, 0, 65535, 0, 65535, 32768, 65535, 0, 0, 0, 65535};
    const int floatColours = g.floats({0.25f, 0.5f, 0.75f, 1, 1, 1, 0, 0, 0}, "VEC3", 3);
    g.doc["accessors"].push_back({{"bufferView", g.view(bytes.data(), bytes.size())}, {"componentType", 5121}, {"normalized", true},
                                  {"count", 3}, {"type", "VEC4"}});
    const int byteColours = static_cast<int>(g.doc["accessors"].size() - 1);
    g.doc["accessors"].push_back({{"bufferView", g.view(shorts.data(), shorts.size() * 2)}, {"componentType", 5123}, {"normalized", true},
                                  {"count", 3}, {"type", "VEC4"}});
    const int shortColours = static_cast<int>(g.doc["accessors"].size() - 1);
    Json plain = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals);
    Json a = withColours(g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals), floatColours);
    Json b = withColours(g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals), byteColours);
    b["material"] = 0; // BLEND: its alpha is read (OPAQUE keeps 1)
    g.doc["materials"] = Json::array({{{"name", "blended"}, {"alphaMode", "BLEND"}}});
    Json c = withColours(g.primitive(kTriangle, {0, 1, 2}), shortColours); // no normals: flat
    g.doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", {plain, a, b, c}}}});
    g.doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    g.write(dir / "colours.gltf");

    const GltfModel model = loadGltf(dir / "colours.gltf");
    const MeshData& mesh = model.mesh;
    ASSERT_EQ(mesh.colours.size(), mesh.vertices.size());
    ASSERT_EQ(mesh.parts.size(), 4u);
    const auto colourOf = [&](std::size_t part, std::size_t corner) { return triangleCornerColour(mesh, part, corner); };
    EXPECT_EQ(colourOf(0, 0), glm::vec4(1.0f)) << "no COLOR_0: white";
    EXPECT_EQ(colourOf(1, 0), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)) << "RGB: alpha 1";
    EXPECT_EQ(colourOf(2, 1), glm::vec4(0.0f, 1.0f, 0.0f, 128.0f / 255.0f));
    EXPECT_NEAR(colourOf(3, 0).g, 32768.0f / 65535.0f, 1e-6f);
    EXPECT_EQ(colourOf(3, 2), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));

    // Export: COLOR_0 again, the same colours on import.
    Scene scene = sceneOf(dir / "colours.gltf");
    writeGltf(scene, mesh, dir / "again.glb");
    const GltfModel again = loadGltf(dir / "again.glb");
    ASSERT_EQ(again.mesh.colours.size(), again.mesh.vertices.size());
    std::vector<glm::vec4> before(mesh.colours), after(again.mesh.colours);
    const auto less = [](glm::vec4 x, glm::vec4 y) { return std::tie(x.r, x.g, x.b, x.a) < std::tie(y.r, y.g, y.b, y.a); };
    std::sort(before.begin(), before.end(), less);
    std::sort(after.begin(), after.end(), less);
    EXPECT_EQ(after, before);

    // Signed bytes are not a colour the specification allows: refused, with where.
    g.doc["accessors"][static_cast<std::size_t>(byteColours)]["componentType"] = 5120;
    g.write(dir / "bad.gltf");
    const std::string error = inputErrorOf([&] { loadGltf(dir / "bad.gltf"); });
    EXPECT_NE(error.find("/meshes/0/primitives/2/attributes/COLOR_0"), std::string::npos) << error;
    EXPECT_NE(error.find("normalised unsigned bytes or shorts"), std::string::npos) << error;
}

// KHR_materials_pbrSpecularGlossiness: the specularGlossinessTexture's RGB is the specular colour
// and its alpha the glossiness, per texel: roughness 1 - glossinessFactor A, so n follows A.
TEST(GltfImport, ASpecularGlossinessTexturesAlphaIsTheGlossinessPerTexel) {
    TempDir dir;
    // 2x1: the left texel glossy (alpha 255), the right rough (alpha 51); both a grey specular.
    const std::uint8_t texels[] = {128, 128, 128, 255, 128, 128, 128, 51};
    writeText(dir / "sg.png", encodePng(2, 1, 4, texels));
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "sg.png"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    g.doc["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
    g.doc["materials"] = Json::array({{{"name", "old"},
                                       {"extensions",
                                        {{"KHR_materials_pbrSpecularGlossiness",
                                          {{"glossinessFactor", 0.8}, {"specularGlossinessTexture", {{"index", 0}}}}}}}}});
    Json prim = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
    prim["material"] = 0;
    g.placeOne(prim);
    g.write(dir / "sg.gltf");
    const GltfModel model = loadGltf(dir / "sg.gltf");
    const Material& m = model.materials.at("old");
    ASSERT_TRUE(m.maps[MapSlot::Specular] && m.maps[MapSlot::Roughness]);
    TextureLibrary textures;
    const Material glossy = materialAt(m, {0.25f, 0.5f}, textures, TextureFilter::Nearest);
    const Material rough = materialAt(m, {0.75f, 0.5f}, textures, TextureFilter::Nearest);
    EXPECT_NEAR(glossy.n / shininessFromRoughness(1.0f - 0.8f), 1.0f, 1e-4f);
    EXPECT_NEAR(rough.n / shininessFromRoughness(1.0f - 0.8f * 51.0f / 255.0f), 1.0f, 1e-4f);
}

// Emission in and out: glTF's emissiveFactor times KHR_materials_emissive_strength is Ke; export
// writes the factor in [0,1] and the rest as the strength; MTL's Ke likewise, both ways.
TEST(GltfRoundTrip, EmissionComesInAsKeAndGoesOutAsTheFormatsSay) {
    TempDir dir;
    GltfBuilder g;
    g.doc["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    g.doc["materials"] = Json::array({{{"name", "lamp"},
                                       {"emissiveFactor", {1.0, 0.5, 0.25}},
                                       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}}});
    Json prim = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals);
    prim["material"] = 0;
    g.placeOne(prim);
    g.write(dir / "lamp.gltf");
    Diagnostics d;
    const GltfModel model = loadGltf(dir / "lamp.gltf", &d);
    EXPECT_EQ(model.materials.at("lamp").Ke, glm::vec3(4.0f, 2.0f, 1.0f));
    EXPECT_EQ(allWarnings(d).find("emissive"), std::string::npos) << allWarnings(d);

    Scene scene = sceneOf(dir / "lamp.gltf");
    writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    EXPECT_EQ(written["materials"][0]["emissiveFactor"], Json::array({1.0, 0.5, 0.25}));
    EXPECT_EQ(written["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"], 4.0);
    EXPECT_EQ(sceneOf(dir / "again.gltf").materials.at("lamp").Ke, glm::vec3(4.0f, 2.0f, 1.0f));

    // MTL: Ke written and read back.
    const MeshData mesh = loadModelMesh(scene.model);
    writeObj(scene, mesh, dir / "lamp.obj");
    EXPECT_NE(test::readText(dir / "lamp.mtl").find("Ke 4 2 1"), std::string::npos) << test::readText(dir / "lamp.mtl");
    ModelSource obj;
    obj.filePath = (dir / "lamp.obj").string();
    EXPECT_EQ(modelMaterials(obj).at("lamp").Ke, glm::vec3(4.0f, 2.0f, 1.0f));
}

// KHR_materials_unlit (required, as an unlit-only file must make it): the base colour alone,
// the material's unlit flag; glTF export writes the extension again, MTL export illum 0 (the
// MTL specification's "constant color" model, read back as unlit), three.js a MeshBasicMaterial.
TEST(GltfRoundTrip, AnUnlitMaterialComesInUnlitAndGoesOutAsEachFormatSaysIt) {
    TempDir dir;
    GltfBuilder g;
    g.doc["extensionsUsed"] = {"KHR_materials_unlit"};
    g.doc["extensionsRequired"] = {"KHR_materials_unlit"};
    g.doc["materials"] = Json::array({{{"name", "sign"},
                                       {"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.6, 0.4, 1.0}}, {"metallicFactor", 1.0}}},
                                       {"extensions", {{"KHR_materials_unlit", Json::object()}}}}});
    Json prim = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals);
    prim["material"] = 0;
    g.placeOne(prim);
    g.write(dir / "sign.gltf");
    Diagnostics d;
    const GltfModel model = loadGltf(dir / "sign.gltf", &d);
    const Material& sign = model.materials.at("sign");
    EXPECT_TRUE(sign.unlit);
    expectNear(sign.kd * sign.Od, {0.2f, 0.6f, 0.4f}, 1e-6f, "the base colour, not (1 - metallic) of it");
    EXPECT_EQ(allWarnings(d).find("unlit"), std::string::npos) << allWarnings(d);

    Scene scene = sceneOf(dir / "sign.gltf");
    const MeshData mesh = loadModelMesh(scene.model);
    writeGltf(scene, mesh, dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    EXPECT_TRUE(written["materials"][0]["extensions"].contains("KHR_materials_unlit")) << written["materials"][0].dump();
    const Scene again = sceneOf(dir / "again.gltf");
    EXPECT_TRUE(again.materials.at("sign").unlit);
    expectNear(again.materials.at("sign").kd * again.materials.at("sign").Od, {0.2f, 0.6f, 0.4f}, 1e-5f, "again");

    writeObj(scene, mesh, dir / "sign.obj");
    EXPECT_NE(test::readText(dir / "sign.mtl").find("illum 0"), std::string::npos) << test::readText(dir / "sign.mtl");
    ModelSource obj;
    obj.filePath = (dir / "sign.obj").string();
    EXPECT_TRUE(modelMaterials(obj).at("sign").unlit);

    const ThreeExport three = materialToThreeJson(sign);
    EXPECT_EQ(three.json["type"], "MeshBasicMaterial");
    EXPECT_FALSE(three.json.contains("specular")) << three.json.dump();
}

// KHR_materials_specular's specularTexture: its alpha scales the specular per texel, map_Ks
// reading alpha as a grey (-imfchan m); export writes it back as specularTexture. Beside a
// specularColorTexture it is named as left out (one map_Ks holds one of them).
TEST(GltfRoundTrip, ASpecularTexturesAlphaIsMapKsReadingAlphaAndGoesOutAgain) {
    TempDir dir;
    {
        std::ofstream out(dir / "spec.ppm", std::ios::binary); // the alpha comes from a PNG; a PPM's is 1
        out << "P6\n1 1\n255\n" << '\x80' << '\x80' << '\x80';
    }
    GltfBuilder g;
    g.doc["extensionsUsed"] = {"KHR_materials_specular"};
    g.doc["images"] = Json::array({{{"uri", "spec.ppm"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    g.doc["materials"] = Json::array(
        {{{"name", "alone"}, {"extensions", {{"KHR_materials_specular", {{"specularTexture", {{"index", 0}}}}}}}},
         {{"name", "both"},
          {"extensions", {{"KHR_materials_specular", {{"specularTexture", {{"index", 0}}}, {"specularColorTexture", {{"index", 0}}}}}}}}});
    Json a = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
    a["material"] = 0;
    Json b = a;
    b["material"] = 1;
    g.doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", {a, b}}}});
    g.doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    g.write(dir / "spec.gltf");
    Diagnostics d;
    const GltfModel model = loadGltf(dir / "spec.gltf", &d);
    const std::optional<TextureMap>& alone = model.materials.at("alone").maps[MapSlot::Specular];
    ASSERT_TRUE(alone);
    EXPECT_EQ(alone->channel, MapChannel::Matte);
    const std::optional<TextureMap>& both = model.materials.at("both").maps[MapSlot::Specular];
    ASSERT_TRUE(both);
    EXPECT_EQ(both->channel, MapChannel::Default) << "the specularColorTexture wins";
    EXPECT_NE(allWarnings(d).find("specularTexture beside a specularColorTexture (1 material)"), std::string::npos) << allWarnings(d);

    Scene scene = sceneOf(dir / "spec.gltf");
    writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    for (const Json& m : written["materials"]) {
        const Json& specular = m["extensions"]["KHR_materials_specular"];
        if (m["name"] == "alone") {
            EXPECT_TRUE(specular.contains("specularTexture")) << m.dump();
            EXPECT_FALSE(specular.contains("specularColorTexture")) << m.dump();
        }
    }
    EXPECT_EQ(sceneOf(dir / "again.gltf").materials.at("alone").maps[MapSlot::Specular]->channel, MapChannel::Matte);
}

// occlusionTexture: R as 1 + strength (R - 1), an occlusion map reading R with -mm (1 - strength)
// strength; the warning no longer names it; export writes it back with its strength.
TEST(GltfRoundTrip, AnOcclusionTextureComesInWithItsStrengthAndGoesOutAgain) {
    TempDir dir;
    {
        std::ofstream out(dir / "ao.ppm", std::ios::binary);
        out << "P6\n1 1\n255\n" << '\x40' << '\x00' << '\x00';
    }
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "ao.ppm"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    g.doc["materials"] = Json::array({{{"name", "crevice"}, {"occlusionTexture", {{"index", 0}, {"strength", 0.75}}}}});
    Json prim = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
    prim["material"] = 0;
    g.placeOne(prim);
    g.write(dir / "ao.gltf");
    Diagnostics d;
    const GltfModel model = loadGltf(dir / "ao.gltf", &d);
    EXPECT_EQ(allWarnings(d).find("occlusion"), std::string::npos) << allWarnings(d);
    const Material& m = model.materials.at("crevice");
    ASSERT_TRUE(m.maps[MapSlot::Occlusion]);
    TextureLibrary textures;
    EXPECT_NEAR(occlusionAt(m, {0.5f, 0.5f}, textures, TextureFilter::Nearest), 1.0f + 0.75f * (64.0f / 255.0f - 1.0f), 1e-5f);
    Scene scene = sceneOf(dir / "ao.gltf");
    writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    ASSERT_TRUE(written["materials"][0].contains("occlusionTexture")) << written["materials"][0].dump();
    EXPECT_FLOAT_EQ(written["materials"][0]["occlusionTexture"]["strength"].get<float>(), 0.75f);
    const Material back = sceneOf(dir / "again.gltf").materials.at("crevice");
    EXPECT_NEAR(occlusionAt(back, {0.5f, 0.5f}, textures, TextureFilter::Nearest), 1.0f + 0.75f * (64.0f / 255.0f - 1.0f), 1e-5f);
}

// TEXCOORD_1: the second set is read per vertex (v turned up, as the first), each textureInfo's
// texCoord (or its KHR_texture_transform's) picks the set its map reads, and glTF export writes
// both back; OBJ, with one set, says what it cannot hold; a session keeps the set as "texcoord".
TEST(GltfRoundTrip, MapsOnTheSecondTextureCoordinatesReadThemAndGoOutAgain) {
    TempDir dir;
    {
        std::ofstream out(dir / "two.ppm", std::ios::binary); // a dark texel, then a bright one
        out << "P6\n2 1\n255\n" << '\x20' << '\x20' << '\x20' << '\xe0' << '\xe0' << '\xe0';
    }
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "two.ppm"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    g.doc["materials"] = Json::array(
        {{{"name", "baked"},
          {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.0}}},
          {"occlusionTexture", {{"index", 0}, {"texCoord", 1}}},
          // The transform's own texCoord overrides the textureInfo's.
          {"emissiveTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}}},
          {"emissiveFactor", {1, 1, 1}},
          {"normalTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 3e9}}}}}}}}});
    const std::vector<float> first = {0, 0, 0.5f, 0, 0, 1, 0.5f, 1}, second = {0.5f, 0.5f, 1, 0.5f, 0.5f, 0, 1, 0};
    Json prim = g.primitive(kQuad, {0, 1, 2, 2, 1, 3}, 4, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, first);
    prim["attributes"]["TEXCOORD_1"] = g.floats(second, "VEC2", 2);
    prim["material"] = 0;
    g.placeOne(prim);
    g.write(dir / "two.gltf");
    Diagnostics d;
    const GltfModel model = loadGltf(dir / "two.gltf", &d);
    ASSERT_EQ(model.mesh.texCoords1.size(), model.mesh.vertices.size());
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(model.mesh.vertices[i].uv, glm::vec2(first[2 * i], 1.0f - first[2 * i + 1])) << i;
        EXPECT_EQ(model.mesh.texCoords1[i], glm::vec2(second[2 * i], 1.0f - second[2 * i + 1])) << i;
        EXPECT_EQ(model.mesh.texCoordSetsOf(static_cast<std::uint32_t>(i)).second, model.mesh.texCoords1[i]);
    }
    const std::string warnings = allWarnings(d);
    EXPECT_EQ(warnings.find("TEXCOORD_1"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("normalTexture on a texCoord that names no set"), std::string::npos) << warnings;
    const Material& m = model.materials.at("baked");
    ASSERT_TRUE(m.maps[MapSlot::Diffuse] && m.maps[MapSlot::Occlusion] && m.maps[MapSlot::Emission]);
    EXPECT_EQ(m.maps[MapSlot::Diffuse]->texCoord, 0);
    EXPECT_EQ(m.maps[MapSlot::Occlusion]->texCoord, 1);
    EXPECT_EQ(m.maps[MapSlot::Emission]->texCoord, 1);
    // The CPU reference reads each map at its own set: the first set on the dark texel, the
    // second on the bright one.
    TextureLibrary textures;
    const TexCoordSets at(glm::vec2(0.25f, 0.5f), glm::vec2(0.75f, 0.5f));
    const float dark = std::pow((32.0f / 255.0f + 0.055f) / 1.055f, 2.4f), bright = std::pow((224.0f / 255.0f + 0.055f) / 1.055f, 2.4f);
    EXPECT_NEAR(occlusionAt(m, at, textures, TextureFilter::Nearest), 224.0f / 255.0f, 1e-5f);
    const Material there = materialAt(m, at, textures, TextureFilter::Nearest);
    EXPECT_NEAR(there.Od.r / m.Od.r, dark, 1e-4f);
    EXPECT_NEAR(there.Ke.r / m.Ke.r, bright, 1e-4f);

    // glTF export: TEXCOORD_1 and each texCoord again, read back the same.
    Scene scene = sceneOf(dir / "two.gltf");
    const MeshData mesh = loadModelMesh(scene.model);
    writeGltf(scene, mesh, dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    EXPECT_TRUE(written["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_1")) << written["meshes"][0].dump();
    EXPECT_EQ(written["materials"][0]["occlusionTexture"].value("texCoord", 0), 1) << written["materials"][0].dump();
    EXPECT_EQ(written["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].value("texCoord", 0), 0);
    const GltfModel back = loadGltf(dir / "again.gltf");
    ASSERT_EQ(back.mesh.texCoords1.size(), back.mesh.vertices.size());
    for (std::size_t i = 0; i < back.mesh.vertices.size(); ++i) {
        // Export writes each part's vertices in first-use order: match them by their first set.
        const auto same = std::find_if(mesh.vertices.begin(), mesh.vertices.end(),
                                       [&](const Vertex& v) { return v.uv == back.mesh.vertices[i].uv; });
        ASSERT_NE(same, mesh.vertices.end());
        EXPECT_EQ(back.mesh.texCoords1[i], mesh.texCoords1[static_cast<std::size_t>(same - mesh.vertices.begin())]);
    }
    EXPECT_EQ(back.materials.at("baked").maps[MapSlot::Occlusion]->texCoord, 1);
    EXPECT_EQ(back.materials.at("baked").maps[MapSlot::Emission]->texCoord, 1);

    // OBJ holds one set: the note names the map, and the MTL reads the first.
    const ObjExport obj = exportObj(scene, mesh, "two.mtl", dir.path());
    std::string notes;
    for (const std::string& n : obj.notes) notes += n + "\n";
    EXPECT_NE(notes.find("occlusion reads the second texture coordinates (TEXCOORD_1)"), std::string::npos) << notes;

    // A session keeps the set; one that names a third is refused by its place.
    const Json session = toJson(*m.maps[MapSlot::Occlusion]);
    EXPECT_EQ(session.value("texcoord", 0), 1) << session.dump();
    const JsonContext context{"s.json", {}, nullptr};
    EXPECT_EQ(textureMapFromJson(session, Place(context, "map")).texCoord, 1);
    EXPECT_EQ(textureMapFromJson(toJson(*m.maps[MapSlot::Diffuse]), Place(context, "map")).texCoord, 0);
    Json third = session;
    third["texcoord"] = 2;
    EXPECT_EQ(inputErrorOf([&] { textureMapFromJson(third, Place(context, "map")); }),
              "s.json: map.texcoord: names the texture coordinate set: 0 or 1, not 2");
}

// The first primitive read brings its own colours and second set (it once lost both: nothing
// before it to give white).
TEST(GltfImport, TheFirstPrimitiveKeepsItsVertexColoursAndSecondTextureCoordinates) {
    TempDir dir;
    GltfBuilder g;
    Json prim = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
    prim["attributes"]["COLOR_0"] = g.floats({1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC3", 3);
    prim["attributes"]["TEXCOORD_1"] = g.floats({0.5f, 0, 1, 0, 0.5f, 1}, "VEC2", 2);
    g.placeOne(prim);
    g.write(dir / "first.gltf");
    const MeshData mesh = loadGltf(dir / "first.gltf").mesh;
    ASSERT_EQ(mesh.colours.size(), 3u);
    EXPECT_EQ(mesh.colours[1], glm::vec4(0, 1, 0, 1));
    ASSERT_EQ(mesh.texCoords1.size(), 3u);
    EXPECT_EQ(mesh.texCoords1[2], glm::vec2(0.5f, 0.0f));
}

// COLOR_0's alpha is part of the opacity under BLEND and MASK only: OPAQUE (and a primitive
// without a material) ignores it, so the mesh keeps 1 there.
TEST(GltfImport, VertexAlphaIsKeptOnlyWhereTheMaterialBlendsOrMasks) {
    TempDir dir;
    GltfBuilder g;
    g.doc["materials"] = Json::array({{{"name", "glass"}, {"alphaMode", "BLEND"}},
                                      {{"name", "fence"}, {"alphaMode", "MASK"}},
                                      {{"name", "wall"}}});
    Json prims = Json::array();
    for (int i = 0; i < 4; ++i) {
        Json p = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals);
        p["attributes"]["COLOR_0"] = g.floats({1, 0, 0, 0.25f, 0, 1, 0, 0.5f, 0, 0, 1, 0.75f}, "VEC4", 4);
        if (i < 3) p["material"] = i;
        prims.push_back(p);
    }
    g.doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", prims}}});
    g.doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    g.write(dir / "alpha.gltf");
    const MeshData mesh = loadGltf(dir / "alpha.gltf").mesh;
    ASSERT_EQ(mesh.parts.size(), 4u);
    ASSERT_EQ(mesh.colours.size(), mesh.vertices.size());
    const auto colourOf = triangleCornerColour;
    const auto alphaOf = [&](std::size_t part, std::size_t corner) { return colourOf(mesh, part, corner).a; };
    for (std::size_t part = 0; part < 4; ++part) {
        const bool counts = part < 2;
        EXPECT_EQ(alphaOf(part, 0), counts ? 0.25f : 1.0f) << mesh.parts[part].material;
        EXPECT_EQ(alphaOf(part, 2), counts ? 0.75f : 1.0f) << mesh.parts[part].material;
    }
    EXPECT_EQ(colourOf(mesh, 2, 1), glm::vec4(0, 1, 0, 1)) << "the colour stays";

    // Exported, a material whose part's alpha is below 1 is BLEND, so other readers keep it too.
    Scene scene = sceneOf(dir / "alpha.gltf");
    scene.materials.at("glass").d = 1.0f;
    writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf")); // kept: the loop reads into it
    for (const Json& m : written["materials"])
        if (m["name"] == "glass" || m["name"] == "fence") EXPECT_TRUE(m.contains("alphaMode")) << m.dump();
        else EXPECT_FALSE(m.contains("alphaMode")) << m.dump();
    const MeshData again = loadGltf(dir / "again.gltf").mesh;
    ASSERT_EQ(again.colours.size(), again.vertices.size());
    float lowest = 1.0f; // the positions come back moved into the unit sphere: the lowest alpha
    for (std::uint32_t i = again.parts[0].firstIndex; i < again.parts[0].firstIndex + again.parts[0].indexCount; ++i)
        lowest = std::min(lowest, again.colours[again.indices[i]].a);
    EXPECT_EQ(lowest, 0.25f);
}

// Issue 38: each image inside a GLB was read by parsing the whole file again (100 images in a
// 200 MB GLB: 2 min 9 s). An image in a plain view of the BIN chunk is read by range alone (the
// whole reader, which refuses this file's unknown required extension, never runs for it); one
// whose view runs past the chunk goes to the whole reader and is refused as before.
TEST(GltfImport, AnImageInAGlbIsReadOutOfItsBinChunkAlone) {
    TempDir dir;
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "not decoded here";
    GltfBuilder g;
    g.placeOne(g.primitive(kTriangle, {0, 1, 2}));
    const int view = g.view(png.data(), png.size());
    g.doc["images"] = Json::array({{{"bufferView", view}, {"mimeType", "image/png"}}});
    g.doc["extensionsRequired"] = {"EXT_from_the_future"};
    g.doc["extensionsUsed"] = {"EXT_from_the_future"};
    g.writeGlb(dir / "one.glb");
    EXPECT_EQ(readGltfEmbeddedImage({dir / "one.glb", 0}), png);
    EXPECT_NE(inputErrorOf([&] { loadGltf(dir / "one.glb"); }).find("EXT_from_the_future"), std::string::npos);

    GltfBuilder past;
    past.placeOne(past.primitive(kTriangle, {0, 1, 2}));
    past.view(png.data(), png.size());
    past.doc["bufferViews"].back()["byteLength"] = 4096; // past the chunk's end
    past.doc["images"] = Json::array({{{"bufferView", past.doc["bufferViews"].size() - 1}, {"mimeType", "image/png"}}});
    past.writeGlb(dir / "past.glb");
    EXPECT_EQ(inputErrorOf([&] { readGltfEmbeddedImage({dir / "past.glb", 0}); }),
              (dir / "past.glb").string() + ": /bufferViews/2: the image's bytes lie past the end of buffer 0");
    g.doc.erase("extensionsRequired");
    g.writeGlb(dir / "known.glb");
    EXPECT_EQ(inputErrorOf([&] { readGltfEmbeddedImage({dir / "known.glb", 5}); }),
              (dir / "known.glb").string() + ": /images/5: the file holds no such image");
}

// alphaMode BLEND (and MASK): the base colour texture's alpha is the opacity per texel, map_d
// reading map_Kd's own alpha, in both workflows; OPAQUE has none. Export writes it back as the
// base colour texture of a BLEND material, and three.js as its map's alpha (not an alphaMap,
// which reads G). Before, the texture's alpha was dropped: a leaf or a decal drew opaque.
TEST(GltfRoundTrip, ABlendedMaterialsBaseColourAlphaIsItsOpacityPerTexel) {
    TempDir dir;
    {
        std::ofstream out(dir / "leaf.ppm", std::ios::binary);
        out << "P6\n1 1\n255\n" << '\x40' << '\x80' << '\x20';
    }
    GltfBuilder g;
    g.doc["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
    g.doc["images"] = Json::array({{{"uri", "leaf.ppm"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    const Json base{{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {1, 1, 1, 0.8}}};
    g.doc["materials"] = Json::array(
        {{{"name", "leaf"}, {"alphaMode", "BLEND"}, {"pbrMetallicRoughness", base}},
         {{"name", "fence"}, {"alphaMode", "MASK"}, {"pbrMetallicRoughness", base}},
         {{"name", "wall"}, {"pbrMetallicRoughness", base}},
         {{"name", "old"},
          {"alphaMode", "BLEND"},
          {"extensions", {{"KHR_materials_pbrSpecularGlossiness", {{"diffuseTexture", {{"index", 0}}}}}}}}});
    Json prims = Json::array();
    for (int i = 0; i < 4; ++i) {
        Json p = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
        p["material"] = i;
        prims.push_back(p);
    }
    g.doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", prims}}});
    g.doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    g.write(dir / "leaf.gltf");
    const GltfModel model = loadGltf(dir / "leaf.gltf");
    for (const char* id : {"leaf", "fence", "old"}) {
        const Material& m = model.materials.at(id);
        ASSERT_TRUE(m.maps[MapSlot::Dissolve]) << id;
        EXPECT_EQ(m.maps[MapSlot::Dissolve]->channel, MapChannel::Matte) << id;
        EXPECT_EQ(m.maps[MapSlot::Dissolve]->path, m.maps[MapSlot::Diffuse]->path) << id;
        EXPECT_TRUE(opacityIsDiffuseAlpha(m)) << id;
    }
    EXPECT_FLOAT_EQ(model.materials.at("leaf").d, 0.8f);
    EXPECT_FALSE(model.materials.at("wall").maps[MapSlot::Dissolve]) << "OPAQUE ignores alpha";
    EXPECT_EQ(model.materials.at("wall").d, 1.0f);

    Scene scene = sceneOf(dir / "leaf.gltf");
    scene.materials.at("leaf").d = 1.0f; // the texture's alpha alone still makes it BLEND
    const std::vector<std::string> notes = writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    for (const std::string& note : notes) EXPECT_EQ(note.find("map_d"), std::string::npos) << note;
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    for (const Json& m : written["materials"]) {
        if (m["name"] == "leaf") {
            EXPECT_EQ(m["alphaMode"], "BLEND") << m.dump();
        }
    }
    const Scene again = sceneOf(dir / "again.gltf");
    EXPECT_TRUE(opacityIsDiffuseAlpha(again.materials.at("leaf")));
    EXPECT_FALSE(again.materials.at("wall").maps[MapSlot::Dissolve]);

    const ThreeExport three = materialToThreeJson(model.materials.at("leaf"));
    EXPECT_EQ(three.json["transparent"], true);
    EXPECT_FALSE(three.json.contains("alphaMap")) << three.json.dump();
}

// alphaMode MASK: opaque where the alpha reaches alphaCutoff (0.5 unless given), not drawn
// elsewhere: the material's alphaCutoff, beside the same d and map_d as BLEND. A cutoff of 0
// keeps every pixel: an opaque material. Export writes MASK and the cutoff again; three.js its
// alphaTest, opaque; MTL, which has no cutoff, says so. Before, MASK was drawn blended.
TEST(GltfRoundTrip, AMaskedMaterialKeepsItsAlphaCutoff) {
    TempDir dir;
    {
        std::ofstream out(dir / "fence.ppm", std::ios::binary);
        out << "P6\n1 1\n255\n" << '\x40' << '\x80' << '\x20';
    }
    GltfBuilder g;
    g.doc["images"] = Json::array({{{"uri", "fence.ppm"}}});
    g.doc["textures"] = Json::array({{{"source", 0}}});
    const Json base{{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {1, 1, 1, 0.8}}};
    g.doc["materials"] = Json::array({{{"name", "fence"}, {"alphaMode", "MASK"}, {"alphaCutoff", 0.3}, {"pbrMetallicRoughness", base}},
                                      {{"name", "plain"}, {"alphaMode", "MASK"}, {"pbrMetallicRoughness", base}},
                                      {{"name", "all"}, {"alphaMode", "MASK"}, {"alphaCutoff", 0}, {"pbrMetallicRoughness", base}}});
    Json prims = Json::array();
    for (int i = 0; i < 3; ++i) {
        Json p = g.primitive(kTriangle, {0, 1, 2}, 4, kTriangleNormals, {0, 0, 1, 0, 0, 1});
        p["material"] = i;
        prims.push_back(p);
    }
    g.doc["meshes"] = Json::array({{{"name", "m"}, {"primitives", prims}}});
    g.doc["nodes"] = Json::array({{{"name", "n"}, {"mesh", 0}}});
    g.write(dir / "fence.gltf");
    Diagnostics d;
    const GltfModel model = loadGltf(dir / "fence.gltf", &d);
    EXPECT_EQ(allWarnings(d).find("MASK"), std::string::npos) << allWarnings(d);
    const Material& fence = model.materials.at("fence");
    EXPECT_FLOAT_EQ(fence.alphaCutoff, 0.3f);
    EXPECT_FLOAT_EQ(fence.d, 0.8f);
    EXPECT_TRUE(opacityIsDiffuseAlpha(fence));
    EXPECT_FLOAT_EQ(model.materials.at("plain").alphaCutoff, 0.5f) << "the specification's default";
    const Material& all = model.materials.at("all");
    EXPECT_EQ(all.alphaCutoff, 0.0f);
    EXPECT_EQ(all.d, 1.0f) << "a cutoff of 0 keeps every pixel, opaque";
    EXPECT_FALSE(all.maps[MapSlot::Dissolve]);

    const Scene scene = sceneOf(dir / "fence.gltf");
    writeGltf(scene, loadModelMesh(scene.model), dir / "again.gltf");
    const Json written = Json::parse(test::readText(dir / "again.gltf"));
    for (const Json& m : written["materials"]) {
        if (m["name"] == "fence") {
            EXPECT_EQ(m["alphaMode"], "MASK") << m.dump();
            EXPECT_NEAR(m["alphaCutoff"].get<double>(), 0.3, 1e-6) << m.dump();
        } else if (m["name"] == "all") {
            EXPECT_FALSE(m.contains("alphaMode")) << m.dump();
        }
    }
    const Scene again = sceneOf(dir / "again.gltf");
    // Import, export, import: the same material, its image now inside the exported file.
    const auto withoutImagePaths = [](Material m) {
        for (std::optional<TextureMap>& map : m.maps.slots)
            if (map) map->path.clear();
        return m;
    };
    EXPECT_EQ(withoutImagePaths(again.materials.at("fence")), withoutImagePaths(scene.materials.at("fence")));
    EXPECT_FLOAT_EQ(again.materials.at("plain").alphaCutoff, 0.5f);

    const ThreeExport three = materialToThreeJson(fence);
    EXPECT_EQ(three.json["transparent"], false) << three.json.dump();
    EXPECT_FLOAT_EQ(three.json["alphaTest"].get<float>(), 0.3f);
    EXPECT_NE(materialToMtl(fence).find("# alpha cutoff 0.3"), std::string::npos) << materialToMtl(fence);
}
