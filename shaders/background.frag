// The environment behind the model (Environment::background): the direction through each pixel
// read from one level of the prefiltered chain, times the intensity, shown as light is shown.

uniform sampler2DArray uEnvironment;
uniform mat3 uEnvironmentFromEye;
uniform float uLayer;     // 12: the image (n = 4096); 6: blurred (n = 64)
uniform float uIntensity;

out vec4 fragColour;

void main() {
    const float PI = 3.14159265358979;
    vec3 d = normalize(uEnvironmentFromEye * eyePosition(gl_FragCoord.xy, 1.0));
    vec2 uv = vec2(atan(d.z, d.x) / (2.0 * PI) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / PI + 0.5);
    fragColour = vec4(displayLight(uIntensity * texture(uEnvironment, vec3(uv, uLayer)).rgb), 1.0);
}
