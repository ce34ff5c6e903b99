// Fragment stage: the normal is interpolated, normalized again and turned toward the viewer,
// then equation (7) is evaluated for this fragment (or, with GOURAUD, the vertex colours are
// interpolated). The output is clamped to [0,1] and, with SRGB_OUTPUT, sRGB-encoded.

in vec3 vPositionEye;
in vec3 vNormalEye;
#ifdef GOURAUD
in vec3 vColour;
#endif

uniform mat3 uEyeToWorld; // for the normals view, which shows world-space normals

out vec4 fragColour;

vec3 encodeOutput(vec3 c) {
    c = clamp(c, 0.0, 1.0);
#ifdef SRGB_OUTPUT
    c = mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#endif
    return c;
}

void main() {
    vec3 N = facingNormal(vPositionEye, normalize(vNormalEye));
#if defined(VIEW_NORMALS)
    fragColour = vec4(normalize(uEyeToWorld * N) * 0.5 + 0.5, 1.0);
#elif defined(GOURAUD)
    fragColour = vec4(encodeOutput(vColour), 1.0);
#else
    fragColour = vec4(encodeOutput(selectView(phongTerms(vPositionEye, N))), 1.0);
#endif
}
