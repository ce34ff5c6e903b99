#include "phong/core/inspection.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>

namespace phong {

PointInspection inspectPoint(const Scene& scene, std::string_view materialId, glm::vec3 P, glm::vec3 N,
                             std::optional<TexCoordSets> texcoords, TextureLibrary* textures, const ShadowRays* shadows,
                             const EnvironmentShading* environment, std::optional<glm::vec3> vertexColour) {
    const Material& plain = scene.material(materialId);
    const glm::vec3 eye = scene.camera.eye;
    PointInspection r;
    Material m = plain;
    float occlusion = 1.0f;
    const glm::vec3 colour = vertexColour.value_or(glm::vec3(1.0f));
    r.vertexColour = vertexColour;
    m.Oa *= colour; // as the renderer multiplies them in (materialAt, where maps are drawn)
    m.Od *= colour;
    if (texcoords && textures) {
        r.texcoords = texcoords;
        m = materialAt(plain, *texcoords, *textures, TextureFilter::Bilinear, colour);
        occlusion = occlusionAt(plain, *texcoords, *textures, TextureFilter::Bilinear);
        for (const MapSlot slot : {MapSlot::Ambient, MapSlot::Diffuse, MapSlot::Specular, MapSlot::Shininess, MapSlot::Dissolve,
                                   MapSlot::Metalness, MapSlot::Roughness, MapSlot::Emission, MapSlot::Occlusion}) {
            const std::optional<TextureMap>& map = plain.maps[slot];
            if (!map) continue;
            const auto image = textures->get(map->path);
            r.maps.push_back({slot, image ? sampleMap(*image, *map, mapSlotInfo(slot).colour, *texcoords, TextureFilter::Bilinear)
                                          : glm::vec3(1.0f),
                              image != nullptr});
        }
    }
    r.materialId = std::string(materialId);
    r.position = P;
    r.normal = facingNormal(P, N, eye);
    r.view = glm::normalize(eye - P);
    if (!scene.environment.on()) environment = nullptr;
    const LightingTerms terms = evaluateLighting(scene, m, P, N, eye, shadows, environment, occlusion);
    r.ambient = terms.ambient;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.enabled) continue;
        const float visibility = shadows ? shadows->visibility(scene, i, P, r.normal) : 1.0f;
        r.lights.push_back({light.id, evaluateLight(scene, m, light, P, r.normal, r.view, visibility)});
    }
    if (environment) r.environment = environment->share(scene, m, r.normal, r.view);
    r.emission = terms.emission;
    r.total = terms.sum();
    r.shown = shadeReference(scene, m, P, N, eye, shadows, environment, occlusion);
    return r;
}

std::array<int, 3> toEightBit(glm::vec3 shown) {
    std::array<int, 3> v{};
    for (int c = 0; c < 3; ++c) v[static_cast<std::size_t>(c)] = static_cast<int>(std::lround(std::clamp(shown[c], 0.0f, 1.0f) * 255.0f));
    return v;
}

bool agreesWithin1(const std::array<int, 3>& expected, const std::uint8_t rendered[3]) {
    for (std::size_t c = 0; c < 3; ++c)
        if (std::abs(expected[c] - static_cast<int>(rendered[c])) > 1) return false;
    return true;
}

Json inspectionJson(int x, int y, const PointInspection* inspection, std::string_view part, const std::uint8_t rendered[3]) {
    Json j;
    j["pixel"] = {x, y};
    j["hit"] = inspection != nullptr;
    j["rendered"] = {rendered[0], rendered[1], rendered[2]};
    if (!inspection) return j;
    const PointInspection& r = *inspection;
    j["part"] = std::string(part);
    j["material"] = r.materialId;
    j["position"] = toJson(r.position);
    j["normal"] = toJson(r.normal);
    j["view"] = toJson(r.view);
    j["ambient"] = toJson(r.ambient);
    Json lights = Json::array();
    for (const LightInspection& l : r.lights) {
        lights.push_back({{"id", l.id},
                          {"L_dot_N", l.terms.LdotN},
                          {"R_dot_V", l.terms.RdotV},
                          {"N_dot_H", l.terms.NdotH},
                          {"specular_power", l.terms.specularPower},
                          {"fatt", l.terms.fatt},
                          {"spot", l.terms.spot},
                          {"visibility", l.terms.visibility},
                          {"diffuse", toJson(l.terms.diffuse)},
                          {"specular", toJson(l.terms.specular)}});
    }
    j["lights"] = std::move(lights);
    if (r.environment) j["environment"] = {{"diffuse", toJson(r.environment->diffuse)}, {"specular", toJson(r.environment->specular)}};
    j["emission"] = toJson(r.emission);
    j["total"] = toJson(r.total);
    if (r.texcoords) {
        j["texcoords"] = {r.texcoords->first.x, r.texcoords->first.y};
        // The second set (glTF's TEXCOORD_1) where the mesh has one of its own.
        if (r.texcoords->second != r.texcoords->first) j["texcoords_1"] = {r.texcoords->second.x, r.texcoords->second.y};
        Json maps = Json::object();
        for (const PointInspection::MapValue& v : r.maps)
            maps[std::string(mapSlotInfo(v.slot).key)] = v.readable ? toJson(v.value) : Json();
        j["maps"] = std::move(maps);
    }
    if (r.vertexColour) j["vertex_colour"] = toJson(*r.vertexColour);
    const std::array<int, 3> expected = toEightBit(r.shown);
    j["expected"] = {expected[0], expected[1], expected[2]};
    j["agrees"] = agreesWithin1(expected, rendered);
    return j;
}

} // namespace phong
