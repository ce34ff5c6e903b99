// First pass of the deferred path: the unit eye-space normal, the part's material index and the
// depth. The lighting pass turns the normal toward the viewer and shades each covered pixel
// exactly once with its own material, however small and many the triangles are (the Stanford
// bunny's are a third of a pixel at 512x512).
//
// With TEXTURED (a scene with maps) the maps are sampled here, where the geometry gives the
// texture coordinates their derivatives (mip selection), and their values go to three more
// targets; the lighting pass multiplies them in. The texture coordinates go to a fourth, for
// reading surfaces back (the pixel inspector, the fit). Parts without maps write ones. The normal
// written is the one the bump and normal maps make.

in vec3 vNormalEye;
#ifdef TEXTURED
in vec4 vTexcoord; // xy the first set, zw the second
in vec4 vVertexColour; // rgb multiplies the colours, a the opacity
in vec4 vTangentEye;
in vec3 vPositionEye;
#endif

uniform int uMaterialIndex;

layout(location = 0) out vec4 normalOut; // xyz: normal, w: material index (exact in a 32-bit float)
#ifdef TEXTURED
layout(location = 1) out vec4 diffuseMapOut;  // rgb: map_Kd times the vertex colour, a: map_Ns
layout(location = 2) out vec4 specularMapOut; // rgb: map_Ks, a: map_Pm's metalness (0 without)
layout(location = 3) out vec4 ambientMapOut;  // rgb: map_Ka times the vertex colour, a: map_Pr's roughness (-1 without)
layout(location = 4) out vec4 texcoordOut; // both sets (an RG target keeps the first)
layout(location = 5) out vec4 emissionMapOut; // rgb: map_Ke, a: the occlusion map
layout(location = 6) out vec4 vertexColourOut; // the vertex colour, for the probe (drawn only there)
#endif

void main() {
#ifdef TEXTURED
    MapSamples maps = sampleMaps(vTexcoord);
    if (maps.d * vVertexColour.a < uCutBelow) discard; // a cut-out's hole: what is behind shows
    diffuseMapOut = vec4(maps.kd * vVertexColour.rgb, maps.ns);
    specularMapOut = vec4(maps.ks, maps.metalness);
    ambientMapOut = vec4(maps.ka * vVertexColour.rgb, maps.roughness);
    texcoordOut = vTexcoord;
    emissionMapOut = vec4(maps.ke, maps.occlusion);
    vertexColourOut = vVertexColour;
    // Bump and normal maps applied, turned toward the viewer's side here (viewerSide): the
    // lighting pass takes it as it is.
    normalOut = vec4(viewerSide(vPositionEye, vNormalEye) * perturbedNormal(vNormalEye, vTangentEye, vTexcoord), float(uMaterialIndex));
#else
    normalOut = vec4(normalize(vNormalEye), float(uMaterialIndex));
#endif
}
