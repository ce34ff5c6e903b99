// The selected part's outline: over a full-screen triangle, pixels outside the part's mask
// (drawn first, in the part's silhouette) but within uRadius pixels of it take uColour.

uniform sampler2D uMask;
uniform vec4 uViewport; // x, y, width, height of the target rectangle
uniform float uRadius;
uniform vec4 uColour;

out vec4 fragColour;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy - uViewport.xy);
    ivec2 last = ivec2(uViewport.zw) - 1;
    if (texelFetch(uMask, texel, 0).r > 0.5) discard;
    int r = int(uRadius);
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) {
            if (x * x + y * y > r * r) continue;
            if (texelFetch(uMask, clamp(texel + ivec2(x, y), ivec2(0), last), 0).r > 0.5) {
                fragColour = uColour;
                return;
            }
        }
    discard;
}
