// Equation (7) of the seed, shared by the per-fragment and per-vertex (Gouraud) programs:
//
//   I_p = ka Oa la + sum_l f_l ( kd Od ld (L.N) + ks Os ls (R.V)^n )
//
// Everything here is in eye space: the camera sits at the origin, so V = normalize(-P).
// Diffuse and specular are 0 where L.N <= 0. With BLINN_PHONG, (N.H)^n replaces (R.V)^n.
// Prepended by the renderer: #version, then the variant's #defines: LIGHT_CAPACITY (kMaxLights
// for the lighting programs, 0 for the geometry ones, which read no light), MATERIAL_CAPACITY
// (kMaxMaterials), one of
// ATTENUATION_CONSTANT / ATTENUATION_DISTANCE (none: f = 1), BLINN_PHONG or GOURAUD, VIEW_*,
// SRGB_OUTPUT, SHADOWS (with SHADOW_LAYERS and SHADOWED_LIGHTS) when some light casts shadows,
// MEASURED when some material is drawn from a measured BRDF, and ENVIRONMENT (with
// MEASURED_ENVIRONMENT_SETS) when the scene has an environment.

// One light (app/render/scene_uniforms.h, LightStd140). Without GENERAL_LIGHTS every light is a
// point light with the scene's attenuation and only positionEye.xyz, ld.rgb and ls.rgb are read.
struct Light {
    vec4 positionEye; // xyz: position in eye space, w 1; a directional light: toward it, w 0
    vec4 ld;          // rgb: diffuse intensity; a: the spot cone's scale
    vec4 ls;          // rgb: specular intensity; a: the spot cone's offset (t = cos a scale + offset)
    vec4 axis;        // xyz: the way a spot (or directional) light travels, unit, eye space; w: its shadow slot, or -1
    vec4 falloff;     // c0, c1, c2, k: f = k / max(1, c0 + c1 d + c2 d^2) (the light's own or the scene's)
};

// One program serves every light count: the enabled lights are packed at the front of uLights
// and the loop's bound is a uniform, so adding or removing a light is an upload, never a compile.
// FOR_EACH_LIGHT(F) runs F(i) for each of them (see lightSums).
#if LIGHT_CAPACITY > 0
layout(std140) uniform Lights {
    Light uLights[LIGHT_CAPACITY];
};
uniform int uLightCount; // the enabled lights, 0 to LIGHT_CAPACITY
#define FOR_EACH_LIGHT(F) for (int light_ = 0; light_ < uLightCount; ++light_) { F(light_) }
#else
#define FOR_EACH_LIGHT(F)
#endif

// The scene's materials, indexed by the renderer's material index (the id order of the scene).
// Each colour carries its coefficient in w.
struct Material {
    vec4 ambient;   // rgb: Oa, a: ka
    vec4 diffuse;   // rgb: Od, a: kd
    vec4 specular;  // rgb: Os, a: ks
    vec4 shininess; // x: n, >= 1 so pow(0, n) is defined; y: d, the opacity; z: the measured table, or -1;
                    // w: the energy normalisation's specular constant c (texture_maps.glsl), 0 when off
};

layout(std140) uniform Materials {
    Material uMaterials[MATERIAL_CAPACITY];
};

// Each material's emission Ke (rgb; the material's own block is full at 16 KiB): our extension of
// equation (7), added after the lights, lit by nothing; w: kd where the material is unlit, else -1
// (selectView).
layout(std140) uniform Emissions {
    vec4 uEmissions[MATERIAL_CAPACITY];
};

uniform vec3 uAmbient; // la

uniform float uFatt;         // ATTENUATION_CONSTANT
uniform vec3 uAttenuationC;  // ATTENUATION_DISTANCE: c0, c1, c2

#ifdef SHADOWS
// The shadow maps (app/render/shadow_pass.h): one depth layer per spot or directional light, six
// per point light (a cube's faces, world-aligned, in the order +X -X +Y -Y +Z -Z).
layout(std140) uniform Shadows {
    mat4 uShadowEyeToWorld;              // a point light's face is the world axis its direction is nearest
    mat4 uShadowMatrices[SHADOW_LAYERS]; // eye space to each layer's clip space
    // x: the slot's first layer; y: 1 for a point light's six faces; z: the width of a texel one
    // unit from the light (perspective) or its width (orthographic), world units; w: 1 perspective
    vec4 uShadowSlots[SHADOWED_LIGHTS];
};
uniform sampler2DArrayShadow uShadowMaps; // compared: texture() gives the lit share of a 2 x 2 bilinear footprint

// The share of light in shadow slot `slot` (-1: none) that reaches P, with unit normal N facing
// the viewer and `toLight` the vector toward the light (its direction for a directional light).
// The point is moved off the surface along N by 1.5 to 5.5 texels of the map (normal offset: no
// acne on surfaces at a grazing angle to the light) and the map is read at 3 x 3 taps a texel apart
// (percentage-closer filtering: a soft edge about 3 texels wide).
float shadowVisibility(float slot, vec3 P, vec3 N, vec3 toLight) {
    if (slot < 0.0) return 1.0;
    vec4 s = uShadowSlots[int(slot)];
    float texel = s.w > 0.5 ? s.z * length(toLight) : s.z;
    // More at a grazing angle, where a texel spans more depth along the surface: 1.5 texels
    // plus the tangent of the angle of incidence, at most 4 more.
    float cosine = clamp(dot(N, normalize(toLight)), 0.0, 1.0);
    float grazing = sqrt(1.0 - cosine * cosine) / max(cosine, 0.1);
    vec3 lookedUp = P + N * (texel * (1.5 + min(grazing, 4.0)));
    float layer = s.x;
    if (s.y > 0.5) {
        // The face of the point that is looked up (moved off the surface), so the filter's taps
        // stay inside the face's margin at a seam between two faces.
        vec3 d = mat3(uShadowEyeToWorld) * (lookedUp - (P + toLight)); // from the light, world space
        vec3 a = abs(d);
        layer += a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0.0 : 1.0) : a.y >= a.z ? (d.y >= 0.0 ? 2.0 : 3.0) : (d.z >= 0.0 ? 4.0 : 5.0);
    }
    vec4 clip = uShadowMatrices[int(layer)] * vec4(lookedUp, 1.0);
    vec3 map = clip.xyz / clip.w * 0.5 + 0.5;
    // Past the map's far plane (the ground of a shadow catcher can be): behind everything the
    // map saw, so in shadow where the map holds the model and lit where it holds nothing.
    map.z = min(map.z, 0.999999);
    vec2 step = 1.0 / vec2(textureSize(uShadowMaps, 0).xy);
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            lit += texture(uShadowMaps, vec4(map.xy + vec2(x, y) * step, layer, map.z));
    return lit / 9.0;
}
#endif

struct Terms {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

float attenuation(float d) {
#if defined(ATTENUATION_CONSTANT)
    return uFatt;
#elif defined(ATTENUATION_DISTANCE)
    // min(1, 1/x) == 1/max(1, x) for x > 0, and the right side also covers x == 0.
    return 1.0 / max(1.0, uAttenuationC.x + d * (uAttenuationC.y + d * uAttenuationC.z));
#else
    return 1.0;
#endif
}

// The factor f_l of one light at P before its shadow (attenuation and spot cone; 0 where
// L.N <= 0), the unit vector L toward it, L.N and the vector toward it (its direction for a
// directional light). Branch-free: a light behind the surface is masked out by the factor,
// which a SIMD rasterizer runs faster than a branch.
float unshadowedLightFactor(Light light, vec3 P, vec3 N, out vec3 L, out float NdotL, out vec3 toLight) {
#ifdef GENERAL_LIGHTS
    // Point, spot (w 1) or directional (w 0: the vector toward the light, the same everywhere).
    toLight = light.positionEye.xyz - P * light.positionEye.w;
#else
    toLight = light.positionEye.xyz - P;
#endif
    float squared = dot(toLight, toLight);
    float inverseD = inversesqrt(max(squared, 1e-30));
    L = toLight * inverseD;
    NdotL = dot(N, L);
#ifdef GENERAL_LIGHTS
    float d = squared * inverseD;
    float spot = clamp(dot(-L, light.axis.xyz) * light.ld.a + light.ls.a, 0.0, 1.0);
    float f = light.falloff.w / max(1.0, light.falloff.x + d * (light.falloff.y + d * light.falloff.z)) * spot * spot;
    float lit = NdotL > 0.0 ? f : 0.0;
#else
    float lit = NdotL > 0.0 ? attenuation(squared * inverseD) : 0.0;
#endif
    return lit;
}

// The factor f_l of one light at P, its shadow included, the unit vector L toward it and L.N.
float lightFactor(Light light, vec3 P, vec3 N, out vec3 L, out float NdotL) {
    vec3 toLight;
    float lit = unshadowedLightFactor(light, P, N, L, NdotL, toLight);
#ifdef SHADOWS
    lit *= shadowVisibility(light.axis.w, P, N, toLight);
#endif
    return lit;
}

// One light's share of the two sums. R.V is expanded as 2 (N.L)(N.V) - L.V, so the reflected
// vector is never built.
void addLight(Light light, vec3 P, vec3 N, vec3 V, float shininess, inout vec3 diffuseSum, inout vec3 specularSum) {
    vec3 L;
    float NdotL;
    float lit = lightFactor(light, P, N, L, NdotL);
#ifdef BLINN_PHONG
    float specularCos = dot(N, normalize(L + V));
#else
    float specularCos = 2.0 * NdotL * dot(N, V) - dot(L, V);
#endif
    diffuseSum += (lit * NdotL) * light.ld.rgb;
    specularSum += (lit * pow(max(specularCos, 0.0), shininess)) * light.ls.rgb;
}

#ifdef MEASURED
// The measured BRDFs (app/render/measured_textures.h): MERL tables of 180 x 90 x 90 texels
// (phi_d, theta_d, theta_h), one after another along z.
uniform sampler3D uMeasured;

// The table's value for light L and viewer V about N, at MERL's bin: the same steps as the
// reference's measuredBrdf (core/src/measured_brdf.cpp). Rusinkiewicz's angles in the frame
// whose x axis is the half vector's direction across the surface (its azimuth 0), so only N is
// needed: an isotropic BRDF does not depend on the tangent.
vec3 measuredBrdf(vec3 N, vec3 L, vec3 V, float table) {
    const float halfPi = 1.57079632679;
    vec3 H = normalize(L + V);
    float cosH = clamp(dot(N, H), -1.0, 1.0);
    vec3 across = H - N * cosH;
    float acrossLength = length(across);
    vec3 T = acrossLength > 1e-6 ? across / acrossLength : normalize(cross(N, abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 B = cross(N, T);
    vec3 l = vec3(dot(L, T), dot(L, B), dot(L, N));
    float sinH = sqrt(max(1.0 - cosH * cosH, 0.0));
    // L turned by -theta_h about B: the difference vector.
    vec3 d = vec3(l.x * cosH - l.z * sinH, l.y, l.x * sinH + l.z * cosH);
    float thetaH = acos(cosH);
    float thetaD = acos(clamp(d.z, -1.0, 1.0));
    float phiD = atan(d.y, d.x);
    if (phiD < 0.0) phiD += 2.0 * halfPi;
    int h = clamp(int(sqrt(thetaH / halfPi) * 90.0), 0, 89);
    int dBin = clamp(int(thetaD / halfPi * 90.0), 0, 89);
    int p = clamp(int(phiD / (2.0 * halfPi) * 180.0), 0, 179);
    return texelFetch(uMeasured, ivec3(p, dBin, h + 90 * int(table)), 0).rgb;
}

// One light's share for a measured material: f_l ld (L.N) f_m(L, V), all in the diffuse sum.
void addMeasuredLight(Light light, vec3 P, vec3 N, vec3 V, float table, inout vec3 sum) {
    vec3 L;
    float NdotL;
    float lit = lightFactor(light, P, N, L, NdotL);
    if (lit > 0.0) sum += (lit * NdotL) * light.ld.rgb * measuredBrdf(N, L, V, table);
}
#define ADD_MEASURED_LIGHT(i) addMeasuredLight(uLights[i], P, N, V, table, sum);
#endif

// N: unit normal, already turned toward the viewer; one light's share added to the sums.
#define ADD_LIGHT(i) addLight(uLights[i], P, N, V, shininess, diffuseSum, specularSum);

// The two sums of equation (7) before the material's colours: sum f_l ld (L.N) and
// sum f_l ls (R.V)^n. Kept apart so per-vertex shading of a textured material can interpolate
// them and apply the maps' colours per fragment.
struct LightSums {
    vec3 diffuse;
    vec3 specular;
};
#ifdef ENVIRONMENT
// The environment (phong/core/environment.h): layer k of uEnvironment holds the lobe-weighted
// mean radiance A_k(R) for n = 2^k (k = 0 to 12); between layers A is linear in log2 n.
uniform sampler2DArray uEnvironment;
uniform mat3 uEnvironmentFromEye; // eye space to the image's frame (world, turned back by its rotation)
uniform float uEnvironmentFactor; // intensity times a directional light's Fatt

vec3 lobeMean(vec3 R, float n) {
    const float PI = 3.14159265358979;
    vec3 d = normalize(uEnvironmentFromEye * R);
    vec2 uv = vec2(atan(d.z, d.x) / (2.0 * PI) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / PI + 0.5);
    float level = clamp(log2(max(n, 1.0)), 0.0, 12.0);
    float below = min(floor(level), 11.0);
    return mix(texture(uEnvironment, vec3(uv, below)).rgb, texture(uEnvironment, vec3(uv, below + 1.0)).rgb, level - below);
}

// Every direction a directional light of L(w) dw: E(N) into the diffuse sum, the lobe's
// integral into the specular one (Phong: 2pi / (n + 1) A(R, n); Blinn-Phong's (N.H)^n taken as
// the Phong lobe of n / 4 about R, scaled to its integral 8pi / (n + 2)).
// The share of a lobe of `n` about R that lies above the surface (light from below adds
// nothing; the chain itself has no horizon): uHorizon's row for n, at R's elevation asin(R.N).
// Exact for a uniform environment (lobeShareAbove), close where the light varies slowly.
uniform sampler2D uHorizon;
float aboveHorizon(vec3 R, vec3 N, float n) {
    const float PI = 3.14159265358979;
    const float rows = 48.0; // kHorizonElevations
    float e = asin(clamp(dot(R, N), -1.0, 1.0)) / PI + 0.5;
    float level = clamp(log2(max(n, 1.0)), 0.0, 12.0);
    return texture(uHorizon, vec2((e * (rows - 1.0) + 0.5) / rows, (level + 0.5) / 13.0)).r;
}

// The environment by importance sampling (phong/core/environment_sampling.h: the same tables
// and the same steps): the converged view at rest, and every measured material under an
// environment. uEnvironmentSamples sample sets per pixel in this frame (0: the chain above for
// the Phong lobes); set k of frame uSampleFrame is point uSampleFrame * sets + k of the R2
// sequence (Roberts 2018), shifted per surface point (Cranley-Patterson) so that neighbouring
// pixels' noise is unrelated.
uniform sampler2D uSampleRadiance;    // the distribution's radiance, GL's rows (v up), bilinear
uniform sampler2D uSampleProbability; // each texel's probability, rows from the top
uniform sampler2D uSampleRows;        // the rows' CDF, height x 1
uniform sampler2D uSampleColumns;     // each row's CDF across it, width x height
uniform int uEnvironmentSamples;
uniform int uSampleFrame;

vec2 equirectUv(vec3 d) {
    const float PI = 3.14159265358979;
    return vec2(atan(d.z, d.x) / (2.0 * PI) + 0.5, asin(clamp(d.y, -1.0, 1.0)) / PI + 0.5);
}

vec3 equirectDirection(vec2 uv) {
    const float PI = 3.14159265358979;
    float phi = (uv.x - 0.5) * 2.0 * PI, lat = (uv.y - 0.5) * PI;
    return vec3(cos(lat) * cos(phi), sin(lat), cos(lat) * sin(phi));
}

uint hashBits(uint x) { // Wellons' lowbias32
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

vec2 sequenceShift(vec3 P, uint stream) {
    uint h = hashBits(floatBitsToUint(P.x) ^ hashBits(floatBitsToUint(P.y) ^ hashBits(floatBitsToUint(P.z) + stream)));
    uint g = hashBits(h + 0x9e3779b9u);
    return vec2(float(h >> 8), float(g >> 8)) / 16777216.0;
}

vec2 sequencePoint(vec2 shift, int index) {
    return fract(shift + float(index) * vec2(0.7548776662466927, 0.5698402909980532));
}

// The first index of a CDF row whose value exceeds u (the last when none does).
int firstAbove(sampler2D cdf, int row, int count, float u) {
    int low = 0, high = count - 1;
    while (low < high) {
        int middle = (low + high) / 2;
        if (texelFetch(cdf, ivec2(middle, row), 0).r > u) high = middle;
        else low = middle + 1;
    }
    return low;
}

// The density, per steradian, of picking direction d (the image's frame) by the image.
float imagePdf(vec3 d) {
    const float PI = 3.14159265358979;
    ivec2 size = textureSize(uSampleColumns, 0);
    vec2 uv = equirectUv(d);
    int x = clamp(int(uv.x * float(size.x)), 0, size.x - 1);
    int y = clamp(int((1.0 - uv.y) * float(size.y)), 0, size.y - 1);
    float cosLatitude = sqrt(max(0.0, 1.0 - d.y * d.y));
    return texelFetch(uSampleProbability, ivec2(x, y), 0).r * float(size.x) * float(size.y) /
           (2.0 * PI * PI * max(cosLatitude, 1e-6));
}

// A direction (the image's frame) picked by the image for the uniform point u; its density in pdf.
vec3 sampleImage(vec2 u, out float pdf) {
    ivec2 size = textureSize(uSampleColumns, 0);
    int y = firstAbove(uSampleRows, 0, size.y, u.y);
    float rowBelow = y > 0 ? texelFetch(uSampleRows, ivec2(y - 1, 0), 0).r : 0.0;
    float ty = clamp((u.y - rowBelow) / max(texelFetch(uSampleRows, ivec2(y, 0), 0).r - rowBelow, 1e-30), 0.0, 1.0);
    int x = firstAbove(uSampleColumns, y, size.x, u.x);
    float columnBelow = x > 0 ? texelFetch(uSampleColumns, ivec2(x - 1, y), 0).r : 0.0;
    float tx = clamp((u.x - columnBelow) / max(texelFetch(uSampleColumns, ivec2(x, y), 0).r - columnBelow, 1e-30), 0.0, 1.0);
    vec3 d = equirectDirection(vec2((float(x) + tx) / float(size.x), 1.0 - (float(y) + ty) / float(size.y)));
    pdf = imagePdf(d);
    return d;
}

vec3 sampledRadiance(vec3 imageDirection) { return texture(uSampleRadiance, equirectUv(imageDirection)).rgb; }

// A direction at cos(theta) = cosTheta from unit `axis`, at azimuth 2pi u (Duff et al.'s frame).
vec3 aroundAxis(vec3 axis, float cosTheta, float u) {
    const float PI = 3.14159265358979;
    float sign = axis.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sign + axis.z), b = axis.x * axis.y * a;
    vec3 t = vec3(1.0 + sign * axis.x * axis.x * a, sign * b, -sign * axis.x), s = vec3(b, sign + axis.y * axis.y * a, -axis.y);
    float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta)), phi = 2.0 * PI * u;
    return normalize(t * (sinTheta * cos(phi)) + s * (sinTheta * sin(phi)) + axis * cosTheta);
}

float cosinePdf(vec3 N, vec3 w) { return max(dot(N, w), 0.0) / 3.14159265358979; }

// The specular lobe as a light direction w sees it (0 below the surface), its sampler and density.
float specularLobe(vec3 N, vec3 V, vec3 R, float n, vec3 w) {
    if (dot(N, w) <= 0.0) return 0.0;
#ifdef BLINN_PHONG
    return pow(max(dot(N, normalize(w + V)), 0.0), n);
#else
    return pow(max(dot(R, w), 0.0), n);
#endif
}

float lobePdf(vec3 N, vec3 V, vec3 R, float n, vec3 w) {
    const float PI = 3.14159265358979;
#ifdef BLINN_PHONG
    vec3 sum = w + V;
    if (dot(sum, sum) < 1e-12) return 0.0;
    vec3 H = normalize(sum);
    float NdotH = dot(N, H), VdotH = dot(V, H);
    if (NdotH <= 0.0 || VdotH <= 0.0) return 0.0;
    return (n + 1.0) / (2.0 * PI) * pow(NdotH, n) / (4.0 * VdotH);
#else
    return (n + 1.0) / (2.0 * PI) * pow(max(dot(R, w), 0.0), n);
#endif
}

vec3 sampleLobe(vec3 N, vec3 V, vec3 R, float n, vec2 u) {
#ifdef BLINN_PHONG
    vec3 H = aroundAxis(N, pow(1.0 - u.x, 1.0 / (n + 1.0)), u.y);
    return normalize(2.0 * dot(V, H) * H - V);
#else
    return aroundAxis(R, pow(1.0 - u.x, 1.0 / (n + 1.0)), u.y);
#endif
}

// The diffuse and specular sums' environment light from `sets` sample sets at eye-space point P:
// one direction by the image, one by the cosine, one by the lobe, each weighted by the balance
// heuristic (sampleEnvironmentLight in core, step for step).
void addSampledEnvironment(vec3 P, vec3 N, vec3 V, float n, int sets, inout vec3 diffuseSum, inout vec3 specularSum) {
    mat3 toEye = transpose(uEnvironmentFromEye);
    vec3 R = 2.0 * dot(N, V) * N - V;
    vec2 byImage = sequenceShift(P, 0u), byCosine = sequenceShift(P, 1u), byLobe = sequenceShift(P, 2u);
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    for (int k = 0; k < sets; ++k) {
        int index = uSampleFrame * sets + k;
        float pe;
        vec3 e = sampleImage(sequencePoint(byImage, index), pe);
        vec3 we = toEye * e;
        vec3 le = sampledRadiance(e);
        if (pe > 0.0) {
            diffuse += le * (max(dot(N, we), 0.0) / (pe + cosinePdf(N, we)));
            specular += le * (specularLobe(N, V, R, n, we) / (pe + lobePdf(N, V, R, n, we)));
        }
        vec2 uc = sequencePoint(byCosine, index);
        vec3 wc = aroundAxis(N, sqrt(1.0 - uc.x), uc.y);
        float pc = cosinePdf(N, wc);
        if (pc > 0.0) diffuse += sampledRadiance(uEnvironmentFromEye * wc) * (max(dot(N, wc), 0.0) / (pc + imagePdf(uEnvironmentFromEye * wc)));
        vec3 wl = sampleLobe(N, V, R, n, sequencePoint(byLobe, index));
        float pl = lobePdf(N, V, R, n, wl);
        if (pl > 0.0)
            specular += sampledRadiance(uEnvironmentFromEye * wl) * (specularLobe(N, V, R, n, wl) / (pl + imagePdf(uEnvironmentFromEye * wl)));
    }
    diffuseSum += uEnvironmentFactor / float(sets) * diffuse;
    specularSum += uEnvironmentFactor / float(sets) * specular;
}

#ifdef MEASURED
// integral L(w) f_m(w, V) (N.w) dw by the image and the cosine, as above.
vec3 sampledMeasuredEnvironment(vec3 P, vec3 N, vec3 V, float table, int sets) {
    mat3 toEye = transpose(uEnvironmentFromEye);
    vec2 byImage = sequenceShift(P, 0u), byCosine = sequenceShift(P, 1u);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < sets; ++k) {
        int index = uSampleFrame * sets + k;
        float pe;
        vec3 e = sampleImage(sequencePoint(byImage, index), pe);
        vec3 we = toEye * e;
        float cosine = dot(N, we);
        if (pe > 0.0 && cosine > 0.0) sum += sampledRadiance(e) * measuredBrdf(N, we, V, table) * (cosine / (pe + cosinePdf(N, we)));
        vec2 uc = sequencePoint(byCosine, index);
        vec3 wc = aroundAxis(N, sqrt(1.0 - uc.x), uc.y);
        float pc = cosinePdf(N, wc);
        if (pc > 0.0)
            sum += sampledRadiance(uEnvironmentFromEye * wc) * measuredBrdf(N, wc, V, table) * (dot(N, wc) / (pc + imagePdf(uEnvironmentFromEye * wc)));
    }
    return uEnvironmentFactor / float(sets) * sum;
}
#endif

void addEnvironment(vec3 P, vec3 N, vec3 V, float shininess, inout vec3 diffuseSum, inout vec3 specularSum) {
    if (uEnvironmentSamples > 0) {
        addSampledEnvironment(P, N, V, shininess, uEnvironmentSamples, diffuseSum, specularSum);
        return;
    }
    const float PI = 3.14159265358979;
    vec3 R = 2.0 * dot(N, V) * N - V;
    diffuseSum += uEnvironmentFactor * PI * lobeMean(N, 1.0);
#ifdef BLINN_PHONG
    float n = 0.25 * shininess;
    specularSum += uEnvironmentFactor * 8.0 * PI / (shininess + 2.0) * aboveHorizon(R, N, n) * lobeMean(R, n);
#else
    specularSum += uEnvironmentFactor * 2.0 * PI / (shininess + 1.0) * aboveHorizon(R, N, shininess) * lobeMean(R, shininess);
#endif
}
#endif

// `occlusion` (the occlusion map's, 1 without one) multiplies the environment's diffuse light,
// not the lights': glTF's occlusion is of the indirect light.
LightSums lightSums(vec3 P, vec3 N, float shininess, float occlusion) {
    vec3 V = normalize(-P);
    vec3 diffuseSum = vec3(0.0);
    vec3 specularSum = vec3(0.0);
    FOR_EACH_LIGHT(ADD_LIGHT)
#ifdef ENVIRONMENT
    vec3 environmentDiffuse = vec3(0.0);
    addEnvironment(P, N, V, shininess, environmentDiffuse, specularSum);
    diffuseSum += occlusion * environmentDiffuse;
#endif
    return LightSums(diffuseSum, specularSum);
}

LightSums lightSums(vec3 P, vec3 N, float shininess) { return lightSums(P, N, shininess, 1.0); }

Terms termsOf(LightSums sums, Material m) {
    Terms t;
    t.ambient = m.ambient.a * m.ambient.rgb * uAmbient;
    t.diffuse = m.diffuse.a * m.diffuse.rgb * sums.diffuse;
    t.specular = m.specular.a * m.specular.rgb * sums.specular;
    return t;
}

#ifdef MEASURED
// A measured material (shininess.z: its table, >= 0): the ambient term as for Phong, the lights'
// share through the measured BRDF, reported as diffuse (a measurement has no lobes to tell apart).
Terms measuredTerms(vec3 P, vec3 N, Material m, float occlusion) {
    vec3 V = normalize(-P);
    float table = m.shininess.z;
    vec3 sum = vec3(0.0);
    FOR_EACH_LIGHT(ADD_MEASURED_LIGHT)
#ifdef ENVIRONMENT
    // No lobe to prefilter: always sampled, with a few sets in a plain frame (noisy while the
    // view changes) and as many as the converged view takes at rest.
    sum += occlusion * sampledMeasuredEnvironment(P, N, V, table, max(uEnvironmentSamples, MEASURED_ENVIRONMENT_SETS));
#endif
    return Terms(m.ambient.a * m.ambient.rgb * uAmbient, sum, vec3(0.0));
}
#endif

// The terms at P; `occlusion` multiplies the indirect light (the ambient term and the
// environment's diffuse light), as the occlusion map says.
Terms phongTerms(vec3 P, vec3 N, Material m, float occlusion) {
#ifdef MEASURED
    if (m.shininess.z >= 0.0) {
        Terms t = measuredTerms(P, N, m, occlusion);
        t.ambient *= occlusion;
        return t;
    }
#endif
    Terms t = termsOf(lightSums(P, N, m.shininess.x, occlusion), m);
    t.ambient *= occlusion;
    return t;
}

Terms phongTerms(vec3 P, vec3 N, Material m) { return phongTerms(P, N, m, 1.0); }

// The debug view's choice of terms, before encoding; the full view adds the emission (Ke map_Ke).
vec3 selectView(Terms t, vec3 emission) {
#if defined(VIEW_AMBIENT)
    return t.ambient;
#elif defined(VIEW_DIFFUSE)
    return t.diffuse;
#elif defined(VIEW_SPECULAR)
    return t.specular;
#else
    return t.ambient + t.diffuse + t.specular + emission;
#endif
}

// The view of a material that may be unlit (Material::unlit: glTF's KHR_materials_unlit, MTL's
// illum 0): the Emissions block's w is its kd where it is unlit, -1 where it is lit. An unlit
// surface is its colour kd Od (its maps and the vertex colour already in m) as a light of its
// own, the lights' terms nothing, as the reference's unlitTerms has it.
vec3 selectView(Terms t, vec4 emission, Material m) {
    if (emission.w < 0.0) return selectView(t, emission.rgb);
    return selectView(Terms(vec3(0.0), vec3(0.0), vec3(0.0)), emission.w * m.diffuse.rgb);
}

// The normal turned toward the viewer: open meshes show their inside faces lit.
vec3 facingNormal(vec3 P, vec3 N) {
    return dot(N, -P) < 0.0 ? -N : N;
}
