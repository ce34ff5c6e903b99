#pragma once
// The texture maps a material carries, as MTL files name them (docs/file-formats.md, "Texture
// maps"). The MTL rule: a map's value multiplies its scalar or colour, per pixel:
//   ka Oa map_Ka(uv), kd Od map_Kd(uv), ks Os map_Ks(uv), n map_Ns(uv), d map_d(uv), Ke map_Ke(uv).
// Colour maps hold sRGB-encoded colours, decoded to linear before they multiply; scalar maps are
// data, read linearly from one channel. The metal-roughness maps (MTL's PBR extension, glTF's
// metallicRoughnessTexture) give their value itself, not a factor, per texel:
//   map_Pm: metalness m; where it is, kd Od is the base colour and ks Os the dielectric's
//           reflectance: the ambient and diffuse terms are times (1 - m), the specular colour is
//           mix(ks Os, kd Od, m) (the Khronos conversion of gltf_materials.h, per texel);
//   map_Pr: roughness r; n = shininessFromRoughness(r) in place of the material's n, then times
//           map_Ns (n keeps its whole range, 1 to 1e6, per texel: no 8-bit map of n is made).
// The occlusion map (glTF's occlusionTexture) multiplies the indirect light only: the ambient term
// and the environment's diffuse light, never a light's.
// One table (kMapSlots) names the slots for every reader, writer, panel and the docs.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace phong {

enum class MapSlot : std::uint8_t { Ambient, Diffuse, Specular, Shininess, Dissolve, Bump, Normal, Metalness, Roughness, Emission, Occlusion };
inline constexpr std::size_t kMapSlotCount = 11;

struct MapSlotInfo {
    MapSlot slot;
    std::string_view key;   // the MTL statement and the material field: "map_Kd"
    std::string_view label; // for people: "diffuse colour"
    bool colour;            // sRGB-encoded colour (true) or linear data from one channel (false)
};
inline constexpr std::array<MapSlotInfo, kMapSlotCount> kMapSlots = {{
    {MapSlot::Ambient, "map_Ka", "ambient colour", true},
    {MapSlot::Diffuse, "map_Kd", "diffuse colour", true},
    {MapSlot::Specular, "map_Ks", "specular colour", true},
    {MapSlot::Shininess, "map_Ns", "shininess", false},
    {MapSlot::Dissolve, "map_d", "dissolve (opacity)", false},
    {MapSlot::Bump, "bump", "bump (height)", false},
    {MapSlot::Normal, "norm", "normal (tangent space)", false},
    {MapSlot::Metalness, "map_Pm", "metalness", false},
    {MapSlot::Roughness, "map_Pr", "roughness", false},
    {MapSlot::Emission, "map_Ke", "emission colour", true},
    // No MTL statement exists for it: "occlusion" is this program's own (other readers skip it).
    {MapSlot::Occlusion, "occlusion", "ambient occlusion", false},
}};
constexpr const MapSlotInfo& mapSlotInfo(MapSlot slot) { return kMapSlots[static_cast<std::size_t>(slot)]; }
// The slot an MTL statement fills: "map_Kd", "bump", "map_Bump" and "map_bump" (both bump), "norm";
// nullopt for any other.
std::optional<MapSlot> mapSlotForStatement(std::string_view statement);

// -imfchan: the channel a scalar map reads. Default: the luminance of a colour image, the only
// channel of a grey one.
enum class MapChannel : std::uint8_t { Default, Red, Green, Blue, Matte, Luminance, Depth };
inline constexpr std::array<std::string_view, 7> kMapChannelNames = {"", "r", "g", "b", "m", "l", "z"};

// One map: the image and the options the editor applies (-o, -s, -bm, -clamp, -imfchan, -mm).
struct TextureMap {
    std::string path;             // absolute (from an MTL: where it was found, or where it was looked for)
    glm::vec2 offset{0.0f, 0.0f}; // -o u v: added to the texture coordinates after the scale
    glm::vec2 scale{1.0f, 1.0f};  // -s u v
    // Counter-clockwise, in degrees, between the scale and the offset (glTF's
    // KHR_texture_transform rotation; MTL has none): st = R(rotation) (uv * scale) + offset.
    float rotationDeg = 0.0f;
    float bumpMultiplier = 1.0f;  // -bm: bump only
    bool clamp = false;           // -clamp on: coordinates clamped to [0,1] instead of wrapping
    MapChannel channel = MapChannel::Default;
    float base = 0.0f, gain = 1.0f; // -mm base gain: a value v reads as base + gain * v
    // The texture coordinates it reads: 0, the first set (OBJ's vt, glTF's TEXCOORD_0), or 1, the
    // second (glTF's TEXCOORD_1: an occlusion or light map laid out apart from the colours). A
    // mesh with one set gives it to both.
    std::uint8_t texCoord = 0;

    bool operator==(const TextureMap&) const = default;
};

// Two maps one glTF textureInfo can be: the same image, placed and wrapped alike, on the same
// texture coordinates (their channels and ranges are the caller's to compare).
inline bool sameImageAndPlace(const TextureMap& a, const TextureMap& b) {
    return a.path == b.path && a.scale == b.scale && a.offset == b.offset && a.rotationDeg == b.rotationDeg &&
           a.clamp == b.clamp && a.texCoord == b.texCoord;
}

// A map's file as a label shows it: the path's last part, where an image inside a glTF file keeps
// its fragment ("model.glb#/images/0", whose slashes are not folders). Text only: no file access.
std::string_view mapFileLabel(std::string_view path);

// A point's texture coordinates, both sets: each map reads the set its texCoord names. A point
// given one pair (an OBJ's vt, a mesh without a second set) has it in both.
struct TexCoordSets {
    glm::vec2 first{0.0f, 0.0f};
    glm::vec2 second{0.0f, 0.0f};
    TexCoordSets() = default;
    TexCoordSets(glm::vec2 uv) : first(uv), second(uv) {} // NOLINT(google-explicit-constructor): one set is both
    TexCoordSets(float u, float v) : TexCoordSets(glm::vec2(u, v)) {}
    TexCoordSets(glm::vec2 uv0, glm::vec2 uv1) : first(uv0), second(uv1) {}
    glm::vec2 of(const TextureMap& map) const { return map.texCoord == 1 ? second : first; }
};

// The coordinates `map` reads its image at for the point's texture coordinates `uv` (the set the
// map names): -s, the rotation, -o.
glm::vec2 mapCoordinates(const TextureMap& map, const TexCoordSets& uv);
// The image's s and t axes in the surface's (u, v) frame: (cos, sin) of -rotation. Normal and
// bump maps turn their tangent frame by it.
glm::vec2 mapAxesRotation(const TextureMap& map);

struct MaterialMaps {
    std::array<std::optional<TextureMap>, kMapSlotCount> slots{};

    std::optional<TextureMap>& operator[](MapSlot s) { return slots[static_cast<std::size_t>(s)]; }
    const std::optional<TextureMap>& operator[](MapSlot s) const { return slots[static_cast<std::size_t>(s)]; }
    bool empty() const {
        for (const auto& m : slots)
            if (m) return false;
        return true;
    }
    bool operator==(const MaterialMaps&) const = default;
};

} // namespace phong
