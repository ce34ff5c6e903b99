#include "phong/core/three_export.h"

#include "phong/core/reference.h"
#include "phong/core/texture_map.h"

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

} // namespace

ThreeExport materialToThreeJson(const Material& m) {
    ThreeExport out;
    Json& j = out.json;
    j["metadata"] = {{"version", 4.6}, {"type", "Material"}, {"generator", "phong-editor"}};
    j["uuid"] = uuidOf("material:" + m.name);
    j["type"] = "MeshPhongMaterial";
    j["name"] = m.name;
    j["color"] = srgbHex(m.kd * m.Od);
    j["specular"] = srgbHex(m.ks * m.Os);
    j["emissive"] = 0;
    j["shininess"] = m.n;
    j["opacity"] = m.d;
    j["transparent"] = m.d < 1.0f;
    j["userData"] = {{"phong", {{"ka", m.ka}, {"Oa", {m.Oa.r, m.Oa.g, m.Oa.b}}}}};
    if (m.ka > 0.0f) out.notes.push_back("three.js's MeshPhongMaterial has no ambient colour: ka Oa is kept in userData.phong");
    Json textures = Json::array(), images = Json::array();
    const auto addMap = [&](MapSlot slot, const char* key) {
        const std::optional<TextureMap>& map = m.maps[slot];
        if (!map) return false;
        const std::string texture = uuidOf("texture:" + m.name + ":" + key), image = uuidOf("image:" + map->path);
        j[key] = texture;
        constexpr int kRepeatWrapping = 1000, kClampToEdgeWrapping = 1001, kUvMapping = 300;
        const int wrap = map->clamp ? kClampToEdgeWrapping : kRepeatWrapping;
        textures.push_back({{"uuid", texture},
                            {"name", map->path},
                            {"image", image},
                            {"mapping", kUvMapping},
                            {"repeat", {map->scale.x, map->scale.y}},
                            {"offset", {map->offset.x, map->offset.y}},
                            {"wrap", {wrap, wrap}},
                            {"flipY", false}});
        if (map->rotationDeg != 0.0f)
            out.notes.push_back(std::string(key) + ": its rotation left out (three turns a texture after its repeat, "
                                                   "this program before its scale)");
        bool known = false;
        for (const Json& i : images) known = known || i["uuid"] == image;
        if (!known) images.push_back({{"uuid", image}, {"url", map->path}});
        return true;
    };
    addMap(MapSlot::Diffuse, "map");
    addMap(MapSlot::Specular, "specularMap");
    if (addMap(MapSlot::Bump, "bumpMap")) j["bumpScale"] = m.maps[MapSlot::Bump]->bumpMultiplier;
    if (addMap(MapSlot::Normal, "normalMap")) {
        const float bm = m.maps[MapSlot::Normal]->bumpMultiplier;
        j["normalScale"] = {bm, bm};
    }
    if (addMap(MapSlot::Dissolve, "alphaMap")) j["transparent"] = true;
    for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Shininess})
        if (m.maps[slot])
            out.notes.push_back(std::string(mapSlotInfo(slot).key) + " has no three.js MeshPhongMaterial map: not written");
    if (!textures.empty()) {
        j["textures"] = std::move(textures);
        j["images"] = std::move(images);
    }
    return out;
}

} // namespace phong
