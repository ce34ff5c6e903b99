#pragma once
// KHR_draco_mesh_compression (Google's Draco, Debian's libdraco): a primitive whose attributes and
// indices are held together in one compressed buffer view. Decoded here into plain elements (floats
// for the attributes, unsigned ints for the indices), which the importer then reads as it reads
// any accessor's, every check included. Only this file sees Draco's headers.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phong {

// One attribute the extension names: its Draco unique id, and what its accessor declares.
struct DracoAttribute {
    std::string name; // "POSITION", "TEXCOORD_0", ...: for messages
    int uniqueId = -1;
    int components = 0;     // the accessor's type: 1 to 4
    std::size_t count = 0;  // the accessor's count, which the decoded points must match
};

struct DracoPrimitive {
    std::vector<std::vector<float>> attributes; // per DracoAttribute, count * components values
    std::vector<std::uint32_t> indices;         // three per decoded triangle
    std::string problem;                        // empty when it decoded and matched its accessors
};

// Decodes `size` bytes as a Draco mesh and reads out `wanted`, in order. Normalised integer
// attributes come out in [0, 1] or [-1, 1], quantized ones dequantized (Draco's own transforms).
// A stream that does not decode, is a point cloud, lacks an attribute, or decodes to other counts
// than the accessors declare gives `problem`, naming which.
DracoPrimitive decodeDracoPrimitive(const unsigned char* bytes, std::size_t size, const std::vector<DracoAttribute>& wanted,
                                    std::optional<std::size_t> indexCount);

// tinygltf 2.7 refuses a primitive whose indices accessor has no buffer view, which is how every
// Draco primitive's indices are written (the stream holds them). Before tinygltf reads the file,
// each such accessor is given its primitive's compressed buffer view; nothing reads it through
// that view (the importer reads the decoded indices). nullopt where there is none to mend;
// InputError naming the extension's pointer where it names no buffer view.
std::optional<std::string> withDracoIndexViews(const std::string& bytes, bool binary, const std::string& jsonText,
                                               const std::string& file);

} // namespace phong
