// Vertex stage of the Phong renderer. Per fragment (the default), it only carries eye-space
// position and normal; with GOURAUD it evaluates equation (7) here, per vertex, which is what the
// seed's shader really did. Unlike the seed, the normal goes through the normal matrix (the inverse
// transpose of the model-view's 3x3: a direction, w = 0) and is the one used for lighting.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vPositionEye;
out vec3 vNormalEye;
#ifdef GOURAUD
out vec3 vColour;
#endif

void main() {
    vec4 positionEye = uModelView * vec4(aPosition, 1.0);
    vPositionEye = positionEye.xyz;
    vNormalEye = uNormalMatrix * aNormal;
#ifdef GOURAUD
    vec3 N = facingNormal(vPositionEye, normalize(vNormalEye));
    vColour = selectView(phongTerms(vPositionEye, N));
#endif
    gl_Position = uProjection * positionEye;
}
