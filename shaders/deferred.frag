// Lighting pass of the deferred path: equation (7) once per covered pixel, from the G-buffer's
// normal, material index and depth. The same functions as the forward path, so the two agree to the last bit of
// the depth buffer's precision. With TEXTURED the G-buffer also holds the maps' values at the
// pixel (gbuffer.frag), which change the material as the forward path's do.

uniform sampler2D uNormals;
uniform sampler2D uDepth;
#ifdef TEXTURED
uniform sampler2D uDiffuseMaps;
uniform sampler2D uSpecularMaps;
uniform sampler2D uAmbientMaps;
uniform sampler2D uEmissionMaps;
#endif
uniform mat3 uEyeToWorld;

out vec4 fragColour;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy - uViewport.xy);
    vec3 P = eyePosition(gl_FragCoord.xy, texelFetch(uDepth, texel, 0).r);
    vec4 normalAndMaterial = texelFetch(uNormals, texel, 0);
#ifdef TEXTURED
    vec3 N = normalAndMaterial.xyz; // turned toward the viewer by the G-buffer pass (viewerSide)
#else
    vec3 N = facingNormal(P, normalAndMaterial.xyz);
#endif
    Material m = uMaterials[int(normalAndMaterial.w)];
    vec4 emission = uEmissions[int(normalAndMaterial.w)];
#ifdef TEXTURED
    vec4 diffuseAndShininess = texelFetch(uDiffuseMaps, texel, 0);
    vec4 specularAndMetalness = texelFetch(uSpecularMaps, texel, 0);
    vec4 ambientAndRoughness = texelFetch(uAmbientMaps, texel, 0);
    m = withMaps(m, ambientAndRoughness.rgb, diffuseAndShininess.rgb, specularAndMetalness.rgb, diffuseAndShininess.a,
                 specularAndMetalness.a, ambientAndRoughness.a);
    vec4 emissionAndOcclusion = texelFetch(uEmissionMaps, texel, 0);
    emission.rgb *= emissionAndOcclusion.rgb;
    float occlusion = emissionAndOcclusion.a;
#else
    float occlusion = 1.0;
#endif
#if defined(VIEW_NORMALS)
    fragColour = vec4(normalize(uEyeToWorld * N) * 0.5 + 0.5, 1.0);
#else
    fragColour = vec4(displayLight(selectView(phongTerms(P, N, m, occlusion), emission, m)), 1.0);
#endif
}
