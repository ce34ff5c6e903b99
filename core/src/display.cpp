#include "phong/core/display.h"

#include "phong/core/reference.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/mat3x3.hpp>

namespace phong {
namespace {

// Khronos PBR Neutral, as published (KhronosGroup/ToneMapping, PBR_Neutral): an offset for the
// darkest channel, colours unchanged below 0.76, above it the peak compressed toward 1 and
// desaturated as it is.
glm::vec3 pbrNeutral(glm::vec3 c) {
    constexpr float kStartCompression = 0.8f - 0.04f;
    constexpr float kDesaturation = 0.15f;
    const float x = std::min({c.r, c.g, c.b});
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    c -= offset;
    const float peak = std::max({c.r, c.g, c.b});
    if (peak < kStartCompression) return c;
    constexpr float d = 1.0f - kStartCompression;
    const float newPeak = 1.0f - d * d / (peak + d - kStartCompression);
    c *= newPeak / peak;
    const float g = 1.0f - 1.0f / (kDesaturation * (peak - newPeak) + 1.0f);
    return glm::mix(c, glm::vec3(newPeak), g);
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the RRT+ODT, per channel.
// His post scales the input by 0.6 to match the reference's exposure; we leave that to `exposure`.
glm::vec3 acesNarkowicz(glm::vec3 x) {
    constexpr float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
    return (x * (a * x + b)) / (x * (c * x + d) + e);
}

// AgX's matrices and its log2 range, as published; column-major, as GLSL's mat3 constructor.
glm::mat3 agxInset() {
    return {0.842479062253094f, 0.0423282422610123f, 0.0423756549057051f, 0.0784335999999992f, 0.878468636469772f,
            0.0784336f,         0.0792237451477643f, 0.0791661274605434f, 0.879142973793104f};
}
glm::mat3 agxOutset() {
    return {1.19687900512017f,   -0.0528968517574562f, -0.0529716355144438f, -0.0980208811401368f, 1.15190312990417f,
            -0.0980434501171241f, -0.0990297440797205f, -0.0989611768448433f, 1.15107367264116f};
}
constexpr float kMinEv = -12.47393f, kMaxEv = 4.026069f;

// AgX: Benjamin Wrensch's minimal version (2023) of Troy Sobotka's AgX, the "default" look: the
// inset matrix, log2 encoding over [-12.47393, 4.026069] EV, the 6th-order sigmoid fit, the
// outset (inverse) matrix, then the 2.2 display exponent back to linear (our encoding follows).
glm::vec3 agx(glm::vec3 v) {
    const glm::mat3 inset = agxInset(), outset = agxOutset();
    v = inset * glm::max(v, glm::vec3(0.0f));
    v = glm::clamp(glm::log2(glm::max(v, glm::vec3(1e-10f))), kMinEv, kMaxEv);
    v = (v - kMinEv) / (kMaxEv - kMinEv);
    const glm::vec3 x2 = v * v, x4 = x2 * x2;
    v = 15.5f * x4 * x2 - 40.14f * x4 * v + 31.96f * x4 - 6.868f * x2 * v + 0.4298f * x2 + 0.1191f * v - 0.00232f;
    v = outset * v;
    return glm::pow(glm::max(v, glm::vec3(0.0f)), glm::vec3(2.2f));
}

// The inverses, each exact up to float rounding on [0,1].
glm::vec3 inversePbrNeutral(glm::vec3 o) {
    constexpr float kStartCompression = 0.8f - 0.04f, kDesaturation = 0.15f;
    constexpr float d = 1.0f - kStartCompression;
    const float newPeak = std::max({o.r, o.g, o.b});
    glm::vec3 c = o;
    if (newPeak >= kStartCompression) {
        const float top = std::min(newPeak, 1.0f - 1e-6f);
        const float peak = d * d / (1.0f - top) - d + kStartCompression;
        const float g = 1.0f - 1.0f / (kDesaturation * (peak - top) + 1.0f);
        c = (o - g * top) / ((1.0f - g) * top / peak);
    }
    // c = input - offset(min(input)); min(c) = m - offset(m) is 6.25 m^2 below m = 0.08, else m - 0.04.
    const float shownMin = std::min({c.r, c.g, c.b});
    const float m = shownMin < 0.04f ? std::sqrt(std::max(shownMin, 0.0f) / 6.25f) : shownMin + 0.04f;
    const float offset = m < 0.08f ? m - 6.25f * m * m : 0.04f;
    return c + offset;
}

glm::vec3 inverseAces(glm::vec3 y) {
    constexpr float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
    glm::vec3 x;
    for (int i = 0; i < 3; ++i) { // (a - y c) x^2 + (b - y d) x - y e = 0, the positive root
        const float A = a - y[i] * c, B = b - y[i] * d, C = -y[i] * e;
        x[i] = (-B + std::sqrt(std::max(B * B - 4.0f * A * C, 0.0f))) / (2.0f * A);
    }
    return x;
}

glm::vec3 inverseAgx(glm::vec3 o) {
    const glm::mat3 inset = agxInset(), outset = agxOutset();
    glm::vec3 v = glm::inverse(outset) * glm::pow(glm::max(o, glm::vec3(0.0f)), glm::vec3(1.0f / 2.2f));
    for (int i = 0; i < 3; ++i) { // the sigmoid rises over [0,1]: bisection
        const auto sigmoid = [](float x) {
            const float x2 = x * x, x4 = x2 * x2;
            return 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 + 0.1191f * x - 0.00232f;
        };
        float lo = 0.0f, hi = 1.0f;
        for (int step = 0; step < 40; ++step) (sigmoid(0.5f * (lo + hi)) < v[i] ? lo : hi) = 0.5f * (lo + hi);
        v[i] = std::exp2(0.5f * (lo + hi) * (kMaxEv - kMinEv) + kMinEv);
    }
    return glm::max(glm::inverse(inset) * v, glm::vec3(0.0f));
}

} // namespace

float exposureScale(float ev) { return std::exp2(ev); }

glm::vec3 applyToneMap(ToneMap toneMap, glm::vec3 linear) {
    linear = glm::max(linear, glm::vec3(0.0f));
    switch (toneMap) {
    case ToneMap::None: break;
    case ToneMap::Neutral: linear = pbrNeutral(linear); break;
    case ToneMap::Aces: linear = acesNarkowicz(linear); break;
    case ToneMap::Agx: linear = agx(linear); break;
    }
    return glm::clamp(linear, 0.0f, 1.0f);
}

glm::vec3 displayLight(const Scene& scene, glm::vec3 linear) {
    return encodeOutput(scene.output, applyToneMap(scene.toneMap, linear * exposureScale(scene.exposure)));
}

glm::vec3 inverseDisplayLight(const Scene& scene, glm::vec3 shown) {
    shown = glm::clamp(shown, 0.0f, 1.0f);
    const glm::vec3 mapped = scene.output == OutputEncoding::Srgb ? decodeSrgb(shown) : shown;
    glm::vec3 linear = mapped;
    switch (scene.toneMap) {
    case ToneMap::None: break;
    case ToneMap::Neutral: linear = inversePbrNeutral(mapped); break;
    case ToneMap::Aces: linear = inverseAces(mapped); break;
    case ToneMap::Agx: linear = inverseAgx(mapped); break;
    }
    return glm::max(linear, glm::vec3(0.0f)) / exposureScale(scene.exposure);
}

glm::mat3 displayJacobian(const Scene& scene, glm::vec3 linear) {
    glm::mat3 J(0.0f);
    for (int c = 0; c < 3; ++c) {
        // A central difference, one-sided at 0; relative steps, since the light spans many stops.
        const float h = std::max(1e-4f, 1e-3f * linear[c]);
        glm::vec3 below = linear, above = linear;
        below[c] = std::max(0.0f, linear[c] - h);
        above[c] = linear[c] + h;
        J[c] = (displayLight(scene, above) - displayLight(scene, below)) / (above[c] - below[c]);
    }
    return J;
}

} // namespace phong
