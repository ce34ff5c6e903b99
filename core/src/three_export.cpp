#include "phong/core/three_export.h"

#include "phong/core/diagnostics.h"
#include "phong/core/reference.h"
#include "phong/core/texture_image.h"
#include "phong/core/texture_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>

namespace phong {
namespace {

// A linear colour as three's hex: sRGB-encoded, 8 bits a channel.
std::uint32_t srgbHex(glm::vec3 linear) {
    const glm::vec3 e = encodeOutput(OutputEncoding::Srgb, linear);
    const auto byte = [](float c) { return static_cast<std::uint32_t>(std::lround(c * 255.0f)); };
    return byte(e.r) << 16 | byte(e.g) << 8 | byte(e.b);
}

// A UUID in three's textual form, derived from `seed` so the same material exports the same file.
std::string uuidOf(const std::string& seed) {
    std::uint64_t a = std::hash<std::string>{}(seed), b = std::hash<std::string>{}(seed + "#");
    char text[40];
    std::snprintf(text, sizeof text, "%08X-%04X-4%03X-8%03X-%012llX", static_cast<unsigned>(a >> 32),
                  static_cast<unsigned>(a >> 16) & 0xFFFFu, static_cast<unsigned>(a) & 0xFFFu,
                  static_cast<unsigned>(b >> 48) & 0xFFFu, static_cast<unsigned long long>(b & 0xFFFFFFFFFFFFull));
    return text;
}

// RFC 4648 base64, padded: a data URL's payload.
std::string base64(std::string_view bytes) {
    static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t group = 0;
        for (std::size_t k = 0; k < 3; ++k)
            group = group << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(group >> (18 - 6 * k)) & 63u] : '=';
    }
    return out;
}

// The image's url as three's own toJSON writes it, a data URL of the encoded image (PNG or JPEG,
// what browsers and three's loaders all read; other kinds encoded as PNG), so that the file loads
// anywhere; the path itself, with a note, when the image cannot be read.
std::string imageUrl(const std::string& path, const std::string& key, std::vector<std::string>& notes) {
    WebImage web;
    try {
        web = webImage(path);
    } catch (const InputError& e) {
        notes.push_back(key + ": its image cannot be read (" + std::string(e.what()) + "): its url is the path");
        return path;
    }
    if (web.converted) notes.push_back(key + ": " + quote(path, 200) + " written as PNG (browsers read PNG and JPEG)");
    return "data:" + web.mimeType + ";base64," + base64(web.bytes);
}

} // namespace

ThreeExport materialToThreeJson(const Material& m) {
    ThreeExport out;
    Json& j = out.json;
    j["metadata"] = {{"version", 4.6}, {"type", "Material"}, {"generator", "phong-editor"}};
    j["uuid"] = uuidOf("material:" + m.name);
    j["type"] = "MeshPhongMaterial";
    j["name"] = validUtf8(m.name); // JSON holds UTF-8: a Latin-1 MTL's name read as Latin-1
    j["color"] = srgbHex(m.kd * m.Od);
    j["specular"] = srgbHex(m.ks * m.Os);
    // three's emissive colour is sRGB hex in [0,1]; brighter as its emissiveIntensity.
    const float emissionPeak = std::max({m.Ke.r, m.Ke.g, m.Ke.b, 1.0f});
    j["emissive"] = srgbHex(m.Ke / emissionPeak);
    j["emissiveIntensity"] = emissionPeak;
    j["shininess"] = m.n;
    j["opacity"] = m.d;
    j["transparent"] = m.d < 1.0f;
    j["userData"] = {{"phong", {{"ka", m.ka}, {"Oa", {m.Oa.r, m.Oa.g, m.Oa.b}}}}};
    if (m.ka > 0.0f && !m.unlit) out.notes.push_back("three.js's MeshPhongMaterial has no ambient colour: ka Oa is kept in userData.phong");
    Json textures = Json::array(), images = Json::array();
    const auto addMap = [&](MapSlot slot, const char* key) {
        const std::optional<TextureMap>& map = m.maps[slot];
        if (!map) return false;
        const std::string texture = uuidOf("texture:" + m.name + ":" + key), image = uuidOf("image:" + map->path);
        j[key] = texture;
        constexpr int kRepeatWrapping = 1000, kClampToEdgeWrapping = 1001, kUvMapping = 300;
        const int wrap = map->clamp ? kClampToEdgeWrapping : kRepeatWrapping;
        textures.push_back({{"uuid", texture},
                            {"name", validUtf8(map->path)},
                            {"image", image},
                            {"mapping", kUvMapping},
                            {"repeat", {map->scale.x, map->scale.y}},
                            {"offset", {map->offset.x, map->offset.y}},
                            {"wrap", {wrap, wrap}},
                            {"flipY", false},
                            // The geometry's uv attribute it reads (three r151 on): 1 is the
                            // second set, "uv1" (glTF's TEXCOORD_1).
                            {"channel", map->texCoord}});
        if (map->rotationDeg != 0.0f)
            out.notes.push_back(std::string(key) + ": its rotation left out (three turns a texture after its repeat, "
                                                   "this program before its scale)");
        bool known = false;
        for (const Json& i : images) known = known || i["uuid"] == image;
        if (!known) images.push_back({{"uuid", image}, {"url", imageUrl(map->path, key, out.notes)}});
        return true;
    };
    addMap(MapSlot::Diffuse, "map");
    // three.js multiplies the opacity by its map's alpha when transparent: a map_d that is map_Kd's
    // own alpha (a glTF BLEND material's) is that, not an alphaMap (which reads G).
    if (opacityIsDiffuseAlpha(m)) j["transparent"] = true;
    else if (addMap(MapSlot::Dissolve, "alphaMap")) j["transparent"] = true;
    // An alpha cutoff is three's alphaTest: opaque, and not drawn where the alpha (opacity times
    // the map's alpha or the alphaMap) is below it.
    if (m.alphaCutoff > 0.0f) {
        j["transparent"] = false;
        j["alphaTest"] = m.alphaCutoff;
    }
    if (!m.unlit) {
        addMap(MapSlot::Specular, "specularMap");
        if (addMap(MapSlot::Bump, "bumpMap")) j["bumpScale"] = m.maps[MapSlot::Bump]->bumpMultiplier;
        if (addMap(MapSlot::Normal, "normalMap")) {
            const float bm = m.maps[MapSlot::Normal]->bumpMultiplier;
            j["normalScale"] = {bm, bm};
        }
        addMap(MapSlot::Emission, "emissiveMap");
    }
    for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Shininess, MapSlot::Metalness, MapSlot::Roughness, MapSlot::Occlusion})
        if (m.maps[slot] && !m.unlit)
            out.notes.push_back(std::string(mapSlotInfo(slot).key) + " has no three.js MeshPhongMaterial map: not written");
    if (m.unlit) {
        // three's MeshBasicMaterial: its colour, map and opacity, lit by nothing.
        j["type"] = "MeshBasicMaterial";
        for (const char* lit : {"specular", "shininess", "emissive", "emissiveIntensity"}) j.erase(lit);
    }
    if (!textures.empty()) {
        j["textures"] = std::move(textures);
        j["images"] = std::move(images);
    }
    return out;
}

} // namespace phong
