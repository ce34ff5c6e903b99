// tinygltf set up for this program: files through readInputFile, images left encoded (the
// texture library decodes the ones a map uses), required extensions checked.
#include "gltf_reading.h"
#include "gltf_data_uris.h"
#include "gltf_draco.h"
#include "gltf_meshopt.h"
#include "phong/core/gltf.h"
#include "phong/core/input_file.h"
#include "phong/core/json_place.h"

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

namespace phong {
namespace {

// The extensions whose meaning import applies (docs/file-formats.md, "glTF"); a file that
// requires any other cannot be drawn as its author meant, so it is refused (the specification's rule).
constexpr std::array<std::string_view, 10> kReadExtensions = {
    "KHR_materials_specular", "KHR_materials_ior", "KHR_materials_pbrSpecularGlossiness", "KHR_texture_transform",
    "KHR_lights_punctual", "KHR_mesh_quantization", "EXT_meshopt_compression", "KHR_materials_emissive_strength",
    "KHR_materials_unlit", "KHR_draco_mesh_compression"};

struct FsContext {
    std::string firstProblem;
    // The data URIs taken out of the text (gltf_data_uris.h), by placeholder; null for none.
    std::map<std::string, std::vector<unsigned char>>* dataUris = nullptr;
};

// The decoded bytes `path` (the folder and a placeholder, as tinygltf joins them) stands for.
std::vector<unsigned char>* dataUriBytes(const std::string& path, const FsContext& context) {
    if (!context.dataUris) return nullptr;
    const std::size_t slash = path.find_last_of('/');
    const auto it = context.dataUris->find(slash == std::string::npos ? path : path.substr(slash + 1));
    return it == context.dataUris->end() ? nullptr : &it->second;
}

bool fileExists(const std::string& path, void* user) {
    if (dataUriBytes(path, *static_cast<FsContext*>(user))) return true;
    std::error_code ec;
    return std::filesystem::exists(path, ec);
}
std::string expandFilePath(const std::string& path, void*) { return path; } // tinygltf has decoded the URI
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    if (std::vector<unsigned char>* bytes = dataUriBytes(path, *static_cast<FsContext*>(user))) {
        out->swap(*bytes); // the buffer keeps these bytes: no copy (a URI is read once)
        return true;
    }
    try {
        const std::string bytes = readInputFile(path, InputKind::Gltf);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const InputError& e) {
        auto* context = static_cast<FsContext*>(user);
        if (context->firstProblem.empty()) context->firstProblem = e.what();
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}
bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not done through tinygltf\n";
    return false;
}

struct ImageCapture {
    int wanted = -1;
    std::string bytes;
};
bool keepEncoded(tinygltf::Image*, const int index, std::string*, std::string*, int, int, const unsigned char* bytes,
                 int size, void* user) {
    auto* capture = static_cast<ImageCapture*>(user);
    if (index == capture->wanted && bytes && size > 0) capture->bytes.assign(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(size));
    return true;
}

// The JSON chunk of a GLB (its header checked), or the whole text of a .gltf.
std::string jsonTextOf(const std::string& bytes, bool binary, const std::string& file) {
    if (!binary) return bytes;
    std::uint32_t header[5] = {};
    if (bytes.size() < sizeof header) throw InputError(located(file, "is shorter than a GLB header (20 bytes)"));
    std::memcpy(header, bytes.data(), sizeof header);
    if (header[0] != 0x46546C67u) throw InputError(located(file, "does not start with \"glTF\": not a GLB file"));
    if (header[4] != 0x4E4F534Au) throw InputError(located(file, "its first chunk is not JSON"));
    if (header[3] > bytes.size() - sizeof header) throw InputError(located(file, "its JSON chunk runs past the end of the file"));
    // tinygltf 2.7 checks the BIN chunk's length against the bytes after the JSON chunk without
    // its own 8-byte header, so a chunk claiming 8 bytes past the end was read: checked here.
    const std::size_t binAt = sizeof header + ((static_cast<std::size_t>(header[3]) + 3) / 4) * 4;
    if (binAt < bytes.size()) {
        if (bytes.size() - binAt < 8) throw InputError(located(file, "ends inside the header of its second chunk"));
        std::uint32_t chunk[2] = {};
        std::memcpy(chunk, bytes.data() + binAt, sizeof chunk);
        if (chunk[0] > bytes.size() - binAt - 8)
            throw InputError(located(file, "its BIN chunk (" + std::to_string(chunk[0]) + " bytes) runs past the end of the file"));
    }
    return bytes.substr(sizeof header, header[3]);
}

// tinygltf reads an image's buffer view without checking it against its buffer: checked here
// first, from the JSON, so a broken file is refused instead of read past its end.
void checkImageBufferViews(const std::string& jsonText, const std::string& file) {
    const nlohmann::json doc = nlohmann::json::parse(jsonText, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return; // tinygltf says what is wrong
    const auto array = [&](const char* key) {
        const auto it = doc.find(key);
        return it != doc.end() && it->is_array() ? *it : nlohmann::json::array();
    };
    const nlohmann::json images = array("images"), views = array("bufferViews"), buffers = array("buffers");
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (!images[i].is_object() || !images[i].contains("bufferView")) continue;
        const std::string at = "/images/" + std::to_string(i) + "/bufferView";
        const auto& v = images[i]["bufferView"];
        if (!v.is_number_unsigned() || v.get<std::size_t>() >= views.size())
            throw InputError(located(file, at + ": names no buffer view of the file"));
        const auto& view = views[v.get<std::size_t>()];
        const auto number = [](const nlohmann::json& o, const char* key) -> std::uint64_t {
            const auto it = o.is_object() ? o.find(key) : o.end();
            return it != o.end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : 0;
        };
        const std::uint64_t buffer = number(view, "buffer");
        if (buffer >= buffers.size()) throw InputError(located(file, at + ": its buffer view names no buffer of the file"));
        const std::uint64_t length = number(buffers[buffer], "byteLength");
        const std::uint64_t offset = number(view, "byteOffset"), bytes = number(view, "byteLength");
        if (offset > length || bytes > length - offset)
            throw InputError(located(file, "/bufferViews/" + std::to_string(v.get<std::size_t>()) +
                                               ": the image's bytes lie past the end of buffer " + std::to_string(buffer)));
    }
}

// The JSON of a .gltf or GLB held to the depth rule (json_place.h), parsed; null when it does
// not parse (the reader that follows says why).
nlohmann::json parsedJsonOf(const std::string& bytes, bool binary, const std::string& file) {
    const std::string text = jsonTextOf(bytes, binary, file);
    checkJsonNesting(text, file);
    nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    return doc.is_discarded() || !doc.is_object() ? nlohmann::json() : doc;
}

// Image `index` of a GLB whose JSON says it lies in a plain buffer view of the BIN chunk (what
// every exporter writes): its bytes read straight out of the chunk, the header and the JSON
// first, without reading the rest of the file or tinygltf copying every buffer of it for each
// image (100 images in a 200 MB GLB took 2 min). nullopt for any other image, or a file that
// does not read so: the whole reader then says what it holds or what is wrong.
std::optional<std::string> imageInBinChunk(const std::filesystem::path& path, int index) try {
    const std::string header = readInputFileRange(path, InputKind::Gltf, 0, 20);
    std::uint32_t h[5] = {};
    std::memcpy(h, header.data(), sizeof h);
    if (h[0] != 0x46546C67u || h[4] != 0x4E4F534Au) return std::nullopt;
    const std::string jsonText = readInputFileRange(path, InputKind::Gltf, 20, h[3]);
    checkJsonNesting(jsonText, path.string());
    nlohmann::json doc = nlohmann::json::parse(jsonText, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return std::nullopt;
    const auto member = [](const nlohmann::json& o, const char* key) -> const nlohmann::json* {
        if (!o.is_object()) return nullptr;
        const auto it = o.find(key);
        return it == o.end() ? nullptr : &*it;
    };
    const auto unsignedOf = [&](const nlohmann::json& o, const char* key, std::uint64_t fallback) -> std::optional<std::uint64_t> {
        const nlohmann::json* v = member(o, key);
        if (!v) return fallback;
        return v->is_number_unsigned() ? std::optional(v->get<std::uint64_t>()) : std::nullopt;
    };
    const nlohmann::json* images = member(doc, "images");
    const nlohmann::json* views = member(doc, "bufferViews");
    const nlohmann::json* buffers = member(doc, "buffers");
    if (!images || !views || !buffers || !images->is_array() || !views->is_array() || !buffers->is_array() || index < 0 ||
        static_cast<std::size_t>(index) >= images->size() || buffers->empty())
        return std::nullopt;
    const std::optional<std::uint64_t> view = unsignedOf((*images)[static_cast<std::size_t>(index)], "bufferView", views->size());
    if (!view || *view >= views->size()) return std::nullopt;
    const nlohmann::json& v = (*views)[*view];
    const std::optional<std::uint64_t> buffer = unsignedOf(v, "buffer", 1), offset = unsignedOf(v, "byteOffset", 0),
                                       length = unsignedOf(v, "byteLength", 0);
    // Buffer 0 without a URI is the BIN chunk; a view with extensions (meshopt) is not plain bytes.
    if (!buffer || *buffer != 0 || member((*buffers)[0], "uri") || member(v, "extensions") || !offset || !length) return std::nullopt;
    const std::uint64_t binAt = 20 + ((static_cast<std::uint64_t>(h[3]) + 3) / 4) * 4;
    const std::string binHeader = readInputFileRange(path, InputKind::Gltf, binAt, 8);
    std::uint32_t chunk[2] = {};
    std::memcpy(chunk, binHeader.data(), sizeof chunk);
    if (chunk[1] != 0x004E4942u || *offset > chunk[0] || *length > chunk[0] - *offset || *length == 0) return std::nullopt;
    // The range read refuses a chunk that claims more than the file holds.
    return readInputFileRange(path, InputKind::Gltf, binAt + 8 + *offset, *length);
} catch (const InputError&) {
    return std::nullopt;
}

std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    return line;
}

} // namespace

bool isGltfFile(const std::filesystem::path& path) {
    const std::string extension = lowerExtension(path);
    return extension == ".gltf" || extension == ".glb";
}

std::optional<GltfImageReference> gltfImageReference(const std::string& path) {
    const std::size_t at = path.rfind(kGltfImageFragment);
    if (at == std::string::npos) return std::nullopt;
    const std::string digits = path.substr(at + kGltfImageFragment.size());
    if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return std::nullopt; // a file that happens to be named so
    GltfImageReference reference{path.substr(0, at), std::stoi(digits)};
    if (!isGltfFile(reference.container)) return std::nullopt;
    return reference;
}

std::string readGltfEmbeddedImage(const GltfImageReference& image) {
    if (lowerExtension(image.container) == ".glb")
        if (std::optional<std::string> cut = imageInBinChunk(image.container, image.index)) return std::move(*cut);
    LoadedGltf loaded = readGltfFile(image.container, nullptr, image.index);
    if (loaded.embeddedImage.empty())
        throw InputError(located(image.container.string(), "/images/" + std::to_string(image.index) + ": the file holds no such image"));
    return std::move(loaded.embeddedImage);
}

std::vector<std::filesystem::path> gltfExternalFiles(const std::filesystem::path& path) {
    const bool binary = lowerExtension(path) == ".glb";
    std::string bytes = readInputFile(path, InputKind::Gltf);
    // Its data URIs name no file: taken out first, so a 1 GB one is not parsed as JSON too.
    if (std::optional<DataUriBuffers> dataUris = binary ? std::nullopt : takeDataUriBuffers(bytes, DataUriBytes::Drop))
        bytes = std::move(dataUris->json);
    const nlohmann::json doc = parsedJsonOf(bytes, binary, path.string());
    std::vector<std::filesystem::path> files;
    const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
    for (const char* key : {"buffers", "images"}) {
        const auto list = doc.is_object() ? doc.find(key) : doc.end();
        if (!doc.is_object() || list == doc.end() || !list->is_array()) continue;
        for (const nlohmann::json& entry : *list) {
            const auto uri = entry.is_object() ? entry.find("uri") : entry.end();
            if (!entry.is_object() || uri == entry.end() || !uri->is_string()) continue;
            const std::string written = uri->get<std::string>();
            if (written.rfind("data:", 0) == 0 || written.empty()) continue;
            files.push_back((folder / decodeUri(written)).lexically_normal());
        }
    }
    return files;
}

std::string encodedImageExtension(std::string_view bytes) {
    if (bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8)) return ".png";
    if (bytes.substr(0, 3) == std::string_view("\xff\xd8\xff", 3)) return ".jpg";
    return "";
}

LoadedGltf readGltfFile(const std::filesystem::path& path, Diagnostics* diagnostics, int wantedImage) {
    return readGltfBytes(readInputFile(path, InputKind::Gltf), path, diagnostics, wantedImage);
}

LoadedGltf readGltfBytes(const std::string& fileBytes, const std::filesystem::path& path, Diagnostics* diagnostics, int wantedImage) {
    const std::string file = path.string();
    const bool binary = lowerExtension(path) == ".glb";
    // A .gltf's large data URIs decoded first (gltf_data_uris.h): the rest reads the text without them.
    std::optional<DataUriBuffers> dataUris = binary ? std::nullopt : takeDataUriBuffers(fileBytes);
    const std::string& bytes = dataUris ? dataUris->json : fileBytes;
    const std::string jsonText = jsonTextOf(bytes, binary, file);
    // tinygltf converts the JSON to its own values recursively: our depth rule first, or a file
    // nested 20,000 deep overflows the stack.
    checkJsonNesting(jsonText, file);
    checkImageBufferViews(jsonText, file);
    // KHR_draco_mesh_compression's index accessors have no buffer view, which tinygltf refuses:
    // one to stand in. EXT_meshopt_compression's fallback buffers hold no data: placeholders.
    const std::optional<std::string> withIndexViews = withDracoIndexViews(bytes, binary, jsonText, file);
    const MeshoptFallbacks fallbacks =
        withIndexViews ? withMeshoptPlaceholders(*withIndexViews, binary, jsonTextOf(*withIndexViews, binary, file), file)
                       : withMeshoptPlaceholders(bytes, binary, jsonText, file);
    const std::string& read = fallbacks.bytes;

    FsContext context;
    if (dataUris) context.dataUris = &dataUris->bytes;
    ImageCapture capture{wantedImage, {}};
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &refuseWrite, &context});
    loader.SetImageLoader(&keepEncoded, &capture);
    LoadedGltf loaded;
    std::string err, warn;
    const std::string folder = std::filesystem::absolute(path).parent_path().string();
    const bool ok = binary ? loader.LoadBinaryFromMemory(&loaded.model, &err, &warn,
                                                        reinterpret_cast<const unsigned char*>(read.data()),
                                                        static_cast<unsigned int>(read.size()), folder)
                           : loader.LoadASCIIFromString(&loaded.model, &err, &warn, read.data(),
                                                        static_cast<unsigned int>(read.size()), folder);
    if (!ok) {
        // A buffer that could not be read says so best in readInputFile's words.
        std::string problem = !context.firstProblem.empty() ? context.firstProblem : firstLine(err.empty() ? warn : err);
        for (std::size_t i = 0; dataUris && i < dataUris->bytes.size(); ++i) // tinygltf names a placeholder as a file
            for (const std::string& name : {folder + "/" + dataUriPlaceholder(i), dataUriPlaceholder(i)})
                for (std::size_t at; (at = problem.find(name)) != std::string::npos;)
                    problem.replace(at, name.size(), "the buffers' data URI " + std::to_string(i));
        throw InputError(located(file, "not a readable glTF file: " + (problem.empty() ? std::string("tinygltf refused it") : problem)));
    }
    if (diagnostics && !warn.empty()) {
        std::istringstream lines(warn);
        for (std::string line; std::getline(lines, line);)
            if (!line.empty()) diagnostics->warn(located(file, line));
    }
    for (const std::string& required : loaded.model.extensionsRequired)
        if (std::find(kReadExtensions.begin(), kReadExtensions.end(), required) == kReadExtensions.end())
            throw InputError(located(file, "requires the extension " + quote(required) + ", which this program does not read"));
    decodeMeshoptViews(loaded.model, fallbacks, fileBytes.size(), file);
    loaded.embeddedImage = std::move(capture.bytes);
    return loaded;
}

std::string decodeUri(std::string_view uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += static_cast<char>(std::stoi(std::string(uri.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

std::optional<glm::vec3> colourOf(const tinygltf::Value& object, const char* key) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsArray() || v.ArrayLen() < 3) return std::nullopt;
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        if (!v.Get(i).IsNumber()) return std::nullopt;
        c[i] = static_cast<float>(v.Get(i).GetNumberAsDouble());
    }
    if (!std::isfinite(c.r + c.g + c.b)) return std::nullopt;
    return c;
}

} // namespace phong
