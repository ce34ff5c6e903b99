#pragma once
// EXT_meshopt_compression (gltfpack -cc): buffer views whose bytes are meshoptimizer's vertex and
// index codecs, decoded into the buffer they stand for. That buffer is usually a "fallback" with
// no data at all (no uri), which tinygltf refuses: it is given a placeholder before tinygltf reads
// the file, and its real size after (every size checked before anything is allocated).
#include <cstddef>
#include <map>
#include <string>
#include <tiny_gltf.h>

namespace phong {

// The fallback buffers of a file's JSON (index: byteLength) and the file's bytes with each given
// a 3-byte data URI tinygltf accepts (the GLB rebuilt around the new JSON chunk); the bytes
// unchanged, and no buffers, when the file has none.
struct MeshoptFallbacks {
    std::map<int, std::size_t> sizes;
    std::string bytes;
};
MeshoptFallbacks withMeshoptPlaceholders(const std::string& bytes, bool binary, const std::string& jsonText, const std::string& file);

// Each compressed buffer view decoded into its own buffer (the fallbacks made their real size
// first). InputError naming the buffer view's JSON pointer for what does not decode or fit.
void decodeMeshoptViews(tinygltf::Model& model, const MeshoptFallbacks& fallbacks, std::size_t fileBytes, const std::string& file);

} // namespace phong
