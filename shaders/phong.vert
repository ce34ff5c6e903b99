// Vertex stage of the Phong renderer. Per fragment (the default), it only carries the eye-space
// normal: the fragment stage rebuilds the eye-space position from gl_FragCoord, which saves three
// interpolants per triangle. With GOURAUD it evaluates equation (7) here, per vertex, which is what
// the seed's shader really did. Unlike the seed, the normal goes through the normal matrix (the
// inverse transpose of the model-view's 3x3: a direction, w = 0) and is the one used for lighting.
// With TEXTURED it passes the texture coordinates and the tangent frame on (and, for GOURAUD, the
// light sums: the maps' colours multiply them per fragment, as fixed-function GL's modulate did;
// the lighting is done at the vertices, where bump and normal maps cannot reach it).

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
#ifdef TEXTURED
layout(location = 2) in vec2 aTexcoord;
layout(location = 3) in vec4 aTangent; // xyz along u, w the bitangent's sign (mesh.h's computeTangents)
layout(location = 4) in vec4 aColour;  // the vertex colour (white where the mesh has none)
layout(location = 5) in vec2 aTexcoord1; // the second set (the first where the mesh has no second)
out vec4 vTexcoord; // xy the first set, zw the second (texture_maps.glsl)
out vec4 vVertexColour; // rgb multiplies the colours, a the opacity
out vec4 vTangentEye;
out vec3 vPositionEye; // the G-buffer pass's side of the surface (texture_maps.glsl, viewerSide)
#endif

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform int uMaterialIndex; // the part's material

out vec3 vNormalEye;
#if defined(GOURAUD) && defined(TEXTURED)
out vec3 vDiffuseLight;  // the light sums at the vertex; the maps' colours are applied per fragment
out vec3 vSpecularLight;
#elif defined(GOURAUD)
out vec3 vColour;
#endif

void main() {
    vec4 positionEye = uModelView * vec4(aPosition, 1.0);
    vNormalEye = uNormalMatrix * aNormal;
#ifdef TEXTURED
    vTexcoord = vec4(aTexcoord, aTexcoord1);
    vVertexColour = aColour;
    vPositionEye = positionEye.xyz;
    // A tangent is a direction along the surface: it goes through the model-view itself (the
    // normal through its inverse transpose). A mirroring transform turns the bitangent around.
    mat3 modelView3 = mat3(uModelView);
    vTangentEye = vec4(modelView3 * aTangent.xyz, determinant(modelView3) < 0.0 ? -aTangent.w : aTangent.w);
#endif
#if defined(GOURAUD) && defined(TEXTURED)
    // n map_Ns at the vertex (a vertex stage samples the base level), as n is used there.
    vec3 N = facingNormal(positionEye.xyz, normalize(vNormalEye));
    float shininess = uMaterials[uMaterialIndex].shininess.x;
    if (hasMap(3)) shininess = max(1.0, shininess * scalarMap(uMapNs, 3, vec4(aTexcoord, aTexcoord1)));
    LightSums sums = lightSums(positionEye.xyz, N, shininess);
    vDiffuseLight = sums.diffuse;
    vSpecularLight = sums.specular;
#elif defined(GOURAUD)
    vec3 N = facingNormal(positionEye.xyz, normalize(vNormalEye));
    vColour = selectView(phongTerms(positionEye.xyz, N, uMaterials[uMaterialIndex]), uEmissions[uMaterialIndex], uMaterials[uMaterialIndex]);
#endif
    gl_Position = uProjection * positionEye;
}
