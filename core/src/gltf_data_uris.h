#pragma once
// A .gltf's large buffers written inline as base64 data URIs, decoded before tinygltf sees the
// file. tinygltf keeps the whole URI in its JSON values, then decodes it into a string and copies
// that into the buffer: a 1 GB file peaked at 7.3 GB. Taken out of the text here, each URI is
// decoded once into the vector the buffer keeps (tinygltf swaps it in), so the peak is the file
// and its decoded bytes (docs/file-formats.md, glTF: memory).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// Data URIs shorter than this are left in the text, to tinygltf.
inline constexpr std::size_t kDecodedDataUriMinBytes = 1 << 20;

struct DataUriBuffers {
    std::string json; // the text, each URI taken out replaced by its placeholder
    // By placeholder (a file name that stands in for the URI), the decoded bytes.
    std::map<std::string, std::vector<unsigned char>> bytes;
};

// Whether the bytes of the URIs taken out are kept (Keep) or only checked (Drop: the text is wanted).
enum class DataUriBytes { Keep, Drop };

// The buffers' data URIs (each /buffers/N/uri with the MIME type application/octet-stream or
// application/gltf-buffer, base64, at least kDecodedDataUriMinBytes) of `json` taken out; nullopt
// when it holds none. An image's data URI is left to tinygltf: the file's own image, as before. A URI that is
// not valid base64 is left in the text (tinygltf says what is wrong with it).
std::optional<DataUriBuffers> takeDataUriBuffers(std::string_view json, DataUriBytes keep = DataUriBytes::Keep);

// The placeholder of the `index`th URI taken out (0 first): a name no exporter writes.
std::string dataUriPlaceholder(std::size_t index);

} // namespace phong
