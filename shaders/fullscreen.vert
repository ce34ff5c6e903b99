// One triangle covering the viewport, from gl_VertexID alone (no vertex buffer), just in front of
// the far plane: with the depth test GREATER it reaches only pixels that the scene covers.

void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.999998, 1.0);
}
