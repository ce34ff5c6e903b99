#include "phong/core/material.h"

#include <algorithm>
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
                    std::clamp(n, kShininessMin, kShininessMax)};
}

} // namespace phong
