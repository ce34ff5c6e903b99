// Fragment stage: the normal is interpolated, normalized again and turned toward the viewer,
// then equation (7) is evaluated for this fragment (or, with GOURAUD, the vertex colours are
// interpolated). The output is clamped to [0,1] and, with SRGB_OUTPUT, sRGB-encoded.

in vec3 vNormalEye;
#ifdef GOURAUD
in vec3 vColour;
#endif

uniform mat3 uEyeToWorld;         // for the normals view, which shows world-space normals
uniform mat4 uInverseProjection;  // window coordinates back to eye space
uniform vec4 uViewport;           // x, y, width, height

out vec4 fragColour;

// The eye-space point of this fragment: its window position and depth, unprojected.
vec3 eyePosition() {
    vec3 ndc = vec3((gl_FragCoord.xy - uViewport.xy) / uViewport.zw, gl_FragCoord.z) * 2.0 - 1.0;
    vec4 p = uInverseProjection * vec4(ndc, 1.0);
    return p.xyz / p.w;
}

vec3 encodeOutput(vec3 c) {
    c = clamp(c, 0.0, 1.0);
#ifdef SRGB_OUTPUT
    c = mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#endif
    return c;
}

void main() {
    vec3 P = eyePosition();
    vec3 N = facingNormal(P, normalize(vNormalEye));
#if defined(VIEW_NORMALS)
    fragColour = vec4(normalize(uEyeToWorld * N) * 0.5 + 0.5, 1.0);
#elif defined(GOURAUD)
    fragColour = vec4(encodeOutput(vColour), 1.0);
#else
    fragColour = vec4(encodeOutput(selectView(phongTerms(P, N))), 1.0);
#endif
}
