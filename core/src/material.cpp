#include "phong/core/material.h"

#include "phong/core/diagnostics.h"

#include <algorithm>
#include <cstdint>
#include <glm/common.hpp>

namespace phong {

SplitReflectance splitReflectance(glm::vec3 combined) {
    const glm::vec3 nonNegative = glm::max(combined, glm::vec3(0.0f));
    const float peak = std::max({nonNegative.r, nonNegative.g, nonNegative.b});
    if (peak <= 0.0f) return {glm::vec3(1.0f), 0.0f};
    return {nonNegative / peak, std::min(peak, 1.0f)};
}

Material materialFromReflectances(std::string name, glm::vec3 ambient, glm::vec3 diffuse, glm::vec3 specular, float n) {
    const SplitReflectance a = splitReflectance(ambient), d = splitReflectance(diffuse), s = splitReflectance(specular);
    return Material{std::move(name), a.colour, d.colour, s.colour, a.coefficient, d.coefficient, s.coefficient,
                    std::clamp(n, kShininessMin, kShininessMax), 1.0f, {}, {}};
}

bool opacityIsDiffuseAlpha(const Material& material) {
    const std::optional<TextureMap>& opacity = material.maps[MapSlot::Dissolve];
    const std::optional<TextureMap>& diffuse = material.maps[MapSlot::Diffuse];
    return opacity && diffuse && opacity->channel == MapChannel::Matte && opacity->base == 0.0f && opacity->gain == 1.0f &&
           sameImageAndPlace(*opacity, *diffuse);
}

Material withMetalness(Material material, float metalness) {
    const float m = std::clamp(metalness, 0.0f, 1.0f);
    if (m == 0.0f) return material;
    const SplitReflectance specular = splitReflectance(glm::mix(material.ks * material.Os, material.kd * material.Od, m));
    material.Os = specular.colour;
    material.ks = specular.coefficient;
    material.ka *= 1.0f - m;
    material.kd *= 1.0f - m;
    return material;
}

bool isValidMaterialId(std::string_view id) {
    if (id.empty() || id.size() > kMaxMaterialIdBytes || !isValidUtf8(id)) return false;
    return std::none_of(id.begin(), id.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

std::string materialIdFromName(std::string_view name) {
    if (isValidMaterialId(name)) return std::string(name);
    if (name.empty()) return "unnamed";
    std::string id = printable(name, kMaxMaterialIdBytes / 4);
    std::replace_if(id.begin(), id.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }, '?');
    // The printable form alone is not unique (a name cut short, a raw 0xFF byte and the four
    // characters "\xff"): a hash of the raw bytes (64-bit FNV-1a) tells such names apart.
    std::uint64_t hash = 14695981039346656037ull;
    for (const char c : name) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    static constexpr char kHex[] = "0123456789abcdef";
    id += " #";
    for (int shift = 60; shift >= 0; shift -= 4) id += kHex[(hash >> shift) & 0xf];
    return id;
}

} // namespace phong
