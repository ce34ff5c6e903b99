// The scene as glTF 2.0 (docs/file-formats.md, "glTF export"): one node per part under a node
// holding the model's transform, the materials by gltf_materials.h's conversion, the lights as
// KHR_lights_punctual, the camera. Written with nlohmann::json so every field is one chosen here;
// the Khronos glTF-Validator checks the output in the test command (tests/js).
#include "phong/core/atomic_file.h"
#include "phong/core/gltf.h"
#include "phong/core/gltf_materials.h"
#include "phong/core/input_file.h"
#include "phong/core/scene_inputs.h"
#include "phong/core/scene_json.h"
#include "phong/core/texture_image.h"
#include "phong/core/texture_map.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <cctype>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string_view>

namespace phong {
namespace {

// A relative path as a URI reference: every byte but ALPHA, DIGIT, "-._~" and "/" as %XX
// (RFC 3986), so "pct%41.bin" is written "pct%2541.bin" and read back as itself.
std::string percentEncoded(std::string_view text) {
    std::string uri;
    for (const unsigned char c : text) {
        if (std::isalnum(c) || std::strchr("-._~/", c)) {
            uri += static_cast<char>(c);
        } else {
            static constexpr char kHex[] = "0123456789ABCDEF";
            uri += '%';
            uri += kHex[c >> 4];
            uri += kHex[c & 15];
        }
    }
    return uri;
}

using Json = nlohmann::json;

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kClampToEdge = 33071, kRepeat = 10497, kLinear = 9729, kLinearMipmapLinear = 9987;

Json vec(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }

// glTF's JSON holds finite numbers only (nlohmann writes the shortest text that reads back exactly).
float clean(float v) { return std::isfinite(v) ? v : 0.0f; }

class Writer {
public:
    Writer(GltfContainer container, std::filesystem::path outputFolder)
        : container_(container), outputFolder_(std::move(outputFolder)) {}

    // Appends bytes to the binary buffer as a buffer view (4-byte aligned); returns its index.
    int bufferView(const void* data, std::size_t bytes, int target) {
        while (bin_.size() % 4) bin_.push_back('\0');
        Json view{{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
        if (target) view["target"] = target;
        bin_.append(static_cast<const char*>(data), bytes);
        views_.push_back(std::move(view));
        return static_cast<int>(views_.size() - 1);
    }

    int accessor(int view, int componentType, std::size_t count, const char* type, Json min = nullptr, Json max = nullptr) {
        Json a{{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
        if (!min.is_null()) a["min"] = std::move(min);
        if (!max.is_null()) a["max"] = std::move(max);
        accessors_.push_back(std::move(a));
        return static_cast<int>(accessors_.size() - 1);
    }

    // The texture for `map`'s image (one image per path, one texture per path and sampler), or -1
    // with a note when the image cannot be read. A .gltf names PNG and JPEG files by their uri;
    // the rest goes into the binary buffer: a .glb's images, those inside the source glTF file,
    // and other kinds (TGA, BMP, GIF, ...) encoded as PNG, the only images glTF holds besides JPEG.
    int texture(const TextureMap& map, const std::string& where) {
        const std::string key = map.path + (map.clamp ? "#clamp" : "#repeat");
        if (const auto it = textures_.find(key); it != textures_.end()) return it->second;
        int image = -1;
        if (const auto it = images_.find(map.path); it != images_.end()) {
            image = it->second;
        } else {
            const std::string extension = lowerExtension(map.path);
            const bool byUri = container_ != GltfContainer::Binary && !gltfImageReference(map.path) &&
                               (extension == ".png" || extension == ".jpg" || extension == ".jpeg");
            Json entry;
            if (byUri) {
                entry = Json{{"uri", uriFor(map.path)}};
            } else {
                WebImage web;
                try {
                    web = webImage(map.path);
                } catch (const InputError& e) {
                    note(where + ": left out, its image cannot be read (" + e.what() + ")");
                    return -1;
                }
                if (web.converted) note(where + ": " + map.path + " written as PNG (glTF holds PNG and JPEG images only)");
                entry = Json{{"bufferView", bufferView(web.bytes.data(), web.bytes.size(), 0)}, {"mimeType", web.mimeType}};
            }
            imageList_.push_back(std::move(entry));
            image = static_cast<int>(imageList_.size() - 1);
            images_.emplace(map.path, image);
        }
        textureList_.push_back(Json{{"source", image}, {"sampler", samplerFor(map.clamp)}});
        const int index = static_cast<int>(textureList_.size() - 1);
        textures_.emplace(key, index);
        return index;
    }

    // A textureInfo for `map`, with KHR_texture_transform when it is scaled or offset.
    Json textureInfo(const TextureMap& map, int texture) {
        Json info{{"index", texture}};
        if (map.texCoord != 0) info["texCoord"] = map.texCoord;
        if (map.scale != glm::vec2(1.0f) || map.offset != glm::vec2(0.0f) || map.rotationDeg != 0.0f) {
            // The inverse of import's conversion (v up here, down in glTF).
            const float rotation = glm::radians(map.rotationDeg);
            const glm::vec2 offset(map.offset.x - std::sin(rotation) * map.scale.y,
                                   1.0f - map.offset.y - std::cos(rotation) * map.scale.y);
            info["extensions"]["KHR_texture_transform"] = Json{{"offset", {clean(offset.x), clean(offset.y)}},
                                                               {"scale", {clean(map.scale.x), clean(map.scale.y)}}};
            if (rotation != 0.0f) info["extensions"]["KHR_texture_transform"]["rotation"] = clean(rotation);
            used("KHR_texture_transform");
        }
        return info;
    }

    void note(const std::string& text) {
        if (noted_.insert(text).second) notes_.push_back(text);
    }
    void used(const std::string& extension) { extensions_.insert(extension); }

    std::string& bin() { return bin_; }
    std::vector<std::string>& notes() { return notes_; }
    Json views() const { return views_; }
    Json accessors() const { return accessors_; }
    void finish(Json& doc) const {
        if (!imageList_.empty()) doc["images"] = imageList_;
        if (!textureList_.empty()) doc["textures"] = textureList_;
        if (!samplerList_.empty()) doc["samplers"] = samplerList_;
        if (!extensions_.empty()) doc["extensionsUsed"] = Json(std::vector<std::string>(extensions_.begin(), extensions_.end()));
    }

private:
    int samplerFor(bool clamp) {
        int& index = clamp ? clampSampler_ : repeatSampler_;
        if (index < 0) {
            const int wrap = clamp ? kClampToEdge : kRepeat;
            samplerList_.push_back(Json{{"magFilter", kLinear}, {"minFilter", kLinearMipmapLinear}, {"wrapS", wrap}, {"wrapT", wrap}});
            index = static_cast<int>(samplerList_.size() - 1);
        }
        return index;
    }

    // A relative URI from the output's folder, percent-encoded where a URI needs it.
    std::string uriFor(const std::string& path) const {
        const std::filesystem::path relative = std::filesystem::path(path).lexically_relative(outputFolder_);
        return percentEncoded((relative.empty() ? std::filesystem::path(path) : relative).generic_string());
    }

    GltfContainer container_;
    std::filesystem::path outputFolder_;
    std::string bin_;
    Json views_ = Json::array(), accessors_ = Json::array();
    Json imageList_ = Json::array(), textureList_ = Json::array(), samplerList_ = Json::array();
    std::map<std::string, int> images_, textures_;
    int clampSampler_ = -1, repeatSampler_ = -1;
    std::set<std::string> extensions_;
    std::vector<std::string> notes_;
    std::set<std::string> noted_;
};

Json materialJson(const std::string& id, const Material& m, Writer& writer) {
    const PbrMaterial pbr = pbrFromPhong(m);
    Json material{{"name", id},
                  {"pbrMetallicRoughness",
                   {{"baseColorFactor", {clean(pbr.baseColor.r), clean(pbr.baseColor.g), clean(pbr.baseColor.b), clean(pbr.baseColor.a)}},
                    {"metallicFactor", 0.0},
                    {"roughnessFactor", clean(pbr.roughness)}}},
                  {"extensions",
                   {{"KHR_materials_specular",
                     {{"specularFactor", clean(pbr.specular)}, {"specularColorFactor", vec(pbr.specularColor)}}}}}};
    writer.used("KHR_materials_specular");
    // The material's own values, which this program's import prefers: equation (7)'s terms come
    // back exactly, the ambient ones included, while other readers use the PBR values above.
    material["extras"]["phong"] = Json{{"Oa", vec(m.Oa)}, {"Od", vec(m.Od)}, {"Os", vec(m.Os)}, {"ka", m.ka},
                                       {"kd", m.kd},       {"ks", m.ks},       {"n", m.n},         {"d", m.d}};
    // map_d reading the base colour texture's alpha, as import makes it of BLEND and MASK, is that
    // alpha again: the texture goes out as baseColorTexture and the material is BLEND, or MASK
    // with an alpha cutoff.
    const bool baseAlpha = opacityIsDiffuseAlpha(m);
    if (m.alphaCutoff > 0.0f) {
        material["alphaMode"] = "MASK";
        material["alphaCutoff"] = clean(m.alphaCutoff);
    } else if (pbr.blended || baseAlpha) {
        material["alphaMode"] = "BLEND";
    }
    // Emission: factors in [0,1], anything brighter as KHR_materials_emissive_strength.
    const float emissionPeak = std::max({m.Ke.r, m.Ke.g, m.Ke.b});
    if (emissionPeak > 0.0f || m.maps[MapSlot::Emission]) {
        const float strength = std::max(emissionPeak, 1.0f);
        material["emissiveFactor"] = vec(m.Ke / strength);
        if (strength > 1.0f) {
            material["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", clean(strength)}};
            writer.used("KHR_materials_emissive_strength");
        }
    }
    if (m.unlit) {
        material["extensions"]["KHR_materials_unlit"] = Json::object();
        writer.used("KHR_materials_unlit");
    }
    // Parts are drawn from both sides here.
    material["doubleSided"] = true;
    if (glm::any(glm::greaterThan(glm::abs(m.ka * m.Oa - m.kd * m.Od), glm::vec3(1e-4f))))
        writer.note("material " + quote(id) + ": ambient ka Oa kept only in extras.phong (glTF has no ambient term; other "
                                              "programs' ambient light sees the base colour)");
    const std::string where = "material " + quote(id);
    // map_Pm and map_Pr reading B and G of one image, as a glTF import makes them, are its
    // metallicRoughnessTexture again, their gains the factors (the base colour is kd Od).
    const std::optional<TextureMap>& metalness = m.maps[MapSlot::Metalness];
    const std::optional<TextureMap>& roughness = m.maps[MapSlot::Roughness];
    const bool metalRoughness = metalness && roughness && metalness->channel == MapChannel::Blue &&
                                roughness->channel == MapChannel::Green && metalness->base == 0.0f && roughness->base == 0.0f &&
                                sameImageAndPlace(*metalness, *roughness);
    if (metalRoughness) {
        if (const int texture = writer.texture(*metalness, where + " map_Pm and map_Pr"); texture >= 0) {
            Json& pbrJson = material["pbrMetallicRoughness"];
            pbrJson["metallicRoughnessTexture"] = writer.textureInfo(*metalness, texture);
            pbrJson["metallicFactor"] = clean(metalness->gain);
            pbrJson["roughnessFactor"] = clean(roughness->gain);
        }
    }
    for (const MapSlotInfo& slot : kMapSlots) {
        const std::optional<TextureMap>& map = m.maps[slot.slot];
        if (!map) continue;
        if (metalRoughness && (slot.slot == MapSlot::Metalness || slot.slot == MapSlot::Roughness)) continue;
        if (baseAlpha && slot.slot == MapSlot::Dissolve) continue;
        const std::string mapWhere = where + " " + std::string(slot.key);
        // An occlusion map of glTF's form (R, 1 + strength (R - 1)) is its occlusionTexture again.
        if (slot.slot == MapSlot::Occlusion && map->channel == MapChannel::Red && std::abs(map->base + map->gain - 1.0f) < 1e-6f) {
            const int texture = writer.texture(*map, mapWhere);
            if (texture < 0) continue;
            Json info = writer.textureInfo(*map, texture);
            info["strength"] = clean(map->gain);
            material["occlusionTexture"] = std::move(info);
            continue;
        }
        if (slot.slot != MapSlot::Diffuse && slot.slot != MapSlot::Specular && slot.slot != MapSlot::Normal &&
            slot.slot != MapSlot::Emission) {
            writer.note(mapWhere + ": left out (glTF has no " + std::string(slot.label) + " map" +
                        (slot.slot == MapSlot::Metalness || slot.slot == MapSlot::Roughness
                             ? " apart from a metallicRoughnessTexture, whose B and G map_Pm and map_Pr read)"
                             : ")"));
            continue;
        }
        // map_Ks reading its alpha is glTF's specularTexture (what import makes of one).
        const bool specularAlpha = slot.slot == MapSlot::Specular && map->channel == MapChannel::Matte;
        if ((map->channel != MapChannel::Default && !specularAlpha) || map->base != 0.0f || map->gain != 1.0f)
            writer.note(mapWhere + ": -imfchan and -mm left out");
        const int texture = writer.texture(*map, mapWhere);
        if (texture < 0) continue;
        Json info = writer.textureInfo(*map, texture);
        if (slot.slot == MapSlot::Diffuse) material["pbrMetallicRoughness"]["baseColorTexture"] = std::move(info);
        else if (slot.slot == MapSlot::Specular)
            material["extensions"]["KHR_materials_specular"][specularAlpha ? "specularTexture" : "specularColorTexture"] = std::move(info);
        else if (slot.slot == MapSlot::Emission) material["emissiveTexture"] = std::move(info);
        else material["normalTexture"] = std::move(info);
    }
    return material;
}

// A node's rotation that turns -Z (where glTF's lights and cameras look) to `direction`.
glm::quat lookRotation(glm::vec3 direction) {
    const glm::vec3 from(0.0f, 0.0f, -1.0f), to = unitDirection(direction);
    const float c = glm::dot(from, to);
    if (c < -0.999999f) return glm::quat(0.0f, 0.0f, 1.0f, 0.0f); // half a turn about Y
    const glm::vec3 axis = glm::cross(from, to);
    return glm::normalize(glm::quat(1.0f + c, axis.x, axis.y, axis.z));
}

Json rotationJson(glm::quat q) { return Json::array({clean(q.x), clean(q.y), clean(q.z), clean(q.w)}); }

} // namespace

// One part as a triangle primitive of its own vertices (so every reader sees a self-contained
// primitive: one that shares a whole model's accessors is merged away by some, assimp's
// instancing among them): POSITION with its bounds, NORMAL, the texture coordinates and vertex
// colours the model has, 32-bit indices. The caller gives it its material.
Json primitiveJson(const MeshData& mesh, const MeshPart& part, Writer& writer) {
    std::vector<std::uint32_t> local(part.indexCount);
    std::vector<std::uint32_t> order; // the mesh vertices this part uses, in first-use order
    std::map<std::uint32_t, std::uint32_t> seen;
    for (std::uint32_t i = 0; i < part.indexCount; ++i) {
        const std::uint32_t v = mesh.indices[part.firstIndex + i];
        const auto [it, inserted] = seen.try_emplace(v, static_cast<std::uint32_t>(order.size()));
        if (inserted) order.push_back(v);
        local[i] = it->second;
    }
    const std::size_t count = order.size();
    std::vector<float> positions(3 * count), normals(3 * count), uvs(2 * count);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (std::size_t i = 0; i < count; ++i) {
        const Vertex& v = mesh.vertices[order[i]];
        std::memcpy(&positions[3 * i], &v.position, 12);
        std::memcpy(&normals[3 * i], &v.normal, 12);
        uvs[2 * i] = v.uv.x;
        uvs[2 * i + 1] = 1.0f - v.uv.y; // glTF's v runs down the image
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    Json attributes{{"POSITION", writer.accessor(writer.bufferView(positions.data(), positions.size() * 4, kArrayBuffer),
                                                 kFloat, count, "VEC3", vec(lo), vec(hi))},
                    {"NORMAL", writer.accessor(writer.bufferView(normals.data(), normals.size() * 4, kArrayBuffer), kFloat,
                                               count, "VEC3")}};
    if (mesh.hasTexCoords)
        attributes["TEXCOORD_0"] =
            writer.accessor(writer.bufferView(uvs.data(), uvs.size() * 4, kArrayBuffer), kFloat, count, "VEC2");
    if (mesh.texCoords1.size() == mesh.vertices.size() && !mesh.texCoords1.empty()) {
        std::vector<float> uvs1(2 * count);
        for (std::size_t i = 0; i < count; ++i) {
            uvs1[2 * i] = mesh.texCoords1[order[i]].x;
            uvs1[2 * i + 1] = 1.0f - mesh.texCoords1[order[i]].y;
        }
        attributes["TEXCOORD_1"] =
            writer.accessor(writer.bufferView(uvs1.data(), uvs1.size() * 4, kArrayBuffer), kFloat, count, "VEC2");
    }
    if (mesh.colours.size() == mesh.vertices.size() && !mesh.colours.empty()) {
        std::vector<float> colours(4 * count);
        for (std::size_t i = 0; i < count; ++i) std::memcpy(&colours[4 * i], &mesh.colours[order[i]], 16);
        attributes["COLOR_0"] =
            writer.accessor(writer.bufferView(colours.data(), colours.size() * 4, kArrayBuffer), kFloat, count, "VEC4");
    }
    const int indices = writer.accessor(writer.bufferView(local.data(), local.size() * 4ull, kElementArrayBuffer),
                                        kUnsignedInt, part.indexCount, "SCALAR");
    return Json{{"attributes", attributes}, {"indices", indices}, {"mode", 4}};
}

// A light as KHR_lights_punctual has it: glTF's one colour (ld normalised, its peak the
// intensity), a spot's cones; ld and ls as they are in extras.phong for this program's import.
Json lightJson(const Light& light, Writer& writer) {
    const float strength = std::max({light.ld.r, light.ld.g, light.ld.b});
    Json l{{"name", light.id},
           {"type", light.kind == LightKind::Directional ? "directional" : light.kind == LightKind::Spot ? "spot" : "point"},
           {"color", vec(strength > 0.0f ? light.ld / strength : glm::vec3(1.0f))},
           {"intensity", clean(strength)}};
    // ld and ls as they are, for this program's import (other readers see one colour, ld's).
    l["extras"]["phong"] = Json{{"ld", vec(light.ld)}, {"ls", vec(light.ls)}};
    if (light.ls != light.ld)
        writer.note("light " + quote(light.id) + ": its specular colour ls kept only in extras.phong (glTF lights have one colour, ld's)");
    if (light.kind == LightKind::Spot) {
        const float outer = std::clamp(glm::radians(std::max(light.outerDeg, light.innerDeg)), 1e-3f, glm::half_pi<float>());
        const float inner = std::clamp(glm::radians(light.innerDeg), 0.0f, outer * 0.999f);
        l["spot"] = Json{{"innerConeAngle", clean(inner)}, {"outerConeAngle", clean(outer)}};
    }
    return l;
}

// The camera: glTF's looks down its node's -Z with +Y up, as a view matrix's inverse places it.
Json cameraJson(const Camera& camera) {
    return Json{{"type", "perspective"},
                {"perspective",
                 {{"yfov", clean(glm::radians(camera.fovYDeg))}, {"znear", clean(camera.near)}, {"zfar", clean(camera.far)}}}};
}

Json cameraNodeJson(const Camera& camera) {
    const glm::mat4 cameraToWorld = glm::inverse(glm::lookAt(camera.eye, camera.target, camera.safeUp()));
    return Json{{"name", "camera"},
                {"camera", 0},
                {"translation", vec(camera.eye)},
                {"rotation", rotationJson(glm::normalize(glm::quat_cast(glm::mat3(cameraToWorld))))}};
}

GltfExport exportGltf(const Scene& scene, const MeshData& mesh, GltfContainer container, const std::string& binName,
                      const std::filesystem::path& outputFolder) {
    Writer writer(container, outputFolder);
    Json doc{{"asset", {{"version", "2.0"}, {"generator", "phong-editor"}}}};

    // Materials, in the scene's id order, as the parts use them.
    std::map<std::string, int> materialIndex;
    Json materials = Json::array();
    const auto materialFor = [&](const std::string& id) {
        if (const auto it = materialIndex.find(id); it != materialIndex.end()) return it->second;
        materials.push_back(materialJson(id, scene.material(id), writer));
        return materialIndex[id] = static_cast<int>(materials.size() - 1);
    };

    Json meshes = Json::array(), nodes = Json::array();
    Json modelChildren = Json::array();
    for (const MeshPart& part : mesh.parts) {
        if (part.indexCount == 0) continue;
        Json primitive = primitiveJson(mesh, part, writer);
        const int material = materialFor(scene.materialIdForPart(part.name, part.material));
        primitive["material"] = material;
        // Vertex alphas below 1 are part of the opacity here; glTF reads COLOR_0's alpha under
        // BLEND (and MASK) only.
        Json& materialJson = materials[static_cast<std::size_t>(material)];
        if (!materialJson.contains("alphaMode") && hasTranslucentVertices(mesh, part)) materialJson["alphaMode"] = "BLEND";
        meshes.push_back(Json{{"name", part.name}, {"primitives", {std::move(primitive)}}});
        // Import names a part after its node and mesh, the two the same here, so names come back.
        nodes.push_back(Json{{"name", part.name}, {"mesh", meshes.size() - 1}});
        modelChildren.push_back(nodes.size() - 1);
    }
    // The model's node carries what the scene draws it with: its transform after the
    // normalisation into the unit sphere.
    const glm::mat4 model = scene.transform.matrix() * modelNormalization(scene.model, mesh.bounds);
    Json modelNode{{"name", "model"}, {"children", modelChildren}};
    if (model != glm::mat4(1.0f)) {
        Json m = Json::array();
        for (int i = 0; i < 16; ++i) m.push_back(clean(glm::value_ptr(model)[i]));
        modelNode["matrix"] = std::move(m);
    }
    nodes.push_back(std::move(modelNode));
    Json roots = Json::array({nodes.size() - 1});

    doc["cameras"] = Json::array({cameraJson(scene.camera)});
    Json cameraNode = cameraNodeJson(scene.camera);
    Json cameraChildren = Json::array();

    // Lights: a headlight is a child of the camera's node, as it moves with the view.
    Json lights = Json::array();
    for (const Light& light : scene.lights) {
        if (!light.enabled) {
            writer.note("light " + quote(light.id) + ": left out, it is off");
            continue;
        }
        lights.push_back(lightJson(light, writer));
        Json node{{"name", light.id}, {"extensions", {{"KHR_lights_punctual", {{"light", lights.size() - 1}}}}}};
        if (light.kind != LightKind::Directional) node["translation"] = vec(light.position);
        if (light.kind != LightKind::Point) node["rotation"] = rotationJson(lookRotation(light.direction));
        nodes.push_back(std::move(node));
        (light.headlight ? cameraChildren : roots).push_back(nodes.size() - 1);
    }
    if (!cameraChildren.empty()) cameraNode["children"] = cameraChildren;
    nodes.push_back(std::move(cameraNode));
    roots.push_back(nodes.size() - 1);
    if (!lights.empty()) {
        doc["extensions"]["KHR_lights_punctual"]["lights"] = std::move(lights);
        writer.used("KHR_lights_punctual");
        if (scene.attenuation.mode != AttenuationMode::None)
            writer.note("the scene's attenuation left out (glTF's point and spot lights fall off as 1/d^2)");
    }

    doc["scene"] = 0;
    Json sceneNode{{"nodes", roots}};
    // What glTF has no place for and a viewer of this program's files would want: the display and
    // the environment (its file relative to the export, as a session keeps it). Not read back on
    // import: opening a model keeps the user's own lighting and display (docs/editor.md, File > New).
    sceneNode["extras"]["phong"] = Json{{"environment", toJson(scene.environment, outputFolder)},
                                        {"exposure", scene.exposure},
                                        {"tone_map", std::string(toString(scene.toneMap))},
                                        {"output", std::string(toString(scene.output))}};
    doc["scenes"] = Json::array({std::move(sceneNode)});
    doc["nodes"] = std::move(nodes);
    doc["meshes"] = std::move(meshes);
    if (!materials.empty()) doc["materials"] = std::move(materials);
    doc["accessors"] = writer.accessors();
    doc["bufferViews"] = writer.views();
    writer.finish(doc);
    while (writer.bin().size() % 4) writer.bin().push_back('\0');
    Json buffer{{"byteLength", writer.bin().size()}};
    if (container == GltfContainer::Separate) buffer["uri"] = percentEncoded(binName);
    doc["buffers"] = Json::array({buffer});
    return GltfExport{doc.dump(container == GltfContainer::Separate ? 1 : -1), std::move(writer.bin()), std::move(writer.notes())};
}

std::string glbBytes(const GltfExport& exported) {
    std::string json = exported.json;
    while (json.size() % 4) json.push_back(' ');
    const auto u32 = [](std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); };
    std::string glb;
    u32(glb, 0x46546C67u); // "glTF"
    u32(glb, 2);
    u32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + exported.bin.size()));
    u32(glb, static_cast<std::uint32_t>(json.size()));
    u32(glb, 0x4E4F534Au); // "JSON"
    glb += json;
    u32(glb, static_cast<std::uint32_t>(exported.bin.size()));
    u32(glb, 0x004E4942u); // "BIN"
    glb += exported.bin;
    return glb;
}

std::vector<std::string> writeGltf(const Scene& scene, const MeshData& mesh, const std::filesystem::path& path) {
    const bool binary = lowerExtension(path) == ".glb";
    const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
    const std::filesystem::path bin = std::filesystem::path(path).replace_extension(".bin");
    // Neither file may replace one the scene is drawn from (the model's own .bin, its images).
    const std::filesystem::path outputs[] = {path, bin};
    refuseOverwritingSceneInputs(std::span(outputs, binary ? 1 : 2), scene);
    GltfExport out = exportGltf(scene, mesh, binary ? GltfContainer::Binary : GltfContainer::Separate, bin.filename().string(), folder);
    if (!binary) {
        // Both or neither: the .bin first, then the .gltf that names it.
        const FileContents files[] = {{bin, out.bin}, {path, out.json}};
        writeFilesTogether(files);
        return out.notes;
    }
    writeFileAtomically(path, glbBytes(out));
    return out.notes;
}

} // namespace phong
