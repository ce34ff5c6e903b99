// Fragment-stage helpers shared by the forward, G-buffer and deferred programs.

uniform mat4 uInverseProjection;  // window coordinates back to eye space
uniform vec4 uViewport;           // x, y, width, height

// The eye-space point at window position `window` (pixels) and depth `depth` (0..1), unprojected.
vec3 eyePosition(vec2 window, float depth) {
    vec3 ndc = vec3((window - uViewport.xy) / uViewport.zw, depth) * 2.0 - 1.0;
    vec4 p = uInverseProjection * vec4(ndc, 1.0);
    return p.xyz / p.w;
}

// Clamps to [0,1] and, with SRGB_OUTPUT, applies the sRGB transfer function.
vec3 encodeOutput(vec3 c) {
    c = clamp(c, 0.0, 1.0);
#ifdef SRGB_OUTPUT
    c = mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#endif
    return c;
}
