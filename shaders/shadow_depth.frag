// The shadow pass writes depth only (the rasteriser's, with the pass's polygon offset).

void main() {}
