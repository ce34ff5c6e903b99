// The display transform for light (phong/core/display.h computes the same on the CPU): I_p times
// 2^exposure, a tone map, then the output encoding. Uniforms, not variants: changing the
// exposure or the curve is a uniform update, never a compile.

uniform float uExposureScale; // 2^exposure
uniform int uToneMap;         // ToneMap: 0 none, 1 neutral (Khronos PBR Neutral), 2 aces (Narkowicz), 3 agx

vec3 pbrNeutral(vec3 c) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(c.r, min(c.g, c.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    c -= offset;
    float peak = max(c.r, max(c.g, c.b));
    if (peak < startCompression) return c;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    c *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(c, vec3(newPeak), g);
}

vec3 acesNarkowicz(vec3 x) {
    return (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
}

vec3 agx(vec3 v) {
    const mat3 inset = mat3(0.842479062253094, 0.0423282422610123, 0.0423756549057051, 0.0784335999999992,
                            0.878468636469772, 0.0784336, 0.0792237451477643, 0.0791661274605434, 0.879142973793104);
    const mat3 outset = mat3(1.19687900512017, -0.0528968517574562, -0.0529716355144438, -0.0980208811401368,
                             1.15190312990417, -0.0980434501171241, -0.0990297440797205, -0.0989611768448433,
                             1.15107367264116);
    const float minEv = -12.47393, maxEv = 4.026069;
    v = inset * max(v, vec3(0.0));
    v = clamp(log2(max(v, vec3(1e-10))), minEv, maxEv);
    v = (v - minEv) / (maxEv - minEv);
    vec3 x2 = v * v, x4 = x2 * x2;
    v = 15.5 * x4 * x2 - 40.14 * x4 * v + 31.96 * x4 - 6.868 * x2 * v + 0.4298 * x2 + 0.1191 * v - 0.00232;
    v = outset * v;
    return pow(max(v, vec3(0.0)), vec3(2.2));
}

// 1 while the viewport accumulates radiance (its converged view, viewport_renderer.h): the
// light is written as it is, and show_radiance.frag applies this transform to the mean.
uniform int uLinearRadiance;

vec3 displayLight(vec3 c) {
    if (uLinearRadiance != 0) return max(c, vec3(0.0));
    c = max(c * uExposureScale, vec3(0.0));
    if (uToneMap == 1) c = pbrNeutral(c);
    else if (uToneMap == 2) c = acesNarkowicz(c);
    else if (uToneMap == 3) c = agx(c);
    return encodeOutput(c); // clamps, then encodes
}
