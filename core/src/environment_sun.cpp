#include "phong/core/environment_sun.h"

#include "phong/core/scene_json.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace phong {
namespace {

float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

glm::vec3 texelDirection(const EnvironmentImage& image, std::size_t index) {
    const int x = static_cast<int>(index % static_cast<std::size_t>(image.width)), y = static_cast<int>(index / static_cast<std::size_t>(image.width));
    return equirectDirection({(static_cast<float>(x) + 0.5f) / static_cast<float>(image.width),
                              1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(image.height)});
}

} // namespace

std::optional<EnvironmentSun> findSun(const EnvironmentImage& image) {
    const int W = image.width, H = image.height;
    if (W < 2 || H < 1 || image.texels.empty()) return std::nullopt;
    std::vector<float> lum(image.texels.size());
    for (std::size_t i = 0; i < lum.size(); ++i) lum[i] = luminance(image.texels[i]);
    const std::size_t peak = static_cast<std::size_t>(std::max_element(lum.begin(), lum.end()) - lum.begin());
    std::vector<float> sorted = lum;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const float median = sorted[sorted.size() / 2];
    if (!(lum[peak] > kSunMinContrast * median) || lum[peak] <= 0.0f) return std::nullopt;
    const float threshold = std::max(0.1f * lum[peak], kSunMinContrast * median);

    // The region: a flood from the peak over the 8 neighbours, wrapping across u.
    EnvironmentSun sun;
    std::vector<std::uint8_t> state(lum.size(), 0); // 1 in the region, 2 its border
    std::vector<std::size_t> stack{peak};
    state[peak] = 1;
    std::vector<std::size_t> border;
    while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        sun.texels.push_back(i);
        const int x = static_cast<int>(i % static_cast<std::size_t>(W)), y = static_cast<int>(i / static_cast<std::size_t>(W));
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int ny = y + dy;
                if ((dx == 0 && dy == 0) || ny < 0 || ny >= H) continue;
                const int nx = ((x + dx) % W + W) % W;
                const std::size_t j = static_cast<std::size_t>(ny) * static_cast<std::size_t>(W) + static_cast<std::size_t>(nx);
                if (state[j] != 0) continue;
                if (lum[j] >= threshold) {
                    state[j] = 1;
                    stack.push_back(j);
                } else {
                    state[j] = 2;
                    border.push_back(j);
                }
            }
        // A region this large is no sun: stop before flooding a whole bright sky.
        if (sun.texels.size() > image.texels.size() / 20) return std::nullopt;
    }
    const std::vector<float> omega = rowSolidAngles(W, H);
    const auto solidAngle = [&](std::size_t i) { return omega[i / static_cast<std::size_t>(W)]; };
    double borderWeight = 0.0;
    glm::dvec3 surround(0.0);
    for (const std::size_t j : border) surround += glm::dvec3(image.texels[j]) * static_cast<double>(solidAngle(j)), borderWeight += solidAngle(j);
    sun.surround = borderWeight > 0.0 ? glm::vec3(surround / borderWeight) : glm::vec3(0.0f);
    glm::dvec3 power(0.0), centre(0.0);
    for (const std::size_t i : sun.texels) {
        const glm::vec3 excess = glm::max(image.texels[i] - sun.surround, glm::vec3(0.0f));
        power += glm::dvec3(excess) * static_cast<double>(solidAngle(i));
        centre += glm::dvec3(texelDirection(image, i)) * static_cast<double>(luminance(excess) * solidAngle(i));
    }
    if (glm::length(centre) <= 0.0) return std::nullopt;
    sun.towards = glm::vec3(glm::normalize(centre));
    sun.irradiance = glm::vec3(power);
    float widest = 0.0f;
    for (const std::size_t i : sun.texels)
        widest = std::max(widest, std::acos(std::clamp(glm::dot(texelDirection(image, i), sun.towards), -1.0f, 1.0f)));
    // Half a texel more: the region's texels reach that far past their centres.
    sun.radiusDeg = glm::degrees(widest + 0.5f * 3.14159265f / static_cast<float>(H));
    if (sun.radiusDeg > kSunMaxRadiusDeg) return std::nullopt;
    // A sun lights what faces it more than the rest of the sky does: a hot texel or a lamp among
    // many is not one.
    double facing = 0.0;
    for (std::size_t i = 0; i < image.texels.size(); ++i)
        facing += static_cast<double>(lum[i] * std::max(glm::dot(texelDirection(image, i), sun.towards), 0.0f) * solidAngle(i));
    if (static_cast<double>(luminance(sun.irradiance)) < kSunMinShare * facing) return std::nullopt;
    return sun;
}

EnvironmentImage withoutSun(const EnvironmentImage& image, const EnvironmentSun& sun) {
    EnvironmentImage out = image;
    for (const std::size_t i : sun.texels) out.texels[i] = sun.surround;
    return out;
}

Light sunLight(const Scene& scene, const EnvironmentSun& sun) {
    Light light;
    light.id = scene.findLight("sun") ? scene.unusedLightId() : "sun";
    light.kind = LightKind::Directional;
    // The image's frame to the world's: unrotation's inverse (a rotation: its transpose).
    const glm::vec3 towards = glm::transpose(unrotation(scene.environment.rotationDeg)) * sun.towards;
    light.direction = -towards; // a directional light's direction is the way its light travels
    light.position = towards * 5.0f; // where its marker is drawn
    light.ld = light.ls = scene.environment.intensity * sun.irradiance;
    light.shadows = true;
    return light;
}

std::unique_ptr<Command> makeSunFromEnvironment(const Scene& scene, const EnvironmentImage& image) {
    if (!scene.environment.on()) throw InputError("sun from the environment: the scene has no environment");
    if (scene.environment.sun) throw InputError("sun from the environment: its sun is taken out already");
    const std::optional<EnvironmentSun> sun = findSun(image);
    if (!sun)
        throw InputError("sun from the environment: " + scene.environment.file + " has no region bright and compact enough to be a sun");
    std::vector<Light> lights = scene.lights;
    lights.push_back(sunLight(scene, *sun));
    Environment environment = scene.environment;
    environment.sun = true;
    std::vector<std::unique_ptr<Command>> edits;
    edits.push_back(std::make_unique<SetPropertyCommand>("environment.sun", Json(true)));
    edits.push_back(std::make_unique<SetPropertyCommand>("lights", toJson(lights)));
    return std::make_unique<CompositeCommand>("Sun from the environment", std::move(edits));
}

} // namespace phong
