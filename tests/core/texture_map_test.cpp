// Texture maps in the core: MTL map statements and their options, where their files are found,
// what exporters really write, texture coordinates from OBJ files and primitives, and the CPU
// sampling the reference uses. Images are made at test time (binary PPM, PGM and TGA, which the
// same decoder reads as PNG and JPEG).
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/command.h"
#include "phong/core/environment.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/normal_maps.h"
#include "phong/core/preset.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"
#include "phong/core/texture_image.h"

#include "phong/core/gltf_materials.h"

#include <gtest/gtest.h>

#include <fstream>
#include <zlib.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

std::string allWarnings(const Diagnostics& d) {
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    return all;
}

// A binary PPM (P6) of w x h texels from f(x, y) -> RGB, the first row at the top, as files are.
template <typename F>
void writePpm(const std::filesystem::path& path, int w, int h, F f) {
    std::ofstream out(path, std::ios::binary);
    out << "P6\n" << w << " " << h << "\n255\n";
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::u8vec3 c = f(x, y);
            out.put(static_cast<char>(c.r)).put(static_cast<char>(c.g)).put(static_cast<char>(c.b));
        }
}

Material onlyMaterial(const std::string& mtl, const std::filesystem::path& file, Diagnostics* d = nullptr) {
    writeText(file, mtl);
    const std::vector<Material> materials = loadMtl(file, d);
    EXPECT_EQ(materials.size(), 1u);
    return materials.empty() ? Material{} : materials.front();
}

} // namespace

TEST(TextureMaps, EveryMapStatementIsReadWithItsOptions) {
    TempDir dir;
    writeText(dir / "d.png", "");
    Diagnostics d;
    const Material m = onlyMaterial("newmtl m\n"
                                    "map_Ka -s 2 3 1 -o 0.25 0.5 0 d.png\n"
                                    "map_Kd -clamp on -mm 0.1 0.8 d.png\n"
                                    "map_Ks -imfchan g d.png\n"
                                    "map_Ns -blendu off -blendv off -boost 2 -cc on -texres 512 -t 0.1 0.1 d.png\n"
                                    "map_d -imfchan m d.png\n"
                                    "map_Bump -bm 0.2 d.png\n"
                                    "norm d.png\n"
                                    "map_Pm -imfchan b d.png\n"
                                    "map_Pr -imfchan g -mm 0 0.5 d.png\n"
                                    "map_Ke d.png\n"
                                    "occlusion -imfchan r d.png\n",
                                    dir / "m.mtl", &d);
    ASSERT_TRUE(m.maps[MapSlot::Ambient]);
    EXPECT_EQ(m.maps[MapSlot::Ambient]->scale, glm::vec2(2.0f, 3.0f));
    EXPECT_EQ(m.maps[MapSlot::Ambient]->offset, glm::vec2(0.25f, 0.5f));
    EXPECT_TRUE(m.maps[MapSlot::Diffuse]->clamp);
    EXPECT_FLOAT_EQ(m.maps[MapSlot::Diffuse]->base, 0.1f);
    EXPECT_FLOAT_EQ(m.maps[MapSlot::Diffuse]->gain, 0.8f);
    EXPECT_EQ(m.maps[MapSlot::Specular]->channel, MapChannel::Green);
    EXPECT_EQ(m.maps[MapSlot::Dissolve]->channel, MapChannel::Matte);
    EXPECT_FLOAT_EQ(m.maps[MapSlot::Bump]->bumpMultiplier, 0.2f);
    ASSERT_TRUE(m.maps[MapSlot::Normal]);
    ASSERT_TRUE(m.maps[MapSlot::Metalness] && m.maps[MapSlot::Roughness]);
    EXPECT_EQ(m.maps[MapSlot::Metalness]->channel, MapChannel::Blue);
    EXPECT_EQ(m.maps[MapSlot::Roughness]->channel, MapChannel::Green);
    EXPECT_FLOAT_EQ(m.maps[MapSlot::Roughness]->gain, 0.5f);
    for (const MapSlotInfo& info : kMapSlots) {
        ASSERT_TRUE(m.maps[info.slot]) << info.key;
        EXPECT_EQ(m.maps[info.slot]->path, (dir / "d.png").string()) << info.key << ": no option leaks into the name";
    }
    // The options that are parsed but not drawn are named once, in one warning.
    EXPECT_NE(allWarnings(d).find("-blendu, -blendv, -boost, -cc, -texres, -t parsed but not drawn"), std::string::npos)
        << allWarnings(d);
}

TEST(TextureMaps, AMapsLabelIsItsFileAndAGlbsImageKeepsItsFragment) {
    EXPECT_EQ(mapFileLabel("/models/brick wall.png"), "brick wall.png");
    EXPECT_EQ(mapFileLabel("brick.png"), "brick.png");
    EXPECT_EQ(mapFileLabel("/models/cow.glb#/images/0"), "cow.glb#/images/0");
    EXPECT_EQ(mapFileLabel("cow.glb#/images/12"), "cow.glb#/images/12");
    EXPECT_EQ(mapFileLabel("/a/b/"), "");
}

TEST(TextureMaps, AFileNameKeepsItsSpacesAndABadStatementIsAWarning) {
    TempDir dir;
    writeText(dir / "old wall 2.png", "");
    Diagnostics d;
    const Material m = onlyMaterial("newmtl m\nmap_Kd -s 1 1   old wall 2.png  \nmap_Ks -o\nmap_Ns -imfchan q x.png\n", dir / "m.mtl", &d);
    ASSERT_TRUE(m.maps[MapSlot::Diffuse]);
    EXPECT_EQ(m.maps[MapSlot::Diffuse]->path, (dir / "old wall 2.png").string());
    EXPECT_FALSE(m.maps[MapSlot::Specular]);
    EXPECT_FALSE(m.maps[MapSlot::Shininess]);
    const std::string w = allWarnings(d);
    EXPECT_NE(w.find("line 3: map_Ks: -o needs numbers; ignored"), std::string::npos) << w;
    EXPECT_NE(w.find("line 4: map_Ns: -imfchan needs one of r, g, b, m, l, z; ignored"), std::string::npos) << w;
}

TEST(TextureMaps, FilesAreFoundWhereExportersPutThemWithAWarningSayingHow) {
    TempDir dir;
    std::filesystem::create_directories(dir / "textures");
    writeText(dir / "textures" / "wall.png", "");
    writeText(dir / "Brick.PNG", "");
    writeText(dir / "floor.png", "");
    Diagnostics d;
    const Material m = onlyMaterial("newmtl m\n"
                                    "map_Ka textures\\wall.png\n"
                                    "map_Kd E:\\art\\floor.png\n"
                                    "map_Ks brick.png\n"
                                    "map_Ns missing.png\n",
                                    dir / "m.mtl", &d);
    EXPECT_EQ(std::filesystem::path(m.maps[MapSlot::Ambient]->path), dir / "textures" / "wall.png");
    EXPECT_EQ(std::filesystem::path(m.maps[MapSlot::Diffuse]->path), dir / "floor.png");
    EXPECT_EQ(std::filesystem::path(m.maps[MapSlot::Specular]->path), dir / "Brick.PNG");
    ASSERT_TRUE(m.maps[MapSlot::Shininess]) << "a missing file keeps its map (the editor shows it missing)";
    const std::string w = allWarnings(d);
    EXPECT_NE(w.find("Windows separators"), std::string::npos) << w;
    EXPECT_NE(w.find("an absolute Windows path"), std::string::npos) << w;
    EXPECT_NE(w.find("another case"), std::string::npos) << w;
    EXPECT_NE(w.find("m.mtl:4: material \"m\": map_Ks \"brick.png\" found as"), std::string::npos)
        << "the warning names the file, line and material: " << w;
    EXPECT_EQ(w.find("missing.png"), std::string::npos) << "a missing file is the renderer's to report, once: " << w;
}

TEST(TextureMaps, AMapWithoutItsColourLineMeansWhiteAsBlenderWritesIt) {
    TempDir dir;
    const Material blender = onlyMaterial("newmtl m\nNs 50\nmap_Kd c.png\nmap_Ks s.png\n", dir / "a.mtl");
    EXPECT_EQ(blender.Od, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(blender.kd, 1.0f);
    EXPECT_EQ(blender.Os, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(blender.ks, 1.0f);
    const Material given = onlyMaterial("newmtl m\nmap_Kd c.png\nKd 0.5 0.25 0.5\n", dir / "b.mtl");
    EXPECT_FLOAT_EQ(given.kd, 0.5f) << "a Kd line, even after the map, is kept";
    const Material none = onlyMaterial("newmtl m\n", dir / "c.mtl");
    EXPECT_FLOAT_EQ(none.kd, 0.0f) << "without a map, a missing Kd is 0 as before";
}

// Issue 37: the ambient term of a textured material sees its texture (a map_Kd without a map_Ka
// is the ambient's map too; its own map_Ka wins), and the PBR extension Blender 4 writes (Pr, Pm,
// Ni beside Kd) is read by glTF's conversion, replacing Ka, Ks and Ns.
TEST(TextureMaps, AmbientTakesTheDiffuseMapAndPrPmAreConvertedAsGltfIs) {
    TempDir dir;
    const Material blender = onlyMaterial("newmtl m\nKa 1 1 1\nKd 0.8 0.8 0.8\nmap_Kd c.png\n", dir / "a.mtl");
    ASSERT_TRUE(blender.maps[MapSlot::Ambient]);
    EXPECT_EQ(blender.maps[MapSlot::Ambient]->path, blender.maps[MapSlot::Diffuse]->path);
    const Material own = onlyMaterial("newmtl m\nmap_Ka a.png\nmap_Kd c.png\n", dir / "b.mtl");
    EXPECT_NE(own.maps[MapSlot::Ambient]->path, own.maps[MapSlot::Diffuse]->path) << "its own map_Ka is kept";
    EXPECT_FALSE(onlyMaterial("newmtl m\nKd 1 0 0\n", dir / "c.mtl").maps[MapSlot::Ambient]);

    const Material pbr = onlyMaterial("newmtl m\nNs 250\nKa 1 1 1\nKd 0.8 0.2 0.1\nKs 0.5 0.5 0.5\nNi 1.45\nPr 0.4\nPm 0.25\nd 1\n", dir / "d.mtl");
    PbrMaterial in;
    in.baseColor = {0.8f, 0.2f, 0.1f, 1.0f};
    in.metallic = 0.25f;
    in.roughness = 0.4f;
    in.ior = 1.45f;
    const Material expected = phongFromPbr(in, "m");
    for (const auto& [got, want, name] : {std::tuple{pbr.Oa, expected.Oa, "Oa"}, std::tuple{pbr.Od, expected.Od, "Od"},
                                         std::tuple{pbr.Os, expected.Os, "Os"}})
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-6f) << name;
    EXPECT_NEAR(pbr.ka, expected.ka, 1e-6f);
    EXPECT_NEAR(pbr.kd, expected.kd, 1e-6f);
    EXPECT_NEAR(pbr.ks, expected.ks, 1e-6f);
    EXPECT_NEAR(pbr.n, shininessFromRoughness(0.4f), 1e-3f) << "n from Pr, not Ns 250";
    // A dielectric (Pm 0) keeps its Kd as the diffuse colour and gets F0 0.04 at IOR 1.5.
    const Material plastic = onlyMaterial("newmtl m\nKd 0.5 0.5 0.5\nPr 0.5\nPm 0\n", dir / "e.mtl");
    EXPECT_NEAR(plastic.kd * plastic.Od.r, 0.5f, 1e-6f);
    EXPECT_NEAR(plastic.ks * plastic.Os.r, 0.04f, 1e-4f);
}

// Issue 37: an exported PNG carries no colour profile (the Khronos validator warns on the cow's
// texture, which has iCCP and cHRM): those chunks and gAMA are dropped, the pixels and the
// other chunks kept.
TEST(TextureMaps, AWebPngLeavesItsColourSpaceChunksOut) {
    TempDir dir;
    const std::uint8_t texels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    const std::string plain = encodePng(2, 2, 3, texels);
    ASSERT_FALSE(plain.empty());
    const auto chunk = [](const std::string& type, const std::string& data) {
        std::string c;
        for (int shift : {24, 16, 8, 0}) c.push_back(static_cast<char>((data.size() >> shift) & 0xff));
        return c + type + data + std::string("\x12\x34\x56\x78", 4); // the CRC is not checked by readers of these
    };
    // After IHDR (8 + 25 bytes): a profile, chromaticities, a gamma and a text chunk that stays.
    const std::string tagged = plain.substr(0, 33) + chunk("iCCP", std::string("p\0\0x", 4)) + chunk("cHRM", std::string(32, '\1')) +
                               chunk("gAMA", std::string("\0\0\xb1\x8f", 4)) + chunk("tEXt", std::string("Comment\0kept", 12)) + plain.substr(33);
    writeText(dir / "tagged.png", tagged);
    const WebImage web = webImage((dir / "tagged.png").string());
    EXPECT_FALSE(web.converted);
    for (const char* type : {"iCCP", "cHRM", "gAMA"}) EXPECT_EQ(web.bytes.find(type), std::string::npos) << type;
    EXPECT_NE(web.bytes.find("tEXtComment"), std::string::npos) << "other chunks stay";
    EXPECT_EQ(web.bytes.size(), plain.size() + 12 + 12) << "exactly the three chunks left out";
    const TextureImage before = decodeTextureImage(tagged, "tagged.png"), after = decodeTextureImage(web.bytes, "web.png");
    EXPECT_EQ(before.rgba, after.rgba);
    // A truncated file is passed on as it is.
    EXPECT_EQ(withoutColourSpaceChunks(tagged.substr(0, 40)), tagged.substr(0, 40));
}

// Issue 37: Blender on Windows writes "mtllib materials\\box.mtl" (its separator, doubled): the
// library is found as a map's image is, with a warning saying how.
TEST(TextureMaps, AnMtllibWithWindowsSeparatorsIsFound) {
    TempDir dir;
    std::filesystem::create_directories(dir / "materials");
    writeText(dir / "materials" / "box.mtl", "newmtl red\nKd 1 0 0\n");
    writeText(dir / "box.obj", "mtllib materials\\\\box.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    ModelSource model;
    model.filePath = (dir / "box.obj").string();
    Diagnostics d;
    const MaterialMap materials = modelMaterials(model, &d);
    ASSERT_TRUE(materials.count("red")) << allWarnings(d);
    EXPECT_EQ(materials.at("red").Od, glm::vec3(1, 0, 0));
    EXPECT_NE(allWarnings(d).find("Windows separators"), std::string::npos) << allWarnings(d);
    EXPECT_EQ(allWarnings(d).find("names no material"), std::string::npos) << allWarnings(d);
}

TEST(TextureMaps, DZeroOnAnOpaqueMaterialIsReadAsOneWithAWarning) {
    TempDir dir;
    Diagnostics d;
    onlyMaterial("newmtl m\nKd 1 0 0\nd 0\n", dir / "a.mtl", &d);
    EXPECT_NE(allWarnings(d).find("d 0 (fully transparent) on an otherwise opaque material read as d 1"), std::string::npos)
        << allWarnings(d);
    Diagnostics tr;
    onlyMaterial("newmtl m\nKd 1 0 0\nTr 1\n", dir / "b.mtl", &tr);
    EXPECT_NE(allWarnings(tr).find("read as d 1"), std::string::npos) << "Tr is 1 - d: " << allWarnings(tr);
}

TEST(TextureMaps, ExportAndImportAgainGiveTheSameMapsRelativeToTheFile) {
    TempDir dir;
    std::filesystem::create_directories(dir / "tex");
    writeText(dir / "tex" / "a b.png", "");
    writeText(dir / "n.png", "");
    const Material m = onlyMaterial("newmtl m\nKd 0.5 0.5 0.5\n"
                                    "map_Kd -o 0.125 0.25 -s 2 4 -clamp on tex/a b.png\n"
                                    "map_Ns -imfchan r -mm 0.5 0.25 n.png\n"
                                    "bump -bm 0.3 n.png\n",
                                    dir / "in.mtl");
    // Saved into another folder: the paths are written relative to it, and lead to the same files.
    std::filesystem::create_directories(dir / "out");
    saveMtl(dir / "out" / "copy.mtl", m);
    const std::string text = phong::test::readText(dir / "out" / "copy.mtl");
    EXPECT_NE(text.find("map_Kd -o 0.125 0.25 -s 2 4 -clamp on ../tex/a b.png"), std::string::npos) << text;
    EXPECT_NE(text.find("bump -bm 0.30"), std::string::npos) << text;
    const std::vector<Material> back = loadMtl(dir / "out" / "copy.mtl");
    ASSERT_EQ(back.size(), 1u);
    for (const MapSlotInfo& info : kMapSlots) {
        ASSERT_EQ(static_cast<bool>(back[0].maps[info.slot]), static_cast<bool>(m.maps[info.slot])) << info.key;
        if (!m.maps[info.slot]) continue;
        EXPECT_EQ(*back[0].maps[info.slot], *m.maps[info.slot]) << info.key << ": " << back[0].maps[info.slot]->path;
    }
}

TEST(TextureMaps, ObjTextureCoordinatesKeepASeamAsTwoVertices) {
    // Two triangles sharing an edge whose corners have the same position and normal but
    // different texture coordinates: a UV seam.
    const ObjModel seam = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5 0.25\n"
                                   "f 1/1/1 2/2/1 3/3/1\nf 1/4/1 3/5/1 4/4/1\n",
                                   "seam.obj");
    EXPECT_TRUE(seam.mesh.hasTexCoords);
    EXPECT_EQ(seam.texcoordCount, 5u);
    EXPECT_EQ(seam.mesh.vertices.size(), 6u) << "corners 1 and 3 each twice: one per texture coordinate";
    bool found = false;
    for (const Vertex& v : seam.mesh.vertices) found = found || (v.position == glm::vec3(1, 1, 0) && v.uv == glm::vec2(0.5f, 0.5f));
    EXPECT_TRUE(found) << "vt u v w: u and v kept";
    const ObjModel shared = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                     "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n",
                                     "shared.obj");
    EXPECT_EQ(shared.mesh.vertices.size(), 4u) << "corners that agree share a vertex";
    const ObjModel none = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "none.obj");
    EXPECT_FALSE(none.mesh.hasTexCoords);
    Diagnostics d;
    const ObjModel dangling = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0.5 0.5\nf 1/1 2/9 3/1\n", "dangling.obj", &d);
    EXPECT_EQ(dangling.mesh.vertices.size(), 3u);
    EXPECT_FALSE(d.warnings.empty()) << "a dangling vt index is a warning";
}

TEST(TextureMaps, EveryPrimitiveHasTextureCoordinates) {
    for (const Primitive p : {Primitive::Sphere, Primitive::Cube, Primitive::Plane, Primitive::Torus}) {
        const MeshData mesh = makePrimitive(p);
        EXPECT_TRUE(mesh.hasTexCoords) << toString(p);
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (const Vertex& v : mesh.vertices) {
            lo = glm::min(lo, v.uv);
            hi = glm::max(hi, v.uv);
        }
        EXPECT_EQ(lo, glm::vec2(0.0f)) << toString(p);
        EXPECT_EQ(hi, glm::vec2(1.0f)) << toString(p);
    }
    // The cube: each face one whole square.
    const MeshData cube = makePrimitive(Primitive::Cube);
    for (std::size_t face = 0; face < 6; ++face) {
        glm::vec2 sum(0.0f);
        for (std::size_t k = 0; k < 4; ++k) sum += cube.vertices[face * 4 + k].uv;
        EXPECT_EQ(sum, glm::vec2(2.0f)) << "face " << face;
    }
}

TEST(TextureMaps, ImagesDecodeBottomRowFirstAndBadOnesAreClearErrors) {
    TempDir dir;
    writePpm(dir / "two.ppm", 1, 2, [](int, int y) { return y == 0 ? glm::u8vec3(255, 0, 0) : glm::u8vec3(0, 0, 255); });
    const TextureImage image = loadTextureImage(dir / "two.ppm");
    EXPECT_EQ(image.width, 1);
    EXPECT_EQ(image.height, 2);
    EXPECT_EQ(image.channels, 3);
    EXPECT_EQ(image.rgba[2], 255) << "row 0 is the file's last row (v = 0 at the bottom)";
    EXPECT_EQ(image.rgba[4], 255);
    writeText(dir / "broken.png", "\x89PNG not really");
    try {
        loadTextureImage(dir / "broken.png");
        ADD_FAILURE() << "a broken image was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.png: not a readable image"), std::string::npos) << e.what();
    }
    // A header claiming 20000 texels a side is refused before anything is allocated for it.
    writeText(dir / "huge.ppm", "P6\n20000 2\n255\n");
    try {
        loadTextureImage(dir / "huge.ppm");
        ADD_FAILURE() << "a 20000-texel image was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("more than 16384 a side"), std::string::npos) << e.what();
    }
    // So is a PNG's: stb_image gives up on those past its own limit with "unknown image type",
    // and the message says what the header says instead. (The header alone: no pixel data.)
    const auto refusedPng = [&](const char* name, std::string_view header, const std::string& expected) {
        writeText(dir / name, std::string(header));
        const std::string message = phong::test::inputErrorOf([&] { loadTextureImage(dir / name); });
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        return message;
    };
    static constexpr std::string_view kHugePngHeader("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\xea\x60\x00\x00\xea\x60\x08\x02\x00\x00\x00", 29);
    refusedPng("huge.png", kHugePngHeader, "huge.png: 60000x60000 texels: more than 16384 a side");
    // A header that declares more than any encoding could hold in the file's bytes (here 8000 x
    // 8000 in 29 bytes) is refused before anything is decoded; 4096 x 4096 is left to the decoder.
    static constexpr std::string_view kLyingPngHeader("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x1f\x40\x00\x00\x1f\x40\x08\x02\x00\x00\x00", 29);
    refusedPng("lying.png", kLyingPngHeader, "lying.png: not a readable image: its header declares 8000x8000 texels, more than 1024 per byte of its 29 bytes");
    static constexpr std::string_view kLargePngHeader("\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x10\x00\x00\x00\x10\x00\x08\x02\x00\x00\x00", 29);
    EXPECT_EQ(refusedPng("large.png", kLargePngHeader, "large.png: not a readable image").find("per byte"), std::string::npos);
    TextureLibrary library;
    EXPECT_EQ(library.get((dir / "broken.png").string()), nullptr);
    EXPECT_NE(library.problem((dir / "broken.png").string()).find("not a readable image"), std::string::npos);
}

// Issue 38: stb_image 2.27 read a 16-bit PPM/PGM with its 8-bit routine as 16-bit (a heap
// over-read), and took a PPM or an uncompressed TGA whose texels are missing, making uninitialised
// memory the texture. PNM is read by our own reader (8 and 16 bits); every PNM and uncompressed TGA
// must hold the bytes its header declares.
// Issue 38: every decoded image stayed in memory, the ones the GPU's cap refused too (100
// materials naming a 4096x4096 PNG each: 7.4 GB while the warnings said the cap held). The
// library's images are held to their own cap, each refused from its header before it is decoded
// once it would pass it, and remembered as a problem (never retried each frame).
TEST(TextureMaps, TheDecodedImagesAreHeldToTheirCapAndOnePastItIsRefusedBeforeDecoding) {
    TempDir dir;
    const std::vector<std::uint8_t> texels(64 * 64 * 3, 200);
    const std::string png = encodePng(64, 64, 3, texels.data()); // 16 KiB decoded
    for (const char* name : {"a.png", "b.png", "c.png"}) writeText(dir / name, png);
    writeText(dir / "small.png", encodePng(8, 8, 3, texels.data()));
    writeText(dir / "tiny.ppm", "P6\n2 2\n255\n" + std::string(12, '\x40'));
    TextureLibrary library(40 * 1024);
    ASSERT_TRUE(library.get((dir / "a.png").string()));
    ASSERT_TRUE(library.get((dir / "b.png").string()));
    EXPECT_EQ(library.decodedBytes(), 2u * 64 * 64 * 4);
    EXPECT_FALSE(library.get((dir / "c.png").string()));
    EXPECT_EQ(library.problem((dir / "c.png").string()),
              (dir / "c.png").string() + ": 64x64 texels (16 KiB decoded): more than the 8 KiB of memory left to the texture images: not read");
    EXPECT_TRUE(library.get((dir / "small.png").string())) << "an image that fits still does";
    EXPECT_TRUE(library.get((dir / "tiny.ppm").string())) << "our own PNM reader's images are counted too";
    EXPECT_EQ(library.decodedBytes(), 2u * 64 * 64 * 4 + 8 * 8 * 4 + 2 * 2 * 4);
    library.reload();
    EXPECT_EQ(library.decodedBytes(), 0u);
    EXPECT_TRUE(library.get((dir / "c.png").string())) << "a reload starts the count again";
    // The PNM reader's images go through the same check.
    TextureLibrary none(8);
    EXPECT_FALSE(none.get((dir / "tiny.ppm").string()));
    EXPECT_NE(none.problem((dir / "tiny.ppm").string()).find("2x2 texels (0 KiB decoded): more than the 0 KiB"), std::string::npos)
        << none.problem((dir / "tiny.ppm").string());
}

TEST(TextureMaps, SixteenBitAndTruncatedPnmAndTgaFilesAreReadExactlyOrRefused) {
    TempDir dir;
    // A 2 x 1 16-bit PPM (maxval 65535), big-endian as the format says: red 65535, green 32896 (128.5 of 255).
    std::string ppm16 = "P6\n2 1\n65535\n";
    for (const int v : {65535, 0, 0, 0, 32896, 65535}) ppm16 += {static_cast<char>(v >> 8), static_cast<char>(v & 0xff)};
    writeText(dir / "deep.ppm", ppm16);
    const TextureImage deep = loadTextureImage(dir / "deep.ppm");
    ASSERT_EQ(deep.width, 2);
    ASSERT_EQ(deep.height, 1);
    EXPECT_EQ(deep.channels, 3);
    const std::vector<std::uint8_t> expected = {255, 0, 0, 255, 0, 128, 255, 255};
    EXPECT_EQ(deep.rgba, expected);
    // A 16-bit PGM at maxval 1000: 500 is 127.5 of 255, rounded to 128.
    writeText(dir / "grey.pgm", std::string("P5 1 1 1000\n") + char(500 >> 8) + char(500 & 0xff));
    const TextureImage grey = loadTextureImage(dir / "grey.pgm");
    EXPECT_EQ(grey.channels, 1);
    EXPECT_EQ(grey.rgba, (std::vector<std::uint8_t>{128, 128, 128, 255}));
    const auto refusal = [&](const std::string& name, const std::string& bytes) {
        writeText(dir / name, bytes);
        try {
            loadTextureImage(dir / name);
            return std::string("(read)");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
    };
    EXPECT_EQ(refusal("header.ppm", "P6\n64 64\n255\n"),
              (dir / "header.ppm").string() + ": holds 0 of the 12288 bytes of texels its header declares");
    EXPECT_EQ(refusal("big16.pgm", "P5\n16384 16384\n65535\n"),
              (dir / "big16.pgm").string() + ": holds 0 of the 536870912 bytes of texels its header declares");
    EXPECT_EQ(refusal("short.ppm", "P6\n2 1\n255\n\x01\x02\x03"),
              (dir / "short.ppm").string() + ": holds 3 of the 6 bytes of texels its header declares");
    EXPECT_EQ(refusal("zero.ppm", "P6\n2 1\n0\n\x01\x02\x03\x04\x05\x06"), (dir / "zero.ppm").string() + ": a maximum value of 0 (1 to 65535)");
    // An uncompressed true-colour TGA declaring 64 x 64 at 24 bits, with no texels.
    std::string tga(18, '\0');
    tga[2] = 2;                  // uncompressed true-colour
    tga[12] = 64, tga[14] = 64;  // width, height
    tga[16] = 24;                // bits per texel
    EXPECT_EQ(refusal("header.tga", tga), (dir / "header.tga").string() + ": holds 0 of the 12288 bytes of texels its header declares");
    // A BMP whose header declares no width (the fuzzer's find: stb_image hands over 0 texels).
    const std::string zeroWide = phong::test::readText(phong::test::fixtures().parent_path() / "fuzz/corpus/texture_image/bmp_zero_width.bmp");
    EXPECT_EQ(refusal("zero.bmp", zeroWide).find((dir / "zero.bmp").string() + ": not a readable image: its header declares 0x"), 0u);
    // A run-length TGA declaring 16384 x 16384 in 21 bytes (the fuzzer's: it was decoded into 1 GiB).
    const std::string rle = phong::test::readText(phong::test::fixtures().parent_path() / "fuzz/corpus/texture_image/rle_tga_16384_oom.tga");
    EXPECT_EQ(refusal("rle.tga", rle), (dir / "rle.tga").string() + ": holds 3 of the 4194304 bytes of texels its header declares");
    std::string whole = tga;
    whole.resize(18 + 64 * 64 * 3, '\x40');
    writeText(dir / "whole.tga", whole);
    EXPECT_EQ(loadTextureImage(dir / "whole.tga").rgba[0], 0x40) << "a whole TGA still reads";
}

TEST(TextureMaps, AWebImageIsAPngOrJpegAsItIsAndAnyOtherKindEncodedAsPng) {
    TempDir dir;
    // Three rows of two texels, each its own colour, as a PPM (which glTF and browsers cannot hold).
    writePpm(dir / "rows.ppm", 2, 3, [](int x, int y) { return glm::u8vec3(40 * x, 80 * y, 200); });
    const WebImage converted = webImage((dir / "rows.ppm").string());
    EXPECT_TRUE(converted.converted);
    EXPECT_EQ(converted.mimeType, "image/png");
    const TextureImage back = decodeTextureImage(converted.bytes, "converted");
    const TextureImage source = loadTextureImage(dir / "rows.ppm");
    EXPECT_EQ(back.width, 2);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgba, source.rgba) << "the same texels, the same way up";
    // A PNG goes as it is, byte for byte.
    writeText(dir / "as-is.png", converted.bytes);
    const WebImage png = webImage((dir / "as-is.png").string());
    EXPECT_FALSE(png.converted);
    EXPECT_EQ(png.bytes, converted.bytes);
    EXPECT_THROW(webImage((dir / "none.png").string()), InputError);
}

TEST(TextureMaps, SamplingFollowsTheOptionsAndDecodesOnlyColourMaps) {
    TextureImage image; // 2 x 1: black, then (255, 128, 0)
    image.width = 2;
    image.height = 1;
    image.channels = 3;
    image.rgba = {0, 0, 0, 255, 255, 128, 0, 255};
    TextureMap map;
    // Nearest: the texel whose square holds the coordinate.
    EXPECT_EQ(sampleMap(image, map, false, {0.25f, 0.5f}, TextureFilter::Nearest), glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(sampleMap(image, map, false, {0.75f, 0.5f}, TextureFilter::Nearest).x,
                    0.2126f + 0.7152f * 128.0f / 255.0f) << "a colour image's luminance by default";
    // A colour map decodes sRGB: 128 is linear 0.2158605.
    EXPECT_NEAR(sampleMap(image, map, true, {0.75f, 0.5f}, TextureFilter::Nearest).g, 0.2158605f, 1e-6f);
    // Bilinear halfway between the texel centres, wrapping: at u = 0 the two texels meet again.
    EXPECT_NEAR(sampleMap(image, map, true, {0.5f, 0.5f}, TextureFilter::Bilinear).r, 0.5f, 1e-6f);
    EXPECT_NEAR(sampleMap(image, map, true, {0.0f, 0.5f}, TextureFilter::Bilinear).r, 0.5f, 1e-6f);
    TextureMap clamped = map;
    clamped.clamp = true;
    EXPECT_NEAR(sampleMap(image, clamped, true, {0.0f, 0.5f}, TextureFilter::Bilinear).r, 0.0f, 1e-6f);
    // -s and -o move the texture: u * 1 + 0.5 lands on the other texel.
    TextureMap moved = map;
    moved.offset = {0.5f, 0.0f};
    EXPECT_EQ(sampleMap(image, moved, false, {0.25f, 0.5f}, TextureFilter::Nearest),
              sampleMap(image, map, false, {0.75f, 0.5f}, TextureFilter::Nearest));
    TextureMap red = map;
    red.channel = MapChannel::Red;
    red.base = 0.25f;
    red.gain = 0.5f;
    EXPECT_FLOAT_EQ(sampleMap(image, red, false, {0.75f, 0.5f}, TextureFilter::Nearest).x, 0.75f) << "-mm base gain";
    // A grey image's default channel is its one channel, exactly.
    TextureImage grey = image;
    grey.channels = 1;
    grey.rgba = {0, 0, 0, 255, 77, 77, 77, 255};
    EXPECT_FLOAT_EQ(sampleMap(grey, map, false, {0.75f, 0.5f}, TextureFilter::Nearest).x, 77.0f / 255.0f);
}

TEST(TextureMaps, MaterialAtAppliesTheMtlRule) {
    TextureLibrary library;
    TextureImage white;
    white.width = white.height = 1;
    white.channels = 3;
    white.rgba = {255, 64, 255, 255};
    library.put("w", white);
    Material m;
    m.n = 100.0f;
    TextureMap map;
    map.path = "w";
    m.maps[MapSlot::Diffuse] = map;
    map.channel = MapChannel::Green;
    m.maps[MapSlot::Shininess] = map;
    const Material at = materialAt(m, {0.5f, 0.5f}, library, TextureFilter::Nearest);
    EXPECT_NEAR(at.Od.g, m.Od.g * 0.0512695f, 1e-5f) << "Od map_Kd, decoded";
    EXPECT_FLOAT_EQ(at.n, 100.0f * 64.0f / 255.0f) << "n map_Ns, linear";
    map.path = "missing";
    Material missing;
    missing.maps[MapSlot::Diffuse] = map;
    EXPECT_EQ(materialAt(missing, {0.5f, 0.5f}, library, TextureFilter::Nearest).Od, missing.Od);
}

TEST(TextureMaps, APathSetsAMapRelativeToTheFileAndNullRemovesIt) {
    Scene scene = defaultScene();
    const JsonContext session{"s.json", "/work/sessions", nullptr};
    setProperty(scene, "materials.default.map_Kd", "tex/wall.png", Place(session, "events[0].value"));
    ASSERT_TRUE(scene.material().maps[MapSlot::Diffuse]);
    EXPECT_EQ(scene.material().maps[MapSlot::Diffuse]->path, "/work/sessions/tex/wall.png");
    setProperty(scene, "materials.default.map_Ns", Json{{"file", "/abs/n.png"}, {"imfchan", "g"}, {"mm", {0.5, 0.5}}},
                Place(session, "events[1].value"));
    EXPECT_EQ(scene.material().maps[MapSlot::Shininess]->channel, MapChannel::Green);
    EXPECT_FLOAT_EQ(scene.material().maps[MapSlot::Shininess]->base, 0.5f);
    EXPECT_EQ(getProperty(scene, "materials.default.map_Ns", Place(session, "")),
              (Json{{"file", "/abs/n.png"}, {"imfchan", "g"}, {"mm", {0.5, 0.5}}}));
    setProperty(scene, "materials.default.map_Kd", nullptr, Place(session, "events[2].value"));
    EXPECT_FALSE(scene.material().maps[MapSlot::Diffuse]);
    // Bad values are errors at their place, and leave the scene as it was.
    const Scene before = scene;
    for (const Json& bad : {Json(3), Json(""), Json{{"file", "a.png"}, {"imfchan", "q"}}, Json{{"scale", {1, 1}}},
                            Json("a\nb.png")}) {
        try {
            setProperty(scene, "materials.default.map_Ka", bad, Place(session, "events[3].value"));
            ADD_FAILURE() << bad.dump() << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("s.json: events[3].value"), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(scene, before);
}

TEST(TextureMaps, ScenesAndPresetsWriteMapsRelativeToWhereTheyAreSavedAndReadThemBack) {
    TempDir dir;
    Scene scene = defaultScene();
    TextureMap wall;
    wall.path = (dir / "textures" / "wall.png").string();
    wall.scale = {2.0f, 3.0f};
    scene.material().maps[MapSlot::Diffuse] = wall;
    // A scene: only the maps a material has are written, each relative to the file's folder.
    Json j = toJson(scene, dir / "sessions");
    EXPECT_EQ(j["materials"]["default"]["map_Kd"], (Json{{"file", "../textures/wall.png"}, {"scale", {2.0, 3.0}}}));
    EXPECT_FALSE(j["materials"]["default"].contains("map_Ks"));
    const JsonContext context{"s.json", dir / "sessions", nullptr};
    const Scene back = sceneFromJson(j, Place(context, "scene"), defaultScene());
    EXPECT_EQ(back.material().maps, scene.material().maps);
    // A preset: the images beside it or by relative path; an old preset without maps reads as before.
    std::filesystem::create_directories(dir / "presets");
    savePreset(dir / "presets" / "wall.json", scene.material());
    EXPECT_NE(phong::test::readText(dir / "presets" / "wall.json").find("\"../textures/wall.png\""), std::string::npos);
    EXPECT_EQ(loadPreset(dir / "presets" / "wall.json").maps, scene.material().maps);
    EXPECT_FALSE(presetToJson(Material{}).contains("map_Kd")) << "no maps, no keys";
}

TEST(TextureMaps, ARecordedMapEditIsWrittenRelativeToTheSessionsFolder) {
    TempDir dir;
    const JsonContext recorded{"", {}, nullptr};
    SetPropertyCommand set("materials.default.map_Kd", (dir / "tex" / "a.png").string(), recorded);
    Scene scene = defaultScene();
    set.apply(scene);
    EXPECT_EQ(set.toJson(dir / "sessions")["value"], (Json{{"file", "../tex/a.png"}}));
    set.undo(scene);
    EXPECT_FALSE(scene.material().maps[MapSlot::Diffuse]);
}

namespace {

TextureImage imageOf(int w, int h, int channels, glm::u8vec4 texel) {
    TextureImage image;
    image.width = w;
    image.height = h;
    image.channels = channels;
    for (int i = 0; i < w * h; ++i) image.rgba.insert(image.rgba.end(), {texel.r, texel.g, texel.b, texel.a});
    return image;
}

void expectNear(glm::vec4 a, glm::vec4 b, const std::string& what) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-5f) << what << " [" << i << "]";
}

} // namespace

TEST(TangentFrames, FollowTheTextureCoordinatesInMikkTSpacesConvention) {
    // The plane: u along +x, v along +y: T = +x, and B = w cross(N, T) = +y, so w = 1.
    const MeshData plane = makePrimitive(Primitive::Plane);
    ASSERT_EQ(plane.tangents.size(), plane.vertices.size());
    for (const glm::vec4& t : plane.tangents) expectNear(t, {1, 0, 0, 1}, "plane");
    // Mirrored along u (u = 1 - x): T = -x, and cross(N, T) = -y against v's +y: w = -1.
    MeshData mirrored = plane;
    for (Vertex& v : mirrored.vertices) v.uv.x = 1.0f - v.uv.x;
    for (const glm::vec4& t : computeTangents(mirrored)) expectNear(t, {-1, 0, 0, -1}, "mirrored");
    // On the sphere every frame is unit, orthogonal to the normal, and right-handed along u.
    const MeshData sphere = makeSphere(16, 8);
    ASSERT_EQ(sphere.tangents.size(), sphere.vertices.size());
    for (std::size_t i = 0; i < sphere.vertices.size(); ++i) {
        const glm::vec3 T(sphere.tangents[i]);
        EXPECT_NEAR(glm::length(T), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(T, sphere.vertices[i].normal), 0.0f, 1e-5f);
        EXPECT_FLOAT_EQ(std::abs(sphere.tangents[i].w), 1.0f);
    }
    // A triangle with no texture area says nothing; its vertices still get a whole frame.
    MeshData flat = plane;
    for (Vertex& v : flat.vertices) v.uv = {0.5f, 0.5f};
    for (const glm::vec4& t : computeTangents(flat)) EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
    // An OBJ with vt gets them; one without has none.
    TempDir dir;
    writeText(dir.path() / "quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
    const ObjModel quad = loadObj(dir.path() / "quad.obj");
    ASSERT_EQ(quad.mesh.tangents.size(), quad.mesh.vertices.size());
    for (const glm::vec4& t : quad.mesh.tangents) expectNear(t, {1, 0, 0, 1}, "obj");
    writeText(dir.path() / "bare.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nf 1 2 3\n");
    EXPECT_TRUE(loadObj(dir.path() / "bare.obj").mesh.tangents.empty());
}

TEST(NormalMaps, AnRgbImageOfUnitVectorsAroundZIsANormalMapAndAGreyOneIsNot) {
    EXPECT_TRUE(looksLikeNormalMap(imageOf(4, 4, 3, {128, 128, 255, 255}))) << "the flat normal";
    EXPECT_TRUE(looksLikeNormalMap(imageOf(4, 4, 4, {185, 90, 235, 255}))) << "a tilted one";
    EXPECT_FALSE(looksLikeNormalMap(imageOf(4, 4, 1, {200, 200, 200, 255}))) << "grey, even of unit length";
    EXPECT_FALSE(looksLikeNormalMap(imageOf(4, 4, 3, {201, 201, 201, 255}))) << "RGB but grey";
    EXPECT_FALSE(looksLikeNormalMap(imageOf(4, 4, 3, {250, 40, 30, 255}))) << "a colour";
    EXPECT_FALSE(looksLikeNormalMap(imageOf(4, 4, 3, {128, 128, 0, 255}))) << "pointing down";
    // Under 95 % unit vectors: a height map with a few normal-looking texels.
    TextureImage mixed = imageOf(10, 10, 3, {128, 128, 255, 255});
    for (int i = 0; i < 6; ++i) mixed.rgba[static_cast<std::size_t>(i * 4 + 2)] = 128;
    EXPECT_FALSE(looksLikeNormalMap(mixed));

    TextureLibrary library;
    library.put("/made/n.png", imageOf(2, 2, 3, {128, 128, 255, 255}));
    library.put("/made/h.png", imageOf(2, 2, 1, {100, 100, 100, 255}));
    Material m;
    TextureMap bump;
    bump.path = "/made/n.png";
    m.maps[MapSlot::Bump] = bump;
    NormalChangingMaps maps = normalChangingMaps(m, library);
    EXPECT_TRUE(maps.bumpIsNormalMap);
    EXPECT_EQ(maps.normal, &*m.maps[MapSlot::Bump]);
    EXPECT_EQ(maps.bump, nullptr);
    m.maps[MapSlot::Bump]->path = "/made/h.png";
    maps = normalChangingMaps(m, library);
    EXPECT_FALSE(maps.bumpIsNormalMap);
    EXPECT_EQ(maps.bump, &*m.maps[MapSlot::Bump]);
    EXPECT_EQ(maps.normal, nullptr);
}

TEST(NormalMaps, PerturbedNormalAppliesTheNormalMapInTheTangentFrameAndTheBumpSlope) {
    TextureLibrary library;
    // (+x, 0, +z)/sqrt 2 in tangent space: with T = +y and w = -1 (B = -cross(N, T)) on a +z
    // normal it is (0, +1, 1)/sqrt 2 in the world.
    library.put("/made/n.png", imageOf(2, 2, 3, {218, 128, 218, 255}));
    Material m;
    TextureMap norm;
    norm.path = "/made/n.png";
    m.maps[MapSlot::Normal] = norm;
    const glm::vec3 v = glm::vec3(218, 128, 218) / 127.5f - 1.0f;
    const glm::vec3 expected = glm::normalize(glm::vec3(0.0f, v.x, v.z) + glm::vec3(-v.y, 0.0f, 0.0f) * -1.0f);
    const glm::vec3 n = perturbedNormal(m, {0, 0, 1}, {0, 1, 0, -1}, {0.3f, 0.3f}, library, TextureFilter::Nearest);
    EXPECT_NEAR(glm::distance(n, expected), 0.0f, 1e-5f);
    EXPECT_GT(n.y, 0.7f);
    // A height rising 51 levels a texel along u, -bm 0.5: tilted by 0.5 * 51/255 = 0.1 against T.
    TextureImage ramp = imageOf(4, 1, 1, {0, 0, 0, 255});
    for (int x = 0; x < 4; ++x)
        for (int k = 0; k < 3; ++k) ramp.rgba[static_cast<std::size_t>(x * 4 + k)] = static_cast<std::uint8_t>(51 * x);
    library.put("/made/ramp.png", ramp);
    Material bumpy;
    TextureMap bump;
    bump.path = "/made/ramp.png";
    bump.bumpMultiplier = 0.5f;
    bumpy.maps[MapSlot::Bump] = bump;
    const glm::vec3 tilted = perturbedNormal(bumpy, {0, 0, 1}, {1, 0, 0, 1}, {0.5f, 0.5f}, library, TextureFilter::Nearest);
    EXPECT_NEAR(glm::distance(tilted, glm::normalize(glm::vec3(-0.1f, 0.0f, 1.0f))), 0.0f, 1e-5f);
    // No maps: the normal, normalised.
    EXPECT_EQ(perturbedNormal(Material{}, {0, 0, 2}, {1, 0, 0, 1}, {0.5f, 0.5f}, library, TextureFilter::Nearest),
              glm::vec3(0, 0, 1));
}

namespace {

// A PNG of `w` x `h` at `depth` bits of colour type `colourType`, its IDAT `data` deflated.
std::string pngOf(std::uint32_t w, std::uint32_t h, int depth, int colourType, bool interlaced, const std::string& data) {
    const auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
    };
    const auto chunk = [&](const std::string& type, const std::string& body) {
        const std::string typed = type + body;
        return be32(static_cast<std::uint32_t>(body.size())) + typed +
               be32(static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size()))));
    };
    uLongf size = compressBound(static_cast<uLong>(data.size()));
    std::string deflated(size, '\0');
    compress(reinterpret_cast<Bytef*>(deflated.data()), &size, reinterpret_cast<const Bytef*>(data.data()), static_cast<uLong>(data.size()));
    deflated.resize(size);
    std::string header = be32(w) + be32(h);
    header += {static_cast<char>(depth), static_cast<char>(colourType), 0, 0, static_cast<char>(interlaced ? 1 : 0)};
    std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header);
    if (colourType == 3) png += chunk("PLTE", std::string(48, '\x40'));
    return png + chunk("IDAT", deflated) + chunk("IEND", "");
}

} // namespace

// Issue 38: a PNG whose image data inflates far past its header's image (2 MB of deflated zeros
// behind 16x16) took 2.2 GB while stb_image grew its buffer, and was then accepted. The stream is
// inflated first, into a buffer thrown away, and refused past twice the image and a mebibyte, for
// maps and environments alike; a little past it (libpng reads on) is still read, and so are Adam7
// and sub-byte depths.
TEST(TextureMaps, APngWhoseDataInflatesFarPastItsHeaderIsRefusedBeforeItIsDecoded) {
    const std::string bomb = pngOf(16, 16, 8, 2, false, std::string(std::size_t{64} << 20, '\0'));
    EXPECT_LT(bomb.size(), std::size_t{200000});
    const std::string refused = "bomb.png: its image data inflates to more than twice the 16x16 texels its header declares "
                                "(784 bytes, and a mebibyte): not read";
    EXPECT_EQ(phong::test::inputErrorOf([&] { decodeTextureImage(bomb, "bomb.png"); }), refused);
    EXPECT_EQ(phong::test::inputErrorOf([&] { decodeEnvironmentImage(bomb, "bomb.png"); }), refused);

    // 16 rows of a filter byte and 48 bytes, and 4 KiB more: read, as libpng reads it.
    const std::string rows(16 * 49, '\0');
    EXPECT_EQ(decodeTextureImage(pngOf(16, 16, 8, 2, false, rows + std::string(4096, '\0')), "extra.png").width, 16);
    // Adam7 at one bit a pixel of a 5x3 palette image: passes of 1x1, 1x1, 2x1, 1x2, 3x1 and 2x1
    // pixels (1 filter byte and 1 byte each).
    const std::string adam7(2 * (1 + 1 + 1 + 2 + 1 + 1), '\0');
    const TextureImage interlaced = decodeTextureImage(pngOf(5, 3, 1, 3, true, adam7), "adam7.png");
    EXPECT_EQ(interlaced.width, 5);
    EXPECT_EQ(interlaced.height, 3);
}
