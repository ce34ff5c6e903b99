// The viewport's antialiasing, a fast approximate (FXAA-style) pass over the single-sampled scene,
// in two programs from this file. With FXAA_EDGE_MASK it only finds the edges: where the luma of
// the pixel and its four diagonal neighbours spans less than a threshold (flat shading, the
// background, a smooth gradient) it discards, elsewhere it passes and the renderer marks the
// pixel in the stencil buffer. Without, it runs where the stencil is marked (llvmpipe skips
// whole blocks that have no mark): the luma gradient gives the edge's direction, and the pixel
// becomes the average of bilinear taps along it, unless that average leaves the neighbourhood's
// luma range (a thin feature), when the two nearer taps are used. Pixels away from edges are the
// renderer's, to the bit.

uniform sampler2D uScene;  // linear filtering, the size of the destination rectangle
uniform vec4 uDestination; // x, y, width, height of the rectangle written, in its framebuffer

out vec4 fragColour;

const vec3 kLumaWeights = vec3(0.299, 0.587, 0.114); // of the encoded (displayed) values
const float kEdgeThreshold = 1.0 / 8.0;              // of the brightest luma around: below, no edge
const float kEdgeThresholdMin = 1.0 / 24.0;          // and never below this (dark areas)
const float kSpanMax = 8.0;                          // the longest blend, in texels
const float kReduceMin = 1.0 / 128.0;
const float kReduceScale = 1.0 / 8.0;

// What the edge test and the edge's direction are measured in: the mean of the luma and the
// largest channel. Luma alone misses a saturated colour against a grey of about its luma (a red
// model on the dark background); the largest channel alone misses white against yellow.
float luma(vec3 rgb) { return 0.5 * (dot(rgb, kLumaWeights) + max(rgb.r, max(rgb.g, rgb.b))); }

void main() {
    ivec2 at = ivec2(gl_FragCoord.xy - uDestination.xy);
    ivec2 last = ivec2(uDestination.zw) - 1;
    vec3 centre = texelFetch(uScene, at, 0).rgb;
    float lumaNW = luma(texelFetch(uScene, clamp(at + ivec2(-1, 1), ivec2(0), last), 0).rgb);
    float lumaNE = luma(texelFetch(uScene, clamp(at + ivec2(1, 1), ivec2(0), last), 0).rgb);
    float lumaSW = luma(texelFetch(uScene, clamp(at + ivec2(-1, -1), ivec2(0), last), 0).rgb);
    float lumaSE = luma(texelFetch(uScene, clamp(at + ivec2(1, -1), ivec2(0), last), 0).rgb);
    float lumaM = luma(centre);
    float lumaMin = min(lumaM, min(min(lumaNW, lumaNE), min(lumaSW, lumaSE)));
    float lumaMax = max(lumaM, max(max(lumaNW, lumaNE), max(lumaSW, lumaSE)));
#ifdef FXAA_EDGE_MASK
    if (lumaMax - lumaMin < max(kEdgeThreshold * lumaMax, kEdgeThresholdMin)) discard;
    fragColour = vec4(centre, 1.0); // colour writes are off: only the stencil mark counts
#else
    // Perpendicular to the luma gradient: along the edge.
    vec2 along = vec2(-((lumaNW + lumaNE) - (lumaSW + lumaSE)), (lumaNW + lumaSW) - (lumaNE + lumaSE));
    float reduce = max((lumaNW + lumaNE + lumaSW + lumaSE) * 0.25 * kReduceScale, kReduceMin);
    float scale = 1.0 / (min(abs(along.x), abs(along.y)) + reduce);
    vec2 texel = 1.0 / uDestination.zw;
    vec2 uv = (vec2(at) + 0.5) * texel;
    along = clamp(along * scale, vec2(-kSpanMax), vec2(kSpanMax)) * texel;
    vec3 near = 0.5 * (texture(uScene, uv + along * (1.0 / 3.0 - 0.5)).rgb + texture(uScene, uv + along * (2.0 / 3.0 - 0.5)).rgb);
    vec3 wide = 0.5 * near + 0.25 * (texture(uScene, uv - along * 0.5).rgb + texture(uScene, uv + along * 0.5).rgb);
    float lumaWide = luma(wide);
    fragColour = vec4(lumaWide < lumaMin || lumaWide > lumaMax ? near : wide, 1.0);
#endif
}
