#include "phong/core/light.h"

#include <algorithm>
#include <cctype>

namespace phong {

bool isValidLightId(std::string_view id) {
    if (id.empty() || id.size() > 32) return false;
    return std::all_of(id.begin(), id.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

float Attenuation::factor(float distance) const {
    switch (mode) {
    case AttenuationMode::None: return 1.0f;
    case AttenuationMode::Constant: return Fatt;
    case AttenuationMode::Distance: {
        // min(1, 1/x) == 1/max(1, x) for x > 0, and the right side also covers x == 0.
        const float denominator = c0 + c1 * distance + c2 * distance * distance;
        return 1.0f / std::max(1.0f, denominator);
    }
    }
    return 1.0f;
}

} // namespace phong
