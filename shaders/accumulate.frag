// One jittered frame into the viewport's running mean (accumulation_target.h): the frame's texel
// as it is; the blend (constant alpha 1/k for the k-th frame) makes the mean.

uniform sampler2D uFrame;  // the frame just drawn, the accumulation's size
out vec4 fragColour;

void main() {
    fragColour = vec4(texelFetch(uFrame, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
}
