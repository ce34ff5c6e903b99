#include "gltf_draco.h"

#include "glb_json.h"
#include "phong/core/diagnostics.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>
#include <nlohmann/json.hpp>

namespace phong {

DracoPrimitive decodeDracoPrimitive(const unsigned char* bytes, std::size_t size, const std::vector<DracoAttribute>& wanted,
                                    std::optional<std::size_t> indexCount) {
    DracoPrimitive out;
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes), size);
    const draco::StatusOr<draco::EncodedGeometryType> kind = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!kind.ok()) {
        out.problem = "is not a Draco stream (" + kind.status().error_msg_string() + ")";
        return out;
    }
    if (kind.value() != draco::TRIANGULAR_MESH) {
        out.problem = "holds a Draco point cloud, not a triangle mesh";
        return out;
    }
    draco::Decoder decoder;
    draco::StatusOr<std::unique_ptr<draco::Mesh>> decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok() || !decoded.value()) {
        out.problem = "does not decode as a Draco mesh (" + decoded.status().error_msg_string() + ")";
        return out;
    }
    const draco::Mesh& mesh = *decoded.value();
    const std::size_t points = mesh.num_points();
    for (const DracoAttribute& w : wanted) {
        const draco::PointAttribute* attribute = w.uniqueId >= 0 ? mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(w.uniqueId)) : nullptr;
        if (!attribute) {
            out.problem = "has no attribute " + std::to_string(w.uniqueId) + " (" + w.name + ")";
            return out;
        }
        if (points != w.count) {
            out.problem = "decodes to " + std::to_string(points) + " points, but " + w.name + "'s accessor holds " +
                          std::to_string(w.count);
            return out;
        }
        if (attribute->num_components() < w.components) {
            out.problem = "gives " + w.name + " " + std::to_string(attribute->num_components()) + " components, its accessor " +
                          std::to_string(w.components);
            return out;
        }
        std::vector<float>& values = out.attributes.emplace_back(points * static_cast<std::size_t>(w.components));
        for (std::size_t p = 0; p < points; ++p) {
            const draco::AttributeValueIndex value = attribute->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(p)));
            if (!attribute->ConvertValue<float>(value, static_cast<std::int8_t>(w.components), values.data() + p * static_cast<std::size_t>(w.components))) {
                out.problem = "holds a value of " + w.name + " that cannot be read as a number";
                return out;
            }
        }
    }
    const std::size_t corners = 3 * static_cast<std::size_t>(mesh.num_faces());
    if (indexCount && *indexCount != corners) {
        out.problem = "decodes to " + std::to_string(mesh.num_faces()) + " triangles (" + std::to_string(corners) +
                      " indices), but the indices' accessor holds " + std::to_string(*indexCount);
        return out;
    }
    out.indices.reserve(corners);
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
        for (const draco::PointIndex& p : mesh.face(f)) out.indices.push_back(p.value());
    return out;
}

std::optional<std::string> withDracoIndexViews(const std::string& bytes, bool binary, const std::string& jsonText,
                                               const std::string& file) {
    constexpr const char* kExtension = "KHR_draco_mesh_compression";
    if (jsonText.find(kExtension) == std::string::npos) return std::nullopt;
    nlohmann::json doc = nlohmann::json::parse(jsonText, nullptr, false);
    if (doc.is_discarded() || !doc.is_object() || !doc.contains("meshes") || !doc["meshes"].is_array() || !doc.contains("accessors") ||
        !doc["accessors"].is_array() || !doc.contains("bufferViews") || !doc["bufferViews"].is_array())
        return std::nullopt; // tinygltf says what is wrong
    nlohmann::json& accessors = doc["accessors"];
    const std::size_t views = doc["bufferViews"].size();
    bool changed = false;
    for (std::size_t m = 0; m < doc["meshes"].size(); ++m) {
        nlohmann::json& mesh = doc["meshes"][m];
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
            nlohmann::json& primitive = mesh["primitives"][p];
            if (!primitive.is_object() || !primitive.contains("indices") || !primitive["indices"].is_number_unsigned() ||
                !primitive.contains("extensions") || !primitive["extensions"].is_object() || !primitive["extensions"].contains(kExtension))
                continue;
            const nlohmann::json& extension = primitive["extensions"][kExtension];
            const std::size_t indices = primitive["indices"].get<std::size_t>();
            if (!extension.is_object() || !extension.contains("bufferView") || !extension["bufferView"].is_number_unsigned() ||
                extension["bufferView"].get<std::size_t>() >= views)
                throw InputError(located(file, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p) + "/extensions/" +
                                                   kExtension + "/bufferView: is missing or not a buffer view's index"));
            if (indices >= accessors.size() || !accessors[indices].is_object() || accessors[indices].contains("bufferView")) continue;
            accessors[indices]["bufferView"] = extension["bufferView"];
            changed = true;
        }
    }
    if (!changed) return std::nullopt;
    return withJsonReplaced(bytes, binary, doc.dump());
}

} // namespace phong
