// glTF 2.0 files as models: tinygltf parses the JSON and the buffers (every file it reads comes
// through readInputFile); this file checks every index it follows, so a broken file is an
// InputError naming the JSON pointer of what is wrong, never a read out of bounds.
#include "gltf_draco.h"
#include "gltf_reading.h"
#include "phong/core/gltf.h"
#include "phong/core/gltf_materials.h"
#include "phong/core/input_file.h"
#include "vertex_cache.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace phong {
namespace {

using tinygltf::Accessor;

// Where in the file something is, for messages: a JSON pointer.
std::string pointer(std::string_view array, std::size_t index) { return "/" + std::string(array) + "/" + std::to_string(index); }

class GltfReader {
public:
    GltfReader(const tinygltf::Model& model, std::string file) : model_(model), file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw InputError(located(file_, where + ": " + what));
    }

    // The bytes of element `i` of accessor `a`, checked against its buffer view and buffer.
    struct View {
        const unsigned char* data = nullptr;
        std::size_t stride = 0;
        std::size_t count = 0;
        int componentType = 0;
        int components = 0;
        bool normalized = false;
    };
    View view(int accessorIndex, const std::string& where) const {
        if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model_.accessors.size())
            fail(where, "accessor " + std::to_string(accessorIndex) + " does not exist (the file has " +
                            std::to_string(model_.accessors.size()) + ")");
        if (const auto it = decodedOf_.find(accessorIndex); it != decodedOf_.end()) return it->second;
        return viewOf(model_.accessors[static_cast<std::size_t>(accessorIndex)], accessorIndex);
    }
    View viewOf(const Accessor& a, int accessorIndex) const {
        const std::string at = pointer("accessors", static_cast<std::size_t>(accessorIndex));
        const int componentBytes = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
        const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
        if (componentBytes <= 0 || components <= 0) fail(at, "unknown componentType or type");
        View v;
        v.count = a.count;
        v.componentType = a.componentType;
        v.components = components;
        v.normalized = a.normalized;
        if (a.count == 0) return v;
        const std::size_t element = static_cast<std::size_t>(componentBytes) * static_cast<std::size_t>(components);
        if (a.sparse.isSparse) {
            // Made dense once, however many primitives read it.
            if (const auto it = denseOf_.find(accessorIndex); it != denseOf_.end()) {
                v.data = it->second->data();
                v.stride = element;
                return v;
            }
            return sparse(a, accessorIndex, v, element);
        }
        if (a.bufferView < 0) fail(at, "has no bufferView and is not sparse (an accessor of zeros alone draws nothing)");
        const auto [bv, bvAt, bytes] = bufferView(a.bufferView, at + "/bufferView");
        v.stride = bv.byteStride != 0 ? bv.byteStride : element;
        if (v.stride < element) fail(bvAt + "/byteStride", "is smaller than one element of accessor " + std::to_string(accessorIndex));
        if (a.count > 1 && v.stride > bv.byteLength) fail(bvAt + "/byteStride", "is larger than the buffer view");
        // The last element ends at offset + stride (count - 1) + element; counts are capped first
        // so the product cannot overflow.
        if (a.count > bv.byteLength || a.byteOffset > bv.byteLength ||
            v.stride * (a.count - 1) + element > bv.byteLength - a.byteOffset)
            fail(at, std::to_string(a.count) + " elements read past the end of buffer view " + std::to_string(a.bufferView) +
                         " (" + std::to_string(bv.byteLength) + " bytes)");
        v.data = bytes + a.byteOffset;
        return v;
    }

    // A buffer view, checked against its buffer: the view, its JSON pointer and its first byte.
    struct CheckedView {
        const tinygltf::BufferView& view;
        std::string at;
        const unsigned char* bytes;
    };
    CheckedView bufferView(int index, const std::string& where) const {
        if (index < 0 || static_cast<std::size_t>(index) >= model_.bufferViews.size())
            fail(where, "buffer view " + std::to_string(index) + " does not exist");
        const tinygltf::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(index)];
        const std::string bvAt = pointer("bufferViews", static_cast<std::size_t>(index));
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model_.buffers.size())
            fail(bvAt + "/buffer", "buffer " + std::to_string(bv.buffer) + " does not exist");
        const tinygltf::Buffer& buffer = model_.buffers[static_cast<std::size_t>(bv.buffer)];
        if (bv.byteOffset > buffer.data.size() || bv.byteLength > buffer.data.size() - bv.byteOffset)
            fail(bvAt, "bytes " + std::to_string(bv.byteOffset) + " to " + std::to_string(bv.byteOffset + bv.byteLength) +
                           " lie past the end of buffer " + std::to_string(bv.buffer) + " (" +
                           std::to_string(buffer.data.size()) + " bytes)");
        return {bv, bvAt, buffer.data.data() + bv.byteOffset};
    }

    // `count` tightly packed items of `size` bytes from `byteOffset` into buffer view `index`.
    const unsigned char* packed(int index, std::size_t byteOffset, std::size_t count, std::size_t size, const std::string& where) const {
        const CheckedView c = bufferView(index, where);
        if (count > c.view.byteLength || byteOffset > c.view.byteLength || count * size > c.view.byteLength - byteOffset)
            fail(where, std::to_string(count) + " items of " + std::to_string(size) + " bytes from byte " + std::to_string(byteOffset) +
                            " read past the end of buffer view " + std::to_string(index) + " (" +
                            std::to_string(c.view.byteLength) + " bytes)");
        return c.bytes + byteOffset;
    }

    // A sparse accessor (glTF 2.0, 3.6.2.3) made dense: its buffer view's elements (or zeros
    // without one), then `sparse.count` of them replaced at the indices given. The dense copy
    // lives as long as the reader. Its size is checked before it is made: at most kMaxModelVertices
    // elements, the most any attribute read from it could use.
    View sparse(const Accessor& a, int accessorIndex, View v, std::size_t element) const {
        const std::string at = pointer("accessors", static_cast<std::size_t>(accessorIndex)) + "/sparse";
        if (a.count > kMaxModelVertices)
            fail(at, std::to_string(a.count) + " elements: a sparse accessor is made dense, and a model holds at most " +
                         std::to_string(kMaxModelVertices) + " vertices");
        if (a.sparse.count < 1 || static_cast<std::size_t>(a.sparse.count) > a.count)
            fail(at + "/count", std::to_string(a.sparse.count) + ": must be 1 to the accessor's count (" + std::to_string(a.count) + ")");
        const std::size_t replaced = static_cast<std::size_t>(a.sparse.count);
        // Every sparse accessor of the file together: at most 256 MiB more than 64 times its
        // buffers (a zero-based one costs memory its file does not hold).
        std::size_t buffers = 0;
        for (const tinygltf::Buffer& b : model_.buffers) buffers += b.data.size();
        denseBytes_ += a.count * element;
        if (denseBytes_ > (std::size_t{256} << 20) + 64 * buffers)
            fail(at, "the file's sparse accessors made dense would take " + std::to_string(denseBytes_ >> 20) +
                         " MiB, more than 256 MiB and 64 times its buffers");
        std::vector<unsigned char>& dense = dense_.emplace_back(a.count * element, static_cast<unsigned char>(0));
        if (a.bufferView >= 0) {
            Accessor base = a;
            base.sparse.isSparse = false;
            const View b = viewOf(base, accessorIndex);
            for (std::size_t i = 0; i < a.count; ++i) std::memcpy(dense.data() + i * element, b.data + b.stride * i, element);
        }
        const int indexBytes = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.sparse.indices.componentType));
        if (a.sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            a.sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            a.sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(at + "/indices/componentType", "must be 5121, 5123 or 5125 (unsigned byte, short or int)");
        const unsigned char* indices = packed(a.sparse.indices.bufferView, static_cast<std::size_t>(std::max(a.sparse.indices.byteOffset, 0)),
                                              replaced, static_cast<std::size_t>(indexBytes), at + "/indices");
        const unsigned char* values = packed(a.sparse.values.bufferView, static_cast<std::size_t>(std::max(a.sparse.values.byteOffset, 0)),
                                             replaced, element, at + "/values");
        for (std::size_t k = 0; k < replaced; ++k) {
            std::uint32_t index = 0;
            if (indexBytes == 1) index = indices[k];
            else if (indexBytes == 2) {
                std::uint16_t s;
                std::memcpy(&s, indices + 2 * k, 2);
                index = s;
            } else
                std::memcpy(&index, indices + 4 * k, 4);
            if (index >= a.count)
                fail(at + "/indices", "index " + std::to_string(index) + " (item " + std::to_string(k) + ") is past the accessor's " +
                                          std::to_string(a.count) + " elements");
            std::memcpy(dense.data() + static_cast<std::size_t>(index) * element, values + k * element, element);
        }
        denseOf_[accessorIndex] = &dense;
        v.data = dense.data();
        v.stride = element;
        return v;
    }

    // Component c of element i as a float, normalised integers mapped to [0,1] or [-1,1].
    static float component(const View& v, std::size_t i, int c) {
        const unsigned char* p = v.data + v.stride * i;
        switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p + 4 * c, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return v.normalized ? p[c] / 255.0f : p[c];
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto s = static_cast<signed char>(p[c]);
            return v.normalized ? std::max(s / 127.0f, -1.0f) : s;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t s;
            std::memcpy(&s, p + 2 * c, 2);
            return v.normalized ? s / 65535.0f : s;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s;
            std::memcpy(&s, p + 2 * c, 2);
            return v.normalized ? std::max(s / 32767.0f, -1.0f) : s;
        }
        default: return 0.0f;
        }
    }

    // Floats, or the integers KHR_mesh_quantization allows (bytes and shorts, normalised or not,
    // as component() reads them: a quantized POSITION's scale and offset are its node's transform).
    static bool readableComponents(int componentType) {
        return componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
               componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
               componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    }

    std::vector<glm::vec3> vec3s(int accessor, const std::string& where) const {
        const View v = view(accessor, where);
        if (v.components != 3 || !readableComponents(v.componentType))
            fail(where, "accessor " + std::to_string(accessor) + " is not a VEC3 of floats, bytes or shorts");
        std::vector<glm::vec3> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            out[i] = {component(v, i, 0), component(v, i, 1), component(v, i, 2)};
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) notFinite(where, i);
        }
        return out;
    }

    std::vector<glm::vec2> vec2s(int accessor, const std::string& where) const {
        const View v = view(accessor, where);
        if (v.components != 2 || !readableComponents(v.componentType))
            fail(where, "accessor " + std::to_string(accessor) + " is not a VEC2 of floats, bytes or shorts");
        std::vector<glm::vec2> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            out[i] = {component(v, i, 0), component(v, i, 1)};
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y)) notFinite(where, i);
        }
        return out;
    }

    // COLOR_0: VEC3 or VEC4 of floats, or of normalised unsigned bytes or shorts (the
    // specification's three); RGB without alpha has an alpha of 1. Clamped into [0,1].
    std::vector<glm::vec4> colours(int accessor, const std::string& where) const {
        const View v = view(accessor, where);
        const bool normalisedInteger = v.normalized && (v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                                        v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        if ((v.components != 3 && v.components != 4) || !(v.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || normalisedInteger))
            fail(where, "accessor " + std::to_string(accessor) +
                            " is not a VEC3 or VEC4 of floats or of normalised unsigned bytes or shorts");
        std::vector<glm::vec4> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            glm::vec4 c(component(v, i, 0), component(v, i, 1), component(v, i, 2), v.components == 4 ? component(v, i, 3) : 1.0f);
            if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) notFinite(where, i);
            out[i] = glm::clamp(c, 0.0f, 1.0f);
        }
        return out;
    }

    // KHR_draco_mesh_compression: the primitive's compressed buffer view decoded (once, however
    // many nodes place its mesh), and each accessor it stands for then read from the decoded
    // elements by view(), as any accessor is. The accessors' counts, which the decoded stream must
    // match, are inside the model's vertex cap before anything is decoded (placedVertices).
    void decodeDraco(const tinygltf::Primitive& prim, const std::string& at) const {
        const auto extension = prim.extensions.find("KHR_draco_mesh_compression");
        if (extension == prim.extensions.end()) return;
        const std::string where = at + "/extensions/KHR_draco_mesh_compression";
        const tinygltf::Value& e = extension->second;
        if (!e.IsObject() || !e.Has("bufferView") || !e.Get("bufferView").IsInt())
            fail(where + "/bufferView", "is missing or not a buffer view's index");
        if (!e.Has("attributes") || !e.Get("attributes").IsObject()) fail(where + "/attributes", "is missing or not an object");
        const tinygltf::Value& ids = e.Get("attributes");
        std::vector<DracoAttribute> wanted;
        std::vector<int> accessors;
        for (const auto& [name, accessor] : prim.attributes) {
            if (!ids.Has(name)) continue; // an attribute outside the stream has a buffer view of its own
            if (decodedOf_.count(accessor)) return; // decoded for an earlier node
            if (accessor < 0 || static_cast<std::size_t>(accessor) >= model_.accessors.size())
                fail(at + "/attributes/" + name, "accessor " + std::to_string(accessor) + " does not exist");
            if (!ids.Get(name).IsInt()) fail(where + "/attributes/" + name, "is not a Draco attribute id");
            const Accessor& a = model_.accessors[static_cast<std::size_t>(accessor)];
            const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
            if (components < 1 || components > 4) fail(pointer("accessors", static_cast<std::size_t>(accessor)), "has an unknown type");
            wanted.push_back({name, ids.Get(name).GetNumberAsInt(), components, a.count});
            accessors.push_back(accessor);
        }
        std::optional<std::size_t> indexCount;
        if (prim.indices >= 0) {
            if (static_cast<std::size_t>(prim.indices) >= model_.accessors.size())
                fail(at + "/indices", "accessor " + std::to_string(prim.indices) + " does not exist");
            indexCount = model_.accessors[static_cast<std::size_t>(prim.indices)].count;
        }
        const int viewIndex = e.Get("bufferView").GetNumberAsInt();
        const CheckedView compressed = bufferView(viewIndex, where + "/bufferView");
        DracoPrimitive decoded = decodeDracoPrimitive(compressed.bytes, compressed.view.byteLength, wanted, indexCount);
        if (!decoded.problem.empty()) fail(where, "buffer view " + std::to_string(viewIndex) + " " + decoded.problem);
        for (std::size_t i = 0; i < accessors.size(); ++i) {
            const std::vector<float>& values = decodedFloats_.emplace_back(std::move(decoded.attributes[i]));
            decodedOf_[accessors[i]] = View{reinterpret_cast<const unsigned char*>(values.data()), sizeof(float) * static_cast<std::size_t>(wanted[i].components),
                                            wanted[i].count, TINYGLTF_COMPONENT_TYPE_FLOAT, wanted[i].components, false};
        }
        if (indexCount) {
            const std::vector<std::uint32_t>& indices = decodedIndices_.emplace_back(std::move(decoded.indices));
            decodedOf_[prim.indices] = View{reinterpret_cast<const unsigned char*>(indices.data()), sizeof(std::uint32_t), indices.size(),
                                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, 1, false};
        }
    }

    std::vector<std::uint32_t> indices(int accessor, const std::string& where, std::size_t vertexCount) const {
        const View v = view(accessor, where);
        if (v.components != 1) fail(where, "accessor " + std::to_string(accessor) + " is not SCALAR");
        std::vector<std::uint32_t> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.data + v.stride * i;
            std::uint32_t index = 0;
            switch (v.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: index = p[0]; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t s;
                std::memcpy(&s, p, 2);
                index = s;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&index, p, 4); break;
            default: fail(where, "accessor " + std::to_string(accessor) + " is not of unsigned integers");
            }
            if (index >= vertexCount)
                fail(where, "index " + std::to_string(index) + " (element " + std::to_string(i) + ") is past the " +
                                std::to_string(vertexCount) + " vertices");
            out[i] = index;
        }
        return out;
    }

    const tinygltf::Model& model() const { return model_; }
    const std::string& file() const { return file_; }
    // As an OBJ's numbers are checked: NaN, an infinity or a value past a float's range (1e39)
    // would draw nothing and be exported as null or nan.
    [[noreturn]] void notFinite(const std::string& where, std::size_t element) const {
        fail(where, "element " + std::to_string(element) + " is not a finite number (NaN, an infinity or past a float's range)");
    }

private:
    const tinygltf::Model& model_;
    std::string file_;
    mutable std::deque<std::vector<unsigned char>> dense_; // the sparse accessors made dense (sparse()), read by views
    mutable std::unordered_map<int, const std::vector<unsigned char>*> denseOf_; // by accessor index
    mutable std::size_t denseBytes_ = 0; // what they hold together
    mutable std::deque<std::vector<float>> decodedFloats_;           // Draco's attributes (decodeDraco)
    mutable std::deque<std::vector<std::uint32_t>> decodedIndices_;  // and indices
    mutable std::unordered_map<int, View> decodedOf_;                // by accessor index, read first by view()
};

// A JSON number as a float; NaN where it is past a float's range (the cast would be undefined
// behaviour), so the finite checks after it refuse it.
float toFloat(double v) {
    return std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max()) ? static_cast<float>(v)
                                                                                 : std::numeric_limits<float>::quiet_NaN();
}

glm::mat4 nodeMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = toFloat(node.matrix[static_cast<std::size_t>(i)]);
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::vec3(toFloat(node.translation[0]), toFloat(node.translation[1]), toFloat(node.translation[2])));
    if (node.rotation.size() == 4)
        m *= glm::mat4_cast(glm::quat(toFloat(node.rotation[3]), toFloat(node.rotation[0]), toFloat(node.rotation[1]),
                                      toFloat(node.rotation[2])));
    if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(toFloat(node.scale[0]), toFloat(node.scale[1]), toFloat(node.scale[2])));
    return m;
}

// A light id ([A-Za-z0-9_-], 1 to 32 characters) from a glTF light's name, unique among `taken`.
std::string gltfLightId(const std::string& name, int index, const std::vector<Light>& taken) {
    std::string id;
    for (char c : name)
        if (id.size() < 28) id += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
    if (id.empty()) id = "light" + std::to_string(index);
    const auto used = [&](const std::string& candidate) {
        return std::any_of(taken.begin(), taken.end(), [&](const Light& l) { return l.id == candidate; });
    };
    if (!used(id)) return id;
    for (int k = 2;; ++k)
        if (std::string candidate = id + "_" + std::to_string(k); !used(candidate)) return candidate;
}

// Part names made unique by " (2)", " (3)", ...: each name remembers the next number to try, so
// n parts of one name cost n steps, not n^2 / 2 (70,000 same-named nodes took over a minute).
class UniqueNames {
public:
    std::string make(const std::string& name) {
        if (taken_.insert(name).second) return name;
        int& k = next_.try_emplace(name, 2).first->second;
        for (;; ++k)
            if (std::string candidate = name + " (" + std::to_string(k) + ")"; taken_.insert(candidate).second) {
                ++k;
                return candidate;
            }
    }

private:
    std::unordered_set<std::string> taken_;
    std::unordered_map<std::string, int> next_;
};

// The triangles of a primitive's index list in its mode: strips and fans become lists (every
// second strip triangle flipped so all keep the strip's winding).
std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& in, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        std::vector<std::uint32_t> out(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(in.size() - in.size() % 3));
        return out;
    }
    std::vector<std::uint32_t> out;
    for (std::size_t i = 2; i < in.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            if (i % 2 == 0) out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
            else out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});
        } else {
            out.insert(out.end(), {in[0], in[i - 1], in[i]});
        }
    }
    return out;
}

// The vertices the nodes under `roots` place, read from the accessors' counts (nothing decoded):
// a primitive with normals keeps its vertices, one without gets three per triangle corner (flat
// shading). Nodes reached twice or missing are counted once or not at all: MeshBuilder refuses them.
std::uint64_t placedVertices(const tinygltf::Model& model, const std::vector<int>& roots) {
    const auto count = [&](int accessor) -> std::uint64_t {
        return accessor >= 0 && static_cast<std::size_t>(accessor) < model.accessors.size() ? model.accessors[static_cast<std::size_t>(accessor)].count : 0;
    };
    std::uint64_t placed = 0;
    std::vector<bool> seen(model.nodes.size(), false);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        const int index = stack.back();
        stack.pop_back();
        if (index < 0 || static_cast<std::size_t>(index) >= model.nodes.size() || seen[static_cast<std::size_t>(index)]) continue;
        seen[static_cast<std::size_t>(index)] = true;
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
        if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) < model.meshes.size())
            for (const tinygltf::Primitive& p : model.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
                const auto position = p.attributes.find("POSITION");
                const std::uint64_t vertices = position == p.attributes.end() ? 0 : count(position->second);
                const std::uint64_t corners = p.indices >= 0 ? count(p.indices) : vertices;
                const bool list = p.mode < 0 || p.mode == TINYGLTF_MODE_TRIANGLES; // strips and fans: 3 per corner at most
                placed += p.attributes.count("NORMAL") ? vertices : list ? corners : 3 * corners;
            }
        stack.insert(stack.end(), node.children.begin(), node.children.end());
    }
    return placed;
}

class MeshBuilder {
public:
    MeshBuilder(const GltfReader& reader, GltfModel& out, const std::vector<std::string>& materialIds)
        : reader_(reader), out_(out), materialIds_(materialIds) {}

    void node(int index, const glm::mat4& parent, int depth) {
        const auto& nodes = reader_.model().nodes;
        const std::string at = pointer("nodes", static_cast<std::size_t>(std::max(index, 0)));
        if (index < 0 || static_cast<std::size_t>(index) >= nodes.size())
            reader_.fail(at, "node " + std::to_string(index) + " does not exist");
        // glTF's nodes form trees; a cycle or a node under two parents would be drawn forever.
        if (!visited_.insert(index).second) reader_.fail(at, "is reached twice: nodes must form trees");
        if (depth > 1000) reader_.fail(at, "lies more than 1000 nodes deep");
        const tinygltf::Node& n = nodes[static_cast<std::size_t>(index)];
        const glm::mat4 world = parent * nodeMatrix(n);
        for (int i = 0; i < 16; ++i)
            if (!std::isfinite(glm::value_ptr(world)[i]))
                reader_.fail(at, "its transform is not finite (NaN, an infinity or past a float's range in matrix, translation, "
                                 "rotation or scale, or their product with its parents')");
        if (n.mesh >= 0) mesh(n, index, world);
        if (const auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light"))
            light(it->second.Get("light").GetNumberAsInt(), world, at);
        for (int child : n.children) node(child, world, depth + 1);
    }

    void finish() {
        MeshData& mesh = out_.mesh;
        mesh.bounds = computeBounds(mesh.vertices);
        mesh.closedOutward = isClosedOutward(mesh);
        mesh.hasTexCoords = anyTexCoords_;
        if (mesh.hasTexCoords) mesh.tangents = computeTangents(mesh);
        // KHR_lights_punctual's intensities are photometric (candela, lux) and want an exposure
        // this editor has no place for: the lights keep their colours and relative strengths,
        // the brightest made 1.
        // Lights this program wrote carry their own ld and ls (extras.phong) and keep them.
        float brightest = 0.0f;
        for (std::size_t i = 0; i < out_.lights.size(); ++i)
            if (!ownIntensities_[i]) brightest = std::max({brightest, out_.lights[i].ld.r, out_.lights[i].ld.g, out_.lights[i].ld.b});
        if (brightest > 0.0f && std::isfinite(brightest))
            for (std::size_t i = 0; i < out_.lights.size(); ++i)
                if (!ownIntensities_[i]) out_.lights[i].ld = out_.lights[i].ls = out_.lights[i].ld / brightest;
    }

private:
    void mesh(const tinygltf::Node& node, int nodeIndex, const glm::mat4& world) {
        const auto& meshes = reader_.model().meshes;
        const std::string at = pointer("nodes", static_cast<std::size_t>(nodeIndex)) + "/mesh";
        if (static_cast<std::size_t>(node.mesh) >= meshes.size()) reader_.fail(at, "mesh " + std::to_string(node.mesh) + " does not exist");
        const tinygltf::Mesh& m = meshes[static_cast<std::size_t>(node.mesh)];
        const std::string nodeName = node.name.empty() ? "node" + std::to_string(nodeIndex) : node.name;
        const std::string meshName = m.name.empty() ? "mesh" + std::to_string(node.mesh) : m.name;
        for (std::size_t p = 0; p < m.primitives.size(); ++p)
            primitive(m.primitives[p], pointer("meshes", static_cast<std::size_t>(node.mesh)) + pointer("primitives", p),
                      // This program's export names a part's node and mesh alike: the name alone.
                      nodeName == meshName ? nodeName : nodeName + "/" + meshName, world);
    }

    // A primitive's vertex attributes, each checked to hold POSITION's count (a Draco primitive's
    // decoded first).
    struct PrimitiveAttributes {
        std::vector<glm::vec3> positions, normals;
        std::vector<glm::vec2> uvs, uvs1;
        std::vector<glm::vec4> colours;
    };
    PrimitiveAttributes readAttributes(const tinygltf::Primitive& prim, const std::string& at) {
        const auto attribute = [&](const char* key) {
            const auto it = prim.attributes.find(key);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const int positionAccessor = attribute("POSITION");
        if (positionAccessor < 0) reader_.fail(at + "/attributes", "has no POSITION");
        reader_.decodeDraco(prim, at);
        PrimitiveAttributes a;
        a.positions = reader_.vec3s(positionAccessor, at + "/attributes/POSITION");
        if (const int accessor = attribute("NORMAL"); accessor >= 0) {
            a.normals = reader_.vec3s(accessor, at + "/attributes/NORMAL");
            if (a.normals.size() != a.positions.size()) reader_.fail(at + "/attributes/NORMAL", "holds a different count than POSITION");
        }
        if (const int accessor = attribute("TEXCOORD_0"); accessor >= 0) {
            a.uvs = reader_.vec2s(accessor, at + "/attributes/TEXCOORD_0");
            if (a.uvs.size() != a.positions.size()) reader_.fail(at + "/attributes/TEXCOORD_0", "holds a different count than POSITION");
        }
        if (const int accessor = attribute("TEXCOORD_1"); accessor >= 0) {
            a.uvs1 = reader_.vec2s(accessor, at + "/attributes/TEXCOORD_1");
            if (a.uvs1.size() != a.positions.size()) reader_.fail(at + "/attributes/TEXCOORD_1", "holds a different count than POSITION");
        }
        if (const int accessor = attribute("COLOR_0"); accessor >= 0) {
            a.colours = reader_.colours(accessor, at + "/attributes/COLOR_0");
            if (a.colours.size() != a.positions.size()) reader_.fail(at + "/attributes/COLOR_0", "holds a different count than POSITION");
            // COLOR_0's alpha is part of the opacity under alphaMode BLEND and MASK; OPAQUE (and
            // no material, whose default is OPAQUE) ignores it, so the mesh keeps 1 there.
            const auto& materials = reader_.model().materials;
            const std::string* mode = prim.material >= 0 && static_cast<std::size_t>(prim.material) < materials.size()
                                          ? &materials[static_cast<std::size_t>(prim.material)].alphaMode
                                          : nullptr;
            const bool alphaCounts = mode && (*mode == "BLEND" || *mode == "MASK");
            if (!alphaCounts)
                for (glm::vec4& c : a.colours) c.a = 1.0f;
        }
        return a;
    }

    void primitive(const tinygltf::Primitive& prim, const std::string& at, const std::string& name, const glm::mat4& world) {
        const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++out_.skippedPrimitives;
            return;
        }
        const PrimitiveAttributes attributes = readAttributes(prim, at);
        const std::vector<glm::vec3>& positions = attributes.positions;
        const std::vector<glm::vec3>& normals = attributes.normals;
        const std::vector<glm::vec2>& uvs = attributes.uvs;
        const std::vector<glm::vec2>& uvs1 = attributes.uvs1; // the second set, which the maps naming texCoord 1 read
        const std::vector<glm::vec4>& colours = attributes.colours;
        std::vector<std::uint32_t> corners;
        if (prim.indices >= 0) {
            corners = reader_.indices(prim.indices, at + "/indices", positions.size());
        } else {
            corners.resize(positions.size());
            for (std::uint32_t i = 0; i < corners.size(); ++i) corners[i] = i;
        }
        std::vector<std::uint32_t> triangles = triangleList(corners, mode);
        if (triangles.empty()) return;

        const glm::mat3 normalMatrix = normalMatrixUpToScale(world);
        // A mirroring transform turns counter-clockwise triangles clockwise: swap them back (the
        // normal matrix's determinant has the transform's sign, and no overflow).
        const bool mirrored = glm::determinant(normalMatrix) < 0.0f;
        MeshData& mesh = out_.mesh;
        const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
        const auto place = [&](glm::vec3 p) { return glm::vec3(world * glm::vec4(p, 1.0f)); };
        const auto uvAt = [&](std::uint32_t i) {
            // glTF's v runs down the image, OBJ's (and this program's) up.
            return uvs.empty() ? glm::vec2(0.0f) : glm::vec2(uvs[i].x, 1.0f - uvs[i].y);
        };
        const auto unit = [](glm::vec3 n) {
            const float length = glm::length(n);
            return length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
        };
        const std::uint32_t firstIndex = static_cast<std::uint32_t>(mesh.indices.size());
        // The first primitive with colours gives every vertex before it white; every later
        // vertex gets its own or white, so the colours stay one per vertex.
        if (!colours.empty() && !anyColours_) mesh.colours.assign(mesh.vertices.size(), glm::vec4(1.0f));
        anyColours_ = anyColours_ || !colours.empty();
        const auto colourAt = [&](std::uint32_t i) { return colours.empty() ? glm::vec4(1.0f) : colours[i]; };
        const bool coloured = anyColours_;
        // The second texture coordinates likewise: a vertex without its own has its first set
        // there (MeshData::texCoords1), as a mesh without any has.
        if (!uvs1.empty() && !anySecondSet_) {
            mesh.texCoords1.reserve(mesh.vertices.size() + positions.size());
            for (const Vertex& v : mesh.vertices) mesh.texCoords1.push_back(v.uv);
        }
        anySecondSet_ = anySecondSet_ || !uvs1.empty();
        const auto uv1At = [&](std::uint32_t i) { return uvs1.empty() ? uvAt(i) : glm::vec2(uvs1[i].x, 1.0f - uvs1[i].y); };
        const bool twoSets = anySecondSet_;
        if (!normals.empty()) {
            for (std::size_t i = 0; i < positions.size(); ++i)
                mesh.vertices.push_back({place(positions[i]), unit(normalMatrix * normals[i]), uvAt(static_cast<std::uint32_t>(i))});
            if (coloured)
                for (std::size_t i = 0; i < positions.size(); ++i) mesh.colours.push_back(colourAt(static_cast<std::uint32_t>(i)));
            if (twoSets)
                for (std::size_t i = 0; i < positions.size(); ++i) mesh.texCoords1.push_back(uv1At(static_cast<std::uint32_t>(i)));
            for (std::size_t t = 0; t < triangles.size(); t += 3) {
                if (mirrored) std::swap(triangles[t + 1], triangles[t + 2]);
                for (int c = 0; c < 3; ++c) mesh.indices.push_back(first + triangles[t + static_cast<std::size_t>(c)]);
            }
        } else {
            // The specification's rule without normals: flat shading, one normal per triangle.
            for (std::size_t t = 0; t < triangles.size(); t += 3) {
                if (mirrored) std::swap(triangles[t + 1], triangles[t + 2]);
                const glm::vec3 a = place(positions[triangles[t]]), b = place(positions[triangles[t + 1]]),
                                c = place(positions[triangles[t + 2]]);
                const glm::vec3 normal = unit(glm::cross(b - a, c - a));
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t i = triangles[t + static_cast<std::size_t>(k)];
                    mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
                    mesh.vertices.push_back({k == 0 ? a : k == 1 ? b : c, normal, uvAt(i)});
                    if (coloured) mesh.colours.push_back(colourAt(i));
                    if (twoSets) mesh.texCoords1.push_back(uv1At(i));
                }
            }
        }
        anyTexCoords_ = anyTexCoords_ || !uvs.empty() || !uvs1.empty();
        const std::uint32_t count = static_cast<std::uint32_t>(mesh.indices.size()) - firstIndex;
        optimizeVertexCacheOrder(std::span(mesh.indices).subspan(firstIndex, count), mesh.vertices.size());
        std::string material;
        if (prim.material >= 0) {
            if (static_cast<std::size_t>(prim.material) >= materialIds_.size())
                reader_.fail(at + "/material", "material " + std::to_string(prim.material) + " does not exist");
            material = materialIds_[static_cast<std::size_t>(prim.material)];
        }
        mesh.parts.push_back({partNames_.make(name), material, firstIndex, count});
    }

    void light(int index, const glm::mat4& world, const std::string& at) {
        const auto& lights = reader_.model().lights;
        if (index < 0 || static_cast<std::size_t>(index) >= lights.size())
            reader_.fail(at + "/extensions/KHR_lights_punctual/light", "light " + std::to_string(index) + " does not exist");
        const tinygltf::Light& l = lights[static_cast<std::size_t>(index)];
        Light light(gltfLightId(l.name, index, out_.lights));
        if (l.type == "directional") light.kind = LightKind::Directional;
        else if (l.type == "spot") light.kind = LightKind::Spot;
        light.position = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        // Lights shine down their node's -Z.
        light.direction = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f));
        glm::vec3 colour(1.0f);
        if (l.color.size() == 3)
            colour = glm::vec3(toFloat(l.color[0]), toFloat(l.color[1]), toFloat(l.color[2]));
        const std::string lightAt = "/extensions/KHR_lights_punctual/lights/" + std::to_string(index);
        if (!std::isfinite(colour.r) || !std::isfinite(colour.g) || !std::isfinite(colour.b) || !std::isfinite(toFloat(l.intensity)) ||
            !std::isfinite(toFloat(l.spot.innerConeAngle) + toFloat(l.spot.outerConeAngle)))
            reader_.fail(lightAt, "its color, intensity or cone angles are not finite numbers");
        // Scaled in finish(), so the brightest light is 1.
        light.ld = light.ls = glm::max(colour * toFloat(l.intensity), 0.0f);
        bool own = false;
        if (l.extras.IsObject() && l.extras.Has("phong")) {
            const tinygltf::Value& p = l.extras.Get("phong");
            const std::optional<glm::vec3> ld = colourOf(p, "ld"), ls = colourOf(p, "ls");
            if (ld && ls) {
                light.ld = glm::max(*ld, 0.0f);
                light.ls = glm::max(*ls, 0.0f);
                own = true;
            }
        }
        if (light.kind == LightKind::Spot) {
            light.innerDeg = glm::degrees(toFloat(l.spot.innerConeAngle));
            light.outerDeg = glm::degrees(toFloat(l.spot.outerConeAngle));
        }
        if (!isValidLightId(light.id)) light.id = out_.lights.empty() ? "light" : "light" + std::to_string(out_.lights.size() + 1);
        if (out_.lights.size() < static_cast<std::size_t>(kMaxLights)) {
            out_.lights.push_back(light);
            ownIntensities_.push_back(own);
        }
    }

    const GltfReader& reader_;
    GltfModel& out_;
    const std::vector<std::string>& materialIds_;
    std::set<int> visited_;
    UniqueNames partNames_;
    std::vector<bool> ownIntensities_; // per light: its ld and ls came from extras.phong
    bool anyTexCoords_ = false;
    bool anyColours_ = false;   // a primitive so far had COLOR_0: MeshData::colours is one per vertex
    bool anySecondSet_ = false; // a primitive so far had TEXCOORD_1: MeshData::texCoords1 likewise
};

} // namespace

GltfModel loadGltf(const std::filesystem::path& path, Diagnostics* diagnostics, GltfWarnings warnings) {
    return parseGltf(readInputFile(path, InputKind::Gltf), path, diagnostics, warnings);
}

GltfModel parseGltf(const std::string& bytes, const std::filesystem::path& path, Diagnostics* diagnostics, GltfWarnings warnings) {
    Diagnostics* meshWarnings = warnings == GltfWarnings::Materials ? nullptr : diagnostics;
    const LoadedGltf loaded = readGltfBytes(bytes, path, meshWarnings);
    const GltfReader reader(loaded.model, path.string());
    GltfModel out;
    GltfMaterials materials = gltfMaterials(loaded.model, path, warnings == GltfWarnings::Mesh ? nullptr : diagnostics);
    out.materials = std::move(materials.byId);
    MeshBuilder builder(reader, out, materials.idOfIndex);
    const tinygltf::Model& model = loaded.model;
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const std::size_t scene = model.defaultScene >= 0 ? static_cast<std::size_t>(model.defaultScene) : 0;
        if (scene >= model.scenes.size()) reader.fail("/scene", "scene " + std::to_string(scene) + " does not exist");
        roots = model.scenes[scene].nodes;
    } else {
        // No scene: every node that is no other node's child is a root.
        std::set<int> children;
        for (const tinygltf::Node& n : model.nodes) children.insert(n.children.begin(), n.children.end());
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!children.count(static_cast<int>(i))) roots.push_back(static_cast<int>(i));
    }
    // Each node places its mesh's vertices anew: counted before any is copied, so 1,000 nodes
    // naming one 12 MB mesh are refused, not built (they needed 36 GB).
    if (const std::uint64_t placed = placedVertices(model, roots); placed > kMaxModelVertices)
        reader.fail("/nodes", "its nodes place " + std::to_string(placed) + " vertices (each node its mesh's): more than the " +
                                  std::to_string(kMaxModelVertices) + " a model may have");
    for (int root : roots) builder.node(root, glm::mat4(1.0f), 0);
    builder.finish();
    if (out.mesh.indices.empty()) throw InputError(located(path.string(), "holds no triangles"));
    if (out.skippedPrimitives > 0 && meshWarnings)
        meshWarnings->warn(located(path.string(), std::to_string(out.skippedPrimitives) +
                                                     " primitives of points or lines skipped: only triangles are drawn"));
    return out;
}

} // namespace phong
