// Forward fragment stage (multisampled targets such as the window, and Gouraud everywhere): the
// normal is interpolated, normalized again and turned toward the viewer, then equation (7) is
// evaluated for this fragment (or, with GOURAUD, the vertex colours are interpolated). With
// TEXTURED the part's maps are sampled here and change the material first (texture_maps.glsl).

in vec3 vNormalEye;
#ifdef TEXTURED
in vec4 vTexcoord; // xy the first set, zw the second
in vec4 vTangentEye;
in vec4 vVertexColour; // rgb multiplies the colours, a the opacity
#endif
#if defined(GOURAUD) && defined(TEXTURED)
in vec3 vDiffuseLight;
in vec3 vSpecularLight;
#elif defined(GOURAUD)
in vec3 vColour;
#endif

uniform mat3 uEyeToWorld; // for the normals view, which shows world-space normals
uniform int uMaterialIndex; // the part's material
// 1 in the blended pass: the fragment's alpha is the material's d (times map_d), over what is
// behind; 0 (opaque parts): alpha 1, and map_d is a cut-out.
uniform int uBlended;

out vec4 fragColour;

void main() {
    vec3 P = eyePosition(gl_FragCoord.xy, gl_FragCoord.z);
#ifdef TEXTURED
    vec3 N = viewerSide(P, vNormalEye) * perturbedNormal(vNormalEye, vTangentEye, vTexcoord);
#else
    vec3 N = facingNormal(P, normalize(vNormalEye));
#endif
    Material m = uMaterials[uMaterialIndex];
    vec4 emission = uEmissions[uMaterialIndex];
    float occlusion = 1.0;
    float alpha = uBlended == 1 ? m.shininess.y : 1.0;
#if defined(VIEW_TEXCOORDS) || defined(MAP_VIEW_SLOT)
    alpha = 1.0; // the debug views of the maps show every part opaque
#endif
#ifdef TEXTURED
    MapSamples maps = sampleMaps(vTexcoord);
#ifdef VIEW_MAP_D
    // the map_d view shows the holes' values, not what is behind them
#else
    if (uBlended == 1) {
        alpha *= clamp(maps.d, 0.0, 1.0) * vVertexColour.a;
    } else if (maps.d * vVertexColour.a < uCutBelow) {
        discard; // a cut-out's hole
    }
#endif
    emission.rgb *= maps.ke;
    occlusion = maps.occlusion;
    m = withMaps(m, maps.ka * vVertexColour.rgb, maps.kd * vVertexColour.rgb, maps.ks, maps.ns, maps.metalness, maps.roughness);
#endif
#if defined(VIEW_TEXCOORDS) && defined(TEXTURED)
    fragColour = vec4(fract(vTexcoord.xy), 0.0, 1.0); // u red, v green, repeating past 1
#elif defined(VIEW_TEXCOORDS)
    fragColour = vec4(0.0, 0.0, 0.0, 1.0); // a model without texture coordinates
#elif defined(MAP_VIEW_SLOT)
#ifdef TEXTURED
    vec3 shown = mapView(MAP_VIEW_SLOT, maps, vTexcoord);
#else
    vec3 shown = MAP_VIEW_SLOT == 5 || MAP_VIEW_SLOT == 7 ? vec3(0.0) : MAP_VIEW_SLOT == 6 ? vec3(0.5, 0.5, 1.0) : vec3(1.0);
#endif
    // Colour maps as their colours look (the output's encoding), data as it is.
    fragColour = vec4(MAP_VIEW_SLOT <= 2 || MAP_VIEW_SLOT == 9 ? encodeOutput(shown) : clamp(shown, 0.0, 1.0), 1.0);
#elif defined(VIEW_NORMALS)
    fragColour = vec4(normalize(uEyeToWorld * N) * 0.5 + 0.5, alpha);
#elif defined(GOURAUD) && defined(TEXTURED)
    fragColour = vec4(displayLight(selectView(termsOf(LightSums(vDiffuseLight, vSpecularLight), m), emission, m)), alpha);
#elif defined(GOURAUD)
    fragColour = vec4(displayLight(vColour), alpha);
#else
    fragColour = vec4(displayLight(selectView(phongTerms(P, N, m, occlusion), emission, m)), alpha);
#endif
}
