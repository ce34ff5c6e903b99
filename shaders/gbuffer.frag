// First pass of the deferred path: the unit eye-space normal, the part's material index and the
// depth. The lighting pass turns the normal toward the viewer and shades each covered pixel
// exactly once with its own material, however small and many the triangles are (the Stanford
// bunny's are a third of a pixel at 512x512).

in vec3 vNormalEye;

uniform int uMaterialIndex;

out vec4 normalOut; // xyz: normal, w: material index (exact in a 32-bit float)

void main() {
    normalOut = vec4(normalize(vNormalEye), float(uMaterialIndex));
}
