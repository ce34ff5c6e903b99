// The picking pass: each fragment writes the index of the part drawn, into an integer target
// read back at the cursor. Rasterised like the shaded pass, so it is exact at part edges.

uniform int uPart;

out int partOut;

void main() {
    partOut = uPart;
}
