// The picking pass: each fragment writes the index of the part drawn, into an integer target
// read back at the cursor. Rasterised like the shaded pass, so it is exact at part edges. With
// TEXTURED a cut-out's hole (map_d under one half) is not drawn, so a click there picks what is
// behind it, as the shaded pass shows.

#ifdef TEXTURED
in vec4 vTexcoord; // xy the first set, zw the second
#endif

uniform int uPart;

out int partOut;

void main() {
#ifdef TEXTURED
    if (scalarMap(uMapD, 4, vTexcoord) < 0.5) discard;
#endif
    partOut = uPart;
}
