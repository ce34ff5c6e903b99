// The converged view's mean radiance (viewport_renderer.h) shown as every frame shows light: the
// display transform (display.glsl) applied once, to the mean, not to each sample (the mean of
// tone-mapped samples is not the tone-mapped integral). Alpha tells what each pixel holds:
// 1 light (the model, the environment behind it), 0 the background colour, only encoded as the
// clear is; between the two, at the model's antialiased edges, the two readings are blended.

uniform sampler2D uMean;
uniform vec2 uOrigin; // where the rectangle written starts in its framebuffer
out vec4 fragColour;

void main() {
    vec4 mean = texelFetch(uMean, ivec2(gl_FragCoord.xy - uOrigin), 0);
    vec3 light = displayLight(mean.rgb);
    fragColour = vec4(mix(encodeOutput(mean.rgb), light, clamp(mean.a, 0.0, 1.0)), 1.0);
}
