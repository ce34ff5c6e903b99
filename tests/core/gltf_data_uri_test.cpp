// A .gltf whose buffer is written inline as a base64 data URI (what "glTF Embedded" exporters
// write): a large one is decoded by the reader itself, once, into the buffer (gltf_data_uris.h),
// and reads as the same file with its buffer beside it. A 1 GB one peaked at 7.3 GB; the peak is
// now held to twice the file's size (measured 1.8 times: docs/file-formats.md).
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/gltf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace phong;
using phong::test::TempDir;
using Json = nlohmann::json;

namespace {

std::string base64(const std::string& bytes) {
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const unsigned b0 = static_cast<unsigned char>(bytes[i]);
        const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
        const unsigned b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
        const unsigned n = (b0 << 16) | (b1 << 8) | b2;
        out += alphabet[(n >> 18) & 63];
        out += alphabet[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? alphabet[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
    }
    return out;
}

// One triangle (positions 0..35, indices 36..41) in a buffer of `bytes` (the rest zeros).
std::string triangleBuffer(std::size_t bytes) {
    std::string buffer(bytes, '\0');
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t indices[3] = {0, 1, 2};
    std::memcpy(buffer.data(), positions, sizeof positions);
    std::memcpy(buffer.data() + 36, indices, sizeof indices);
    return buffer;
}

std::string gltfWithBuffer(const std::string& uri, std::size_t byteLength) {
    const Json doc{{"asset", {{"version", "2.0"}}},
                   {"buffers", {{{"byteLength", byteLength}, {"uri", uri}}}},
                   {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}}, {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
                   {"accessors",
                    {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                     {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
                   {"meshes", {{{"name", "m"}, {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
                   {"nodes", {{{"name", "n"}, {"mesh", 0}}}}};
    return doc.dump();
}

long residentKiB(const char* field) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::strlen(field)));
    return -1;
}

} // namespace

TEST(GltfDataUri, ALargeDataUriReadsAsTheSameBufferBesideTheFile) {
    TempDir dir;
    const std::size_t size = 3 << 20; // past kDecodedDataUriMinBytes
    const std::string buffer = triangleBuffer(size);
    test::writeText(dir / "beside.bin", buffer);
    test::writeText(dir / "beside.gltf", gltfWithBuffer("beside.bin", size));
    std::string uri = "data:application/octet-stream;base64," + base64(buffer);
    test::writeText(dir / "inline.gltf", gltfWithBuffer(uri, size));
    // JSON may escape "/" as "\/" (PHP's and older Python's writers do): the same bytes.
    std::string escaped = gltfWithBuffer(uri, size);
    for (std::size_t at = escaped.find("base64,"); (at = escaped.find('/', at)) != std::string::npos; at += 2) escaped.insert(at, "\\");
    test::writeText(dir / "escaped.gltf", escaped);
    const MeshData beside = loadGltf(dir / "beside.gltf").mesh;
    for (const char* name : {"inline.gltf", "escaped.gltf"}) {
        const MeshData inlined = loadGltf(dir / name).mesh;
        ASSERT_EQ(inlined.vertices.size(), beside.vertices.size()) << name;
        for (std::size_t i = 0; i < beside.vertices.size(); ++i) EXPECT_EQ(inlined.vertices[i].position, beside.vertices[i].position) << name;
        EXPECT_EQ(inlined.indices, beside.indices) << name;
    }
}

// What is wrong with a data URI is said in its own terms, not a placeholder's: a byte length
// other than the buffer's, and base64 that is not (left to tinygltf, which refuses it).
TEST(GltfDataUri, ADataUriOfTheWrongLengthOrNotBase64IsRefusedNamingTheUri) {
    TempDir dir;
    const std::size_t size = 3 << 20;
    const std::string uri = "data:application/octet-stream;base64," + base64(triangleBuffer(size));
    test::writeText(dir / "short.gltf", gltfWithBuffer(uri, size + 4));
    const std::string shortError = test::inputErrorOf([&] { loadGltf(dir / "short.gltf"); });
    EXPECT_NE(shortError.find((dir / "short.gltf").string()), std::string::npos) << shortError;
    EXPECT_NE(shortError.find("the buffers' data URI 0"), std::string::npos) << shortError;
    EXPECT_EQ(shortError.find("phong-editor data URI"), std::string::npos) << shortError;
    std::string broken = uri;
    broken[broken.size() / 2] = '*';
    test::writeText(dir / "broken.gltf", gltfWithBuffer(broken, size));
    const std::string brokenError = test::inputErrorOf([&] { loadGltf(dir / "broken.gltf"); });
    EXPECT_NE(brokenError.find((dir / "broken.gltf").string() + ": not a readable glTF file"), std::string::npos) << brokenError;
}

// The peak: a child process reads a 48 MiB buffer written inline (a 64 MiB file) and reports how
// far its resident memory rose. Before, the URI was kept whole in tinygltf's JSON values, decoded
// into a string and copied into the buffer, and the scene-inputs check parsed it once more: 7
// times the file. Not measured under AddressSanitizer, whose allocator holds freed memory back.
TEST(GltfDataUri, PeakMemoryStaysWithinTwiceTheFilesSize) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's quarantine keeps freed memory resident";
#else
    TempDir dir;
    const std::size_t size = 48u << 20;
    const std::string text = gltfWithBuffer("data:application/octet-stream;base64," + base64(triangleBuffer(size)), size);
    test::writeText(dir / "large.gltf", text);
    const double fileKiB = static_cast<double>(text.size()) / 1024.0;
    int channel[2];
    ASSERT_EQ(pipe(channel), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(channel[0]);
        const long before = residentKiB("VmRSS:");
        long rise = -1;
        try {
            const GltfModel model = loadGltf(dir / "large.gltf");
            if (model.mesh.indices.size() == 3) rise = residentKiB("VmHWM:") - before;
        } catch (...) {
        }
        [[maybe_unused]] const ssize_t written = write(channel[1], &rise, sizeof rise);
        _exit(0);
    }
    close(channel[1]);
    long rise = -1;
    ASSERT_EQ(read(channel[0], &rise, sizeof rise), static_cast<ssize_t>(sizeof rise));
    close(channel[0]);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_GE(rise, 0) << "the child could not read the file";
    EXPECT_LT(static_cast<double>(rise), 2.0 * fileKiB) << "peak rose by " << rise / 1024 << " MiB for a " << fileKiB / 1024 << " MiB file";
    RecordProperty("peak_rise_over_file_size", std::to_string(static_cast<double>(rise) / fileKiB));
#endif
}

// Only /buffers/N/uri is decoded here: an image's data URI, whatever its MIME type, stays the
// file's own image (its map names the image inside the file, not the placeholder's name).
TEST(GltfDataUri, AnImagesDataUriStaysTheFilesOwnImage) {
    TempDir dir;
    const std::size_t size = 3 << 20;
    Json doc = Json::parse(gltfWithBuffer("data:application/octet-stream;base64," + base64(triangleBuffer(size)), size));
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    doc["materials"] = Json::array({{{"name", "painted"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    doc["textures"] = Json::array({{{"source", 0}}});
    doc["images"] = Json::array({{{"uri", "data:application/octet-stream;base64," + base64(std::string(size, '\x7f'))}}});
    test::writeText(dir / "image.gltf", doc.dump());
    const GltfModel model = loadGltf(dir / "image.gltf");
    EXPECT_EQ(model.mesh.indices.size(), 3u) << "the buffer's URI is read";
    const std::optional<TextureMap>& map = model.materials.at("painted").maps[MapSlot::Diffuse];
    ASSERT_TRUE(map);
    EXPECT_EQ(map->path, std::filesystem::absolute(dir / "image.gltf").lexically_normal().string() + "#/images/0");
}
