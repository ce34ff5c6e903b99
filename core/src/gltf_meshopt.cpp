#include "gltf_meshopt.h"

#include "glb_json.h"

#include "phong/core/diagnostics.h"

#include <algorithm>
#include <cstdint>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

namespace phong {
namespace {

constexpr const char* kExtension = "EXT_meshopt_compression";
constexpr const char* kPlaceholderUri = "data:application/octet-stream;base64,AAAA"; // 3 zero bytes
constexpr std::size_t kPlaceholderBytes = 3;

// What the decoded buffers may add up to: meshoptimizer's codecs pack no better than about 1 bit
// a byte on real data, so more than 64 times the file (and 64 MiB) is a header that lies, refused
// before the memory is set aside.
std::size_t decodedCap(std::size_t fileBytes) { return std::max<std::size_t>(64u << 20, fileBytes * 64u); }

std::string pointer(const char* array, std::size_t index) { return "/" + std::string(array) + "/" + std::to_string(index); }

double number(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.Has(key) || !object.Get(key).IsNumber()) return fallback;
    return object.Get(key).GetNumberAsDouble();
}

std::string text(const tinygltf::Value& object, const char* key, const char* fallback) {
    if (!object.Has(key) || !object.Get(key).IsString()) return fallback;
    return object.Get(key).Get<std::string>();
}

} // namespace

MeshoptFallbacks withMeshoptPlaceholders(const std::string& bytes, bool binary, const std::string& jsonText, const std::string& file) {
    MeshoptFallbacks out;
    if (jsonText.find(kExtension) == std::string::npos) {
        out.bytes = bytes;
        return out;
    }
    nlohmann::json doc = nlohmann::json::parse(jsonText, nullptr, false);
    if (doc.is_discarded() || !doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) {
        out.bytes = bytes; // tinygltf says what is wrong
        return out;
    }
    std::size_t declared = 0;
    for (std::size_t i = 0; i < doc["buffers"].size(); ++i) {
        nlohmann::json& buffer = doc["buffers"][i];
        if (!buffer.is_object() || buffer.contains("uri") || !buffer.contains("extensions")) continue;
        const nlohmann::json& ext = buffer["extensions"];
        if (!ext.is_object() || !ext.contains(kExtension) || !ext[kExtension].is_object() ||
            ext[kExtension].value("fallback", false) != true)
            continue;
        if (!buffer.contains("byteLength") || !buffer["byteLength"].is_number_unsigned())
            throw InputError(located(file, pointer("buffers", i) + "/byteLength: a fallback buffer needs its size"));
        const std::size_t size = buffer["byteLength"].get<std::size_t>();
        declared += std::min(size, decodedCap(bytes.size()) + 1);
        if (declared > decodedCap(bytes.size()))
            throw InputError(located(file, pointer("buffers", i) + ": its compressed data would decode to " + std::to_string(size) +
                                               " bytes, more than 64 times the file's " + std::to_string(bytes.size()) +
                                               ": no data compresses that far"));
        out.sizes[static_cast<int>(i)] = size;
        buffer["uri"] = kPlaceholderUri;
        buffer["byteLength"] = kPlaceholderBytes;
    }
    if (out.sizes.empty()) {
        out.bytes = bytes;
        return out;
    }
    out.bytes = withJsonReplaced(bytes, binary, doc.dump());
    return out;
}

void decodeMeshoptViews(tinygltf::Model& model, const MeshoptFallbacks& fallbacks, std::size_t fileBytes, const std::string& file) {
    for (const auto& [index, size] : fallbacks.sizes)
        if (index >= 0 && static_cast<std::size_t>(index) < model.buffers.size())
            model.buffers[static_cast<std::size_t>(index)].data.assign(size, 0);
    std::size_t decoded = 0;
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        tinygltf::BufferView& view = model.bufferViews[i];
        const auto it = view.extensions.find(kExtension);
        if (it == view.extensions.end()) continue;
        const std::string at = pointer("bufferViews", i) + "/extensions/" + kExtension;
        const auto fail = [&](const std::string& what) { throw InputError(located(file, at + ": " + what)); };
        const tinygltf::Value& ext = it->second;
        const double source = number(ext, "buffer", -1), offset = number(ext, "byteOffset", 0), length = number(ext, "byteLength", -1);
        const double stride = number(ext, "byteStride", -1), count = number(ext, "count", -1);
        const std::string mode = text(ext, "mode", ""), filter = text(ext, "filter", "NONE");
        if (source < 0 || source >= static_cast<double>(model.buffers.size())) fail("buffer " + std::to_string(source) + " does not exist");
        const std::vector<unsigned char>& in = model.buffers[static_cast<std::size_t>(source)].data;
        if (offset < 0 || length < 0 || offset > static_cast<double>(in.size()) || length > static_cast<double>(in.size()) - offset)
            fail("its compressed bytes lie past the end of buffer " + std::to_string(static_cast<long long>(source)));
        if (stride < 1 || stride > 256 || count < 0 || count > 1e9) fail("byteStride 1 to 256 and a count are required");
        const std::size_t elements = static_cast<std::size_t>(count), size = static_cast<std::size_t>(stride);
        if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) fail("the view's buffer does not exist");
        std::vector<unsigned char>& out = model.buffers[static_cast<std::size_t>(view.buffer)].data;
        const std::size_t bytes = elements * size;
        if (bytes > view.byteLength || view.byteOffset > out.size() || view.byteLength > out.size() - view.byteOffset)
            fail(std::to_string(elements) + " elements of " + std::to_string(size) + " bytes do not fit the view's " +
                 std::to_string(view.byteLength) + " bytes in its buffer");
        decoded += bytes;
        if (decoded > decodedCap(fileBytes)) fail("the file's compressed data decodes to more than 64 times its size");
        unsigned char* destination = out.data() + view.byteOffset;
        const unsigned char* compressed = in.data() + static_cast<std::size_t>(offset);
        const std::size_t compressedBytes = static_cast<std::size_t>(length);
        int result = -1;
        if (mode == "ATTRIBUTES") {
            if (size % 4 != 0) fail("ATTRIBUTES need a byteStride that is a multiple of 4");
            result = meshopt_decodeVertexBuffer(destination, elements, size, compressed, compressedBytes);
            if (result == 0 && filter == "OCTAHEDRAL") {
                if (size != 4 && size != 8) fail("the OCTAHEDRAL filter needs a byteStride of 4 or 8");
                meshopt_decodeFilterOct(destination, elements, size);
            } else if (result == 0 && filter == "QUATERNION") {
                if (size != 8) fail("the QUATERNION filter needs a byteStride of 8");
                meshopt_decodeFilterQuat(destination, elements, size);
            } else if (result == 0 && filter == "EXPONENTIAL") {
                meshopt_decodeFilterExp(destination, elements, size);
            } else if (filter != "NONE") {
                fail("filter \"" + filter + "\" is not one of NONE, OCTAHEDRAL, QUATERNION, EXPONENTIAL");
            }
        } else if (mode == "TRIANGLES" || mode == "INDICES") {
            if (size != 2 && size != 4) fail(mode + " need a byteStride of 2 or 4");
            if (mode == "TRIANGLES" && elements % 3 != 0) fail("TRIANGLES need a count that is a multiple of 3");
            result = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(destination, elements, size, compressed, compressedBytes)
                                         : meshopt_decodeIndexSequence(destination, elements, size, compressed, compressedBytes);
        } else {
            fail("mode \"" + mode + "\" is not one of ATTRIBUTES, TRIANGLES, INDICES");
        }
        if (result != 0) fail("meshoptimizer could not decode it (error " + std::to_string(result) + "): the data is broken");
    }
}

} // namespace phong
