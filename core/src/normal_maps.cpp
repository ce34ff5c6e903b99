#include "phong/core/normal_maps.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace phong {

bool looksLikeNormalMap(const TextureImage& image) {
    if (image.channels < 3 || image.rgba.empty()) return false;
    std::size_t texels = 0, unit = 0;
    bool grey = true;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        const std::uint8_t* t = &image.rgba[i];
        grey = grey && t[0] == t[1] && t[1] == t[2];
        const glm::vec3 v = glm::vec3(t[0], t[1], t[2]) / 127.5f - 1.0f;
        const float length = glm::length(v);
        ++texels;
        if (length >= 0.8f && length <= 1.2f && v.z > 0.0f) ++unit;
    }
    return !grey && unit * 100 >= texels * 95;
}

NormalChangingMaps normalChangingMaps(const Material& material, TextureLibrary& textures) {
    NormalChangingMaps maps;
    if (material.maps[MapSlot::Normal]) maps.normal = &*material.maps[MapSlot::Normal];
    if (const auto& bump = material.maps[MapSlot::Bump]) {
        if (textures.holdsNormalMap(bump->path)) {
            maps.bumpIsNormalMap = true;
            if (!maps.normal) maps.normal = &*bump;
        } else {
            maps.bump = &*bump;
        }
    }
    return maps;
}

glm::vec3 perturbedNormal(const Material& material, glm::vec3 N, glm::vec4 tangent, const TexCoordSets& uv, TextureLibrary& textures,
                          TextureFilter filter) {
    const NormalChangingMaps maps = normalChangingMaps(material, textures);
    glm::vec3 T(tangent);
    if (maps.normal) {
        if (const auto image = textures.get(maps.normal->path)) {
            const glm::vec3 B = tangent.w * glm::cross(N, T);
            const glm::vec3 texel = sampleTexels(*image, *maps.normal, TexelRead::Rgb, mapCoordinates(*maps.normal, uv), filter);
            const glm::vec3 v = texel * 2.0f - 1.0f;
            // A rotated image's x and y axes are turned in the surface's frame.
            const glm::vec2 r = mapAxesRotation(*maps.normal);
            const glm::vec3 Ts = r.x * T + r.y * B, Bs = -r.y * T + r.x * B;
            N = maps.normal->bumpMultiplier * (v.x * Ts + v.y * Bs) + v.z * N;
        }
    }
    N = glm::normalize(N);
    if (maps.bump) {
        if (const auto image = textures.get(maps.bump->path)) {
            T = glm::normalize(T - N * glm::dot(N, T));
            const glm::vec2 r = mapAxesRotation(*maps.bump);
            const glm::vec3 B0 = tangent.w * glm::cross(N, T);
            const glm::vec3 B = -r.y * T + r.x * B0;
            T = r.x * T + r.y * B0;
            const glm::vec2 st = mapCoordinates(*maps.bump, uv);
            const glm::vec2 texel(1.0f / static_cast<float>(image->width), 1.0f / static_cast<float>(image->height));
            const auto height = [&](glm::vec2 at) { return sampleTexels(*image, *maps.bump, TexelRead::Scalar, at, filter).x; };
            const float ds = 0.5f * (height(st + glm::vec2(texel.x, 0.0f)) - height(st - glm::vec2(texel.x, 0.0f)));
            const float dt = 0.5f * (height(st + glm::vec2(0.0f, texel.y)) - height(st - glm::vec2(0.0f, texel.y)));
            N = glm::normalize(N - maps.bump->bumpMultiplier * maps.bump->gain * (ds * T + dt * B));
        }
    }
    return N;
}

} // namespace phong
