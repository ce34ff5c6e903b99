// Vertex stage of the Phong renderer. Per fragment (the default), it only carries the eye-space
// normal: the fragment stage rebuilds the eye-space position from gl_FragCoord, which saves three
// interpolants per triangle. With GOURAUD it evaluates equation (7) here, per vertex, which is what
// the seed's shader really did. Unlike the seed, the normal goes through the normal matrix (the
// inverse transpose of the model-view's 3x3: a direction, w = 0) and is the one used for lighting.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
uniform int uMaterialIndex; // the part's material

out vec3 vNormalEye;
#ifdef GOURAUD
out vec3 vColour;
#endif

void main() {
    vec4 positionEye = uModelView * vec4(aPosition, 1.0);
    vNormalEye = uNormalMatrix * aNormal;
#ifdef GOURAUD
    vec3 N = facingNormal(positionEye.xyz, normalize(vNormalEye));
    vColour = selectView(phongTerms(positionEye.xyz, N, uMaterials[uMaterialIndex]));
#endif
    gl_Position = uProjection * positionEye;
}
