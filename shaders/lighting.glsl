// Equation (7) of the seed, shared by the per-fragment and per-vertex (Gouraud) programs:
//
//   I_p = ka Oa la + sum_l f_l ( kd Od ld (L.N) + ks Os ls (R.V)^n )
//
// Everything here is in eye space: the camera sits at the origin, so V = normalize(-P).
// Diffuse and specular are 0 where L.N <= 0. With BLINN_PHONG, (N.H)^n replaces (R.V)^n.
// Prepended by the renderer: #version, MAX_LIGHTS and the variant #defines.

struct Light {
    vec4 positionEye; // xyz: position in eye space
    vec4 ld;          // rgb: diffuse intensity
    vec4 ls;          // rgb: specular intensity
};

layout(std140) uniform Lights {
    Light uLights[MAX_LIGHTS];
};
uniform int uLightCount; // enabled lights, packed at the front of uLights

uniform vec3 uAmbient; // la
uniform vec3 uOa;
uniform vec3 uOd;
uniform vec3 uOs;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess; // n, >= 1 so pow(0, n) is defined

uniform int uAttenuationMode;    // 0 none, 1 constant (uFatt), 2 distance (uAttenuationC)
uniform float uFatt;
uniform vec3 uAttenuationC;      // c0, c1, c2

struct Terms {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

float attenuation(float d) {
    if (uAttenuationMode == 1) return uFatt;
    if (uAttenuationMode == 2) return 1.0 / max(1.0, uAttenuationC.x + uAttenuationC.y * d + uAttenuationC.z * d * d);
    return 1.0;
}

// N: unit normal, already turned toward the viewer.
Terms phongTerms(vec3 P, vec3 N) {
    vec3 V = normalize(-P);
    vec3 diffuseSum = vec3(0.0);
    vec3 specularSum = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 toLight = uLights[i].positionEye.xyz - P;
        float d = length(toLight);
        vec3 L = toLight / max(d, 1e-20);
        float NdotL = dot(N, L);
        if (NdotL <= 0.0 || d <= 0.0) continue;
#ifdef BLINN_PHONG
        float specularCos = dot(N, normalize(L + V));
#else
        float specularCos = dot(reflect(-L, N), V);
#endif
        float f = attenuation(d);
        diffuseSum += f * uLights[i].ld.rgb * NdotL;
        specularSum += f * uLights[i].ls.rgb * pow(max(specularCos, 0.0), uShininess);
    }
    Terms t;
    t.ambient = uKa * uOa * uAmbient;
    t.diffuse = uKd * uOd * diffuseSum;
    t.specular = uKs * uOs * specularSum;
    return t;
}

// The debug view's choice of terms, before encoding.
vec3 selectView(Terms t) {
#if defined(VIEW_AMBIENT)
    return t.ambient;
#elif defined(VIEW_DIFFUSE)
    return t.diffuse;
#elif defined(VIEW_SPECULAR)
    return t.specular;
#else
    return t.ambient + t.diffuse + t.specular;
#endif
}

// The normal turned toward the viewer: open meshes show their inside faces lit.
vec3 facingNormal(vec3 P, vec3 N) {
    return dot(N, -P) < 0.0 ? -N : N;
}
