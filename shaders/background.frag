// What is behind the model, drawn before it: with ENVIRONMENT_BACKGROUND the direction through
// each pixel read from one level of the prefiltered chain, times the intensity, shown as light is
// shown; else the scene's background colour, only encoded (as the clear is).
//
// With SHADOW_CATCHER (composed after lighting.glsl) an invisible ground, the plane
// uGroundEye, darkens what is behind it by the share of its light that shadows take: the ground
// is taken as a white surface of equation (7), lit by la, the lights and the environment, and
//   share = (la + s (sum_l f_l ld (L.N) v_l + E)) / (la + s (sum_l f_l ld (L.N) + E))
// per channel, v_l the light's visibility (shadowVisibility), E the environment's diffuse light
// (which casts no shadow) and s the diffuse lobe's scale. Lit ground shows what is behind
// unchanged; the renderer draws this only while the eye is above the ground, where the ground
// can never hide the model (app/render/background_pass.h).

#ifdef ENVIRONMENT_BACKGROUND
uniform sampler2DArray uBackgroundImage; // the environment's chain (the unit uEnvironment is on)
uniform mat3 uBackgroundFromEye;
uniform float uLayer;     // 12: the image (n = 4096); 6: blurred (n = 64)
uniform float uIntensity;
#endif
uniform vec3 uBackground; // the scene's colour, linear

#ifdef SHADOW_CATCHER
uniform vec4 uGroundEye;       // the ground plane in eye space: dot(xyz, P) + w = 0, xyz its unit up
uniform float uDiffuseScale;   // s: 1, or 1/pi with energy normalisation

vec3 groundShare(vec3 P, vec3 N) {
    vec3 lit = vec3(0.0), visible = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L, toLight;
        float NdotL;
        vec3 e = unshadowedLightFactor(uLights[i], P, N, L, NdotL, toLight) * max(NdotL, 0.0) * uLights[i].ld.rgb;
        lit += e;
#ifdef SHADOWS
        visible += e * shadowVisibility(uLights[i].axis.w, P, N, toLight);
#else
        visible += e;
#endif
    }
    vec3 unshadowed = uAmbient, shadowed = uAmbient;
#ifdef ENVIRONMENT
    const float PI = 3.14159265358979;
    vec3 environment = uEnvironmentFactor * PI * lobeMean(N, 1.0);
    unshadowed += uDiffuseScale * environment;
    shadowed += uDiffuseScale * environment;
#endif
    unshadowed += uDiffuseScale * lit;
    shadowed += uDiffuseScale * visible;
    return vec3(unshadowed.r > 0.0 ? shadowed.r / unshadowed.r : 1.0, unshadowed.g > 0.0 ? shadowed.g / unshadowed.g : 1.0,
                unshadowed.b > 0.0 ? shadowed.b / unshadowed.b : 1.0);
}
#endif

out vec4 fragColour;

void main() {
    vec3 ray = eyePosition(gl_FragCoord.xy, 1.0);
    vec3 share = vec3(1.0);
#ifdef SHADOW_CATCHER
    // Where the ray from the eye meets the ground (the eye is above it: w > 0).
    float along = dot(uGroundEye.xyz, ray);
    if (along < 0.0) share = groundShare(ray * (-uGroundEye.w / along), uGroundEye.xyz);
#endif
#ifdef ENVIRONMENT_BACKGROUND
    const float PI = 3.14159265358979;
    vec3 d = normalize(uBackgroundFromEye * ray);
    vec2 uv = vec2(atan(d.z, d.x) / (2.0 * PI) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / PI + 0.5);
    fragColour = vec4(displayLight(share * uIntensity * texture(uBackgroundImage, vec3(uv, uLayer)).rgb), 1.0);
#else
    // Accumulating radiance, the colour is kept apart (alpha 0): it is encoded, never tone-mapped.
    fragColour = uLinearRadiance != 0 ? vec4(share * uBackground, 0.0) : vec4(encodeOutput(share * uBackground), 1.0);
#endif
}
