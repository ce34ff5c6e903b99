#pragma once
// The surface material of the seed's equation (7): colours Oa, Od, Os and coefficients ka, kd, ks, n.
#include "phong/core/texture_map.h"

#include <glm/vec3.hpp>
#include <string>
#include <string_view>

namespace phong {

// Shininess n is kept in [kShininessMin, kShininessMax]. The lower bound keeps pow(R.V, n) away
// from pow(0, 0) (undefined in GLSL) and from the flat "everything is a highlight" look of n < 1.
inline constexpr float kShininessMin = 1.0f;
// The upper bound covers what measured materials need (Ngan et al.'s fits to MERL run to 121,000:
// a highlight about 0.2 degrees wide). It was 2048: older sessions and presets read with the same
// meaning, since every n they could hold is inside the wider range.
inline constexpr float kShininessMax = 1000000.0f;

// Emission Ke is kept in [0, kEmissionMax] per channel: the lights' own bound (a file's 1e30
// would otherwise swamp the tone map and the fit's sums).
inline constexpr float kEmissionMax = 1000.0f;

// The most materials a scene holds; the renderer's material uniform buffer is sized for it
// (256 std140 materials are 16 KiB, the smallest uniform block every GL 3.3 driver gives).
inline constexpr int kMaxMaterials = 256;

// A scene's materials are keyed by id: the MTL's newmtl name, "default", or one the editor
// made up. Any 1 to 128 bytes of UTF-8 without control characters ("Material.001" and "Cone
// (Green)" are ids too); a dot in an id is resolved in property paths against the ids the scene has.
inline constexpr std::size_t kMaxMaterialIdBytes = 128;
bool isValidMaterialId(std::string_view id);
// The id an MTL name gets: the name itself where it is valid, else a printable form of it.
std::string materialIdFromName(std::string_view name);

struct Material {
    std::string name = "Default";
    glm::vec3 Oa{1.0f, 1.0f, 1.0f}; // ambient colour, linear RGB in [0,1]
    glm::vec3 Od{0.8f, 0.2f, 0.2f}; // diffuse colour, linear RGB in [0,1]
    glm::vec3 Os{1.0f, 1.0f, 1.0f}; // specular colour, linear RGB in [0,1]
    float ka = 0.1f;                // ambient coefficient in [0,1]
    float kd = 0.8f;                // diffuse coefficient in [0,1]
    float ks = 0.5f;                // specular coefficient in [0,1]
    float n = 32.0f;                // shininess in [kShininessMin, kShininessMax]
    float d = 1.0f;                 // opacity (MTL d, 1 - Tr) in [0,1]: below 1 the part is blended over what is behind
    MaterialMaps maps;              // texture maps (texture_map.h); none by default
    // A measured BRDF drawn in place of the diffuse and specular lobes (measured_library.h): one
    // of the shipped materials by name or a MERL .binary file; empty (the default) for Phong's
    // lobes. ka Oa la stays the ambient term; Fatt and the lights' ld apply as for the lobes.
    std::string measured;
    // Brought by the model file on screen (its MTL or glTF materials), not made or chosen by the
    // user: opening another model replaces it (LoadModelCommand). Written as "from_model" in a
    // scene's materials, never in a preset; not a field a panel edits.
    bool fromModel = false;
    // Emission Ke (linear RGB, >= 0): light the surface gives off itself, our extension of the
    // seed's equation (7), I = ... + Ke map_Ke, added after the lights and the environment and
    // lit by nothing (MTL's Ke and map_Ke; glTF's emissiveFactor times emissiveStrength). Last
    // here so that the positional initialisers of the equation's fields stay as they are.
    glm::vec3 Ke{0.0f, 0.0f, 0.0f};
    // Unlit: drawn with kd Od alone (times map_Kd and the vertex colour), lit by nothing, the
    // lights, the environment, the ambient term and Ke adding nothing: glTF's KHR_materials_unlit
    // and MTL's illum 0 ("a constant color illumination model: the color is the specified Kd").
    bool unlit = false;
    // Alpha cutoff in [0,1]: 0 (the default) blends a part by d and map_d as above; above 0 the
    // part is opaque, and where d map_d is below the cutoff it is not drawn at all (glTF's
    // alphaMode MASK and its alphaCutoff, three.js's alphaTest). A cutoff of 0 would keep every
    // pixel, which an opaque part already does.
    float alphaCutoff = 0.0f;

    bool operator==(const Material&) const = default;
};

// Splits a combined reflectance K = k * O (as MTL files and the OpenGL-era material tables
// store it) into a coefficient k = max(K) in [0,1] and a colour O = K / max(K).
// K = 0 gives k = 0 and a white O, so raising k later shows a neutral colour.
struct SplitReflectance {
    glm::vec3 colour;
    float coefficient;
};
SplitReflectance splitReflectance(glm::vec3 combined);

// The material where a metalness map reads m (texture_map.h's map_Pm rule): kd Od taken as the
// base colour and ks Os as the dielectric's reflectance, the ambient and diffuse coefficients
// times (1 - m), the specular reflectance mix(ks Os, kd Od, m). m = 0 leaves it as it is.
Material withMetalness(Material material, float metalness);

// A material from combined ambient, diffuse and specular reflectances (MTL's Ka/Kd/Ks, the classic
// tables), each split as above; n is clamped into [kShininessMin, kShininessMax].
Material materialFromReflectances(std::string name, glm::vec3 ambient, glm::vec3 diffuse, glm::vec3 specular, float n);

// Whether the material's map_d is its map_Kd's own alpha (-imfchan m, the same image placed
// alike, no -mm): what a glTF BLEND material's base colour texture gives, and glTF and three.js
// write again as that texture's alpha.
bool opacityIsDiffuseAlpha(const Material& material);

} // namespace phong
