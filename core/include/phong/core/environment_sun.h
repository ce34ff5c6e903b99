#pragma once
// "Sun from the environment": the brightest compact region of a panorama taken out as a
// directional light, so a sunny HDR throws a shadow (the environment itself has no visibility
// term). The region is drawn as its surround from then on (Environment::sun), so its light is
// not counted twice; the light carries exactly what the region added.
#include "phong/core/command.h"
#include "phong/core/environment.h"
#include "phong/core/scene.h"

#include <memory>
#include <optional>
#include <vector>

namespace phong {

inline constexpr float kSunMaxRadiusDeg = 15.0f; // wider is a sky, not a sun
inline constexpr float kSunMinContrast = 20.0f;  // its peak over the image's median luminance
inline constexpr float kSunMinShare = 0.25f;     // of the light reaching a surface facing it

struct EnvironmentSun {
    glm::vec3 towards{0.0f, 1.0f, 0.0f}; // unit, in the image's frame: where the sun is seen
    glm::vec3 irradiance{0.0f};          // integral over the region of (L - its surround) dw
    glm::vec3 surround{0.0f};            // the mean radiance just outside the region
    float radiusDeg = 0.0f;              // the region's angular radius about `towards`
    std::vector<std::size_t> texels;     // the region's texels (row-major indices)
};

// The region around the brightest texel whose luminance is above a tenth of the peak (and
// above kSunMinContrast x the median), connected across the seam; nullopt when there is none as
// compact as kSunMaxRadiusDeg, as bright as kSunMinContrast x the median, or giving at least
// kSunMinShare of the light on a surface facing it.
std::optional<EnvironmentSun> findSun(const EnvironmentImage& image);
// The image with the region's texels set to its surround.
EnvironmentImage withoutSun(const EnvironmentImage& image, const EnvironmentSun& sun);

// The directional light the sun is under the scene's environment (its rotation and intensity):
// ld = ls = intensity x irradiance, casting shadows, an unused id ("sun" when free).
Light sunLight(const Scene& scene, const EnvironmentSun& sun);
// One undo step: the environment's sun taken out (environment.sun) and the light added.
// InputError when the scene has no environment or the image no sun.
std::unique_ptr<Command> makeSunFromEnvironment(const Scene& scene, const EnvironmentImage& image);

} // namespace phong
