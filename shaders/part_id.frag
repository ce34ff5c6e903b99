// The picking pass: each fragment writes the index of the part drawn, into an integer target
// read back at the cursor. Rasterised like the shaded pass, so it is exact at part edges. With
// TEXTURED a cut-out's hole (texture_maps.glsl's uCutBelow) is not drawn, so a click there picks what is
// behind it, as the shaded pass shows.

#ifdef TEXTURED
in vec4 vTexcoord; // xy the first set, zw the second
in vec4 vVertexColour; // a: the vertex's part of the opacity
#endif

uniform int uPart;

out int partOut;

void main() {
#ifdef TEXTURED
    if (scalarMap(uMapD, 4, vTexcoord) * vVertexColour.a < uCutBelow) discard;
#endif
    partOut = uPart;
}
