#pragma once
// The pixel inspector's readout: every quantity of equation (7) at one surface point, from the CPU
// reference (reference.h), for the window's Inspector panel and `--replay ... --inspect X,Y`.
#include "phong/core/json_place.h"
#include "phong/core/reference.h"
#include "phong/core/scene.h"
#include "phong/core/shadows.h"
#include "phong/core/texture_image.h"

#include <optional>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct LightInspection {
    std::string id;
    LightTerms terms; // zero diffuse and specular where L.N <= 0
};

struct PointInspection {
    std::string materialId;
    glm::vec3 position{0.0f}; // world space
    glm::vec3 normal{0.0f};   // unit, turned toward the viewer (lighting is two-sided)
    glm::vec3 view{0.0f};     // V: unit, from the point to the eye
    glm::vec3 ambient{0.0f};  // ka Oa la
    std::vector<LightInspection> lights; // every enabled light, in the scene's order
    // The environment's diffuse and specular terms, as the renderer draws them (with an
    // environment only).
    std::optional<EnvironmentShare> environment;
    glm::vec3 emission{0.0f}; // Ke map_Ke, lit by nothing
    glm::vec3 total{0.0f};    // I_p, linear and unclamped: ambient + every light's and the environment's terms + emission
    glm::vec3 shown{0.0f};    // what the pixel should show in [0,1]: the debug view's terms, encoded
    // A textured material: the texture coordinates there and each drawn map's value (sampled by
    // the CPU reference, bilinear at the base level), which the terms above already include.
    std::optional<TexCoordSets> texcoords;
    std::optional<glm::vec3> vertexColour; // the model's, at the point (multiplying Oa and Od)
    struct MapValue {
        MapSlot slot;
        glm::vec3 value; // a colour map's linear RGB; a scalar map's value in each channel
        bool readable;   // false: its image could not be read, and the term is as without it
    };
    std::vector<MapValue> maps;
};

// The terms at world-space point P with (interpolated) normal N, lit with material `materialId`
// of the scene (std::out_of_range when it has none by that id).
// With `texcoords` (the renderer's probe gives them where the material's maps are drawn), the
// material is the one its maps make at that point (materialAt), sampled from `textures`. With
// `shadows` (ShadowRaysCache), each light that casts shadows has its visibility from P. With
// `environment` (the renderer's EnvironmentLighting, for a scene with an environment), its terms.
PointInspection inspectPoint(const Scene& scene, std::string_view materialId, glm::vec3 P, glm::vec3 N,
                             std::optional<TexCoordSets> texcoords = std::nullopt, TextureLibrary* textures = nullptr,
                             const ShadowRays* shadows = nullptr, const EnvironmentShading* environment = nullptr,
                             std::optional<glm::vec3> vertexColour = std::nullopt);

// The inspector's JSON (docs/file-formats.md, "Pixel inspection"): `pixel` is the column and the
// row from the top, `rendered` the image's own 8-bit pixel; with `inspection` null the pixel
// shows background ("hit": false and no terms).
Json inspectionJson(int x, int y, const PointInspection* inspection, std::string_view part, const std::uint8_t rendered[3]);

// The reference's pixel in 8-bit units, and whether the drawn one is within 1/255 of it in every
// channel (rounding apart, a larger difference means the renderer and the reference disagree).
std::array<int, 3> toEightBit(glm::vec3 shown);
bool agreesWithin1(const std::array<int, 3>& expected, const std::uint8_t rendered[3]);

} // namespace phong
