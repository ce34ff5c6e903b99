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

} // namespace phong
