// First pass of the deferred path: the unit eye-space normal and the depth. The lighting pass
// turns the normal toward the viewer and shades each covered pixel exactly once, however small
// and many the triangles are (the Stanford bunny's are a third of a pixel at 512x512).

in vec3 vNormalEye;

out vec4 normalOut;

void main() {
    normalOut = vec4(normalize(vNormalEye), 0.0);
}
