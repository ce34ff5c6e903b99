// The viewport's running mean (accumulation_target.h), both ways: a jittered frame's texels into
// the mean (the blend, constant alpha 1/k for the k-th frame, makes the mean), and the mean onto
// the destination rectangle (a draw: on llvmpipe a blit from the float texture cost three times
// as much).

uniform sampler2D uFrame; // what is copied: the frame just drawn, or the mean
uniform vec2 uOrigin;     // where the rectangle written starts in its framebuffer
out vec4 fragColour;

void main() {
    // Alpha too: the converged view's mean keeps which pixels hold light (show_radiance.frag).
    fragColour = texelFetch(uFrame, ivec2(gl_FragCoord.xy - uOrigin), 0);
}
