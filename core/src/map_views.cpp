#include "phong/core/map_views.h"

#include "phong/core/normal_maps.h"
#include "phong/core/reference.h"

#include <cmath>
#include <glm/common.hpp>

namespace phong {

glm::vec3 mapViewColour(DebugView view, OutputEncoding output, const Material& material, const TexCoordSets& uv, bool hasTexCoords,
                        TextureLibrary& textures, TextureFilter filter) {
    if (view == DebugView::TexCoords) return hasTexCoords ? glm::vec3(glm::fract(uv.first), 0.0f) : glm::vec3(0.0f);
    const std::optional<MapSlot> slot = mapOfView(view);
    if (!slot) return glm::vec3(0.0f);
    const MapSlotInfo& info = mapSlotInfo(*slot);
    const TextureMap* map = nullptr;
    if (hasTexCoords) {
        if (*slot == MapSlot::Bump || *slot == MapSlot::Normal) {
            const NormalChangingMaps maps = normalChangingMaps(material, textures);
            map = *slot == MapSlot::Bump ? maps.bump : maps.normal;
        } else if (material.maps[*slot]) {
            map = &*material.maps[*slot];
        }
    }
    const auto image = map ? textures.get(map->path) : nullptr;
    if (!image) {
        if (*slot == MapSlot::Bump) return glm::vec3(0.0f);
        if (*slot == MapSlot::Normal) return {0.5f, 0.5f, 1.0f};
        if (*slot == MapSlot::Metalness) return glm::vec3(0.0f); // no map: no metal
        return info.colour ? encodeOutput(output, glm::vec3(1.0f)) : glm::vec3(1.0f);
    }
    const glm::vec2 st = mapCoordinates(*map, uv);
    if (*slot == MapSlot::Bump) return sampleTexels(*image, *map, TexelRead::Scalar, st, filter);
    if (*slot == MapSlot::Normal) return sampleTexels(*image, *map, TexelRead::Rgb, st, filter);
    const glm::vec3 value = sampleMap(*image, *map, info.colour, uv, filter);
    return info.colour ? encodeOutput(output, value) : glm::clamp(value, 0.0f, 1.0f);
}

} // namespace phong
