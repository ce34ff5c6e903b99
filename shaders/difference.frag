// The A/B compare's difference view: each pixel's largest channel difference between the two
// images, times a gain, as a heat colour: black where they agree, then red, yellow and white
// (white is a difference of 1/gain). The gain and its scale are shown in the View panel.

uniform sampler2D uA;      // the held state (A), the destination rectangle's size
uniform sampler2D uB;      // the current state (B)
uniform vec4 uDestination; // x, y, width, height of the rectangle written, in its framebuffer
uniform float uGain;

out vec4 fragColour;

vec3 heat(float t) {
    return clamp(vec3(3.0 * t, 3.0 * t - 1.0, 3.0 * t - 2.0), 0.0, 1.0);
}

void main() {
    ivec2 at = ivec2(gl_FragCoord.xy - uDestination.xy);
    vec3 d = abs(texelFetch(uA, at, 0).rgb - texelFetch(uB, at, 0).rgb);
    fragColour = vec4(heat(max(d.r, max(d.g, d.b)) * uGain), 1.0);
}
