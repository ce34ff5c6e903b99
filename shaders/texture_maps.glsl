// A part's texture maps (core/include/phong/core/texture_map.h), for the programs compiled with
// TEXTURED: the forward program and the G-buffer pass sample them per fragment. The MTL rule: a
// map's value multiplies its colour or scalar (Oa map_Ka, Od map_Kd, Os map_Ks, n map_Ns); map_d
// is a cut-out (a fragment where it is under uCutBelow, one half unless the material has an alpha
// cutoff, is discarded). The metal-roughness maps give
// values, not factors (texture_map.h): map_Pm the metalness, map_Pr the roughness n is made from.
//
// Slots, in kMapSlots order: 0 Ka, 1 Kd, 2 Ks, 3 Ns, 4 d, 5 bump, 6 norm, 7 Pm, 8 Pr, 9 Ke,
// 10 occlusion. Colour maps are sRGB
// textures (the GL decodes each texel to linear before filtering); scalar maps are linear, their
// channel picked by uMapChannel (-imfchan: the weights of r, g, b, a). Per slot: uMapTransform =
// (-s u v, -o u v), uMapRotation = (cos, sin) of the rotation between them (glTF's texture
// rotation; (1, 0) for none), uMapRange = (-mm base, gain), for bump (0, -bm gain) and for norm (0, -bm).
// The texture coordinates arrive as a vec4, uvs: xy the first set, zw the second (glTF's
// TEXCOORD_1; the first again where the mesh has no second); a slot whose bit is set in
// uMapTexCoord1 reads the second (TextureMap::texCoord).
// A slot whose bit is clear in uMapMask reads as 1 (bump and norm: the normal is left alone; Pm
// reads 0, no metal, and Pr -1, no roughness: the material's n).

uniform sampler2D uMapKa;
uniform sampler2D uMapKd;
uniform sampler2D uMapKs;
uniform sampler2D uMapNs;
uniform sampler2D uMapD;
uniform sampler2D uMapBump;
uniform sampler2D uMapNorm;
uniform sampler2D uMapPm;
uniform sampler2D uMapPr;
uniform sampler2D uMapKe;
uniform sampler2D uMapOcclusion;
uniform int uMapMask;
uniform int uMapTexCoord1;
uniform vec4 uMapTransform[11];
uniform vec2 uMapRotation[11];
uniform vec4 uMapChannel[11];
uniform vec2 uMapRange[11];
// The opaque passes' cut-out rule: a fragment where map_d times the vertex colour's alpha is
// under uCutBelow is discarded. 0.5 for a map_d of 0s and 1s; a material with an alpha cutoff c
// has c / d (so d map_d alpha < c is the hole), set with the part's maps whether it has any or not.
uniform float uCutBelow;

struct MapSamples {
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float ns;
    float d;
    float metalness; // 0 without map_Pm
    float roughness; // -1 without map_Pr
    vec3 ke;
    float occlusion; // the indirect light's factor: the ambient term's and the environment's diffuse
};

bool hasMap(int slot) { return (uMapMask & (1 << slot)) != 0; }

vec2 mapCoordinates(int slot, vec4 uvs) {
    vec2 uv = (uMapTexCoord1 & (1 << slot)) != 0 ? uvs.zw : uvs.xy;
    vec2 s = uv * uMapTransform[slot].xy;
    vec2 r = uMapRotation[slot];
    return vec2(r.x * s.x - r.y * s.y, r.y * s.x + r.x * s.y) + uMapTransform[slot].zw;
}

// A rotated image's s and t axes in the frame (T, B): turned by minus its rotation.
void mapAxes(int slot, inout vec3 T, inout vec3 B) {
    vec2 r = vec2(uMapRotation[slot].x, -uMapRotation[slot].y);
    vec3 t = r.x * T + r.y * B;
    B = -r.y * T + r.x * B;
    T = t;
}

// A colour map's rgb; given an -imfchan (uMapChannel not zero), that one channel as a grey (the
// GL has decoded r, g and b from sRGB; alpha is linear), as the core's TexelRead::ColourChannel.
vec3 colourMap(sampler2D map, int slot, vec4 uv) {
    if (!hasMap(slot)) return vec3(1.0);
    vec4 texel = texture(map, mapCoordinates(slot, uv));
    vec4 channel = uMapChannel[slot];
    vec3 value = channel == vec4(0.0) ? texel.rgb : vec3(dot(texel, channel));
    return uMapRange[slot].x + uMapRange[slot].y * value;
}

float scalarMap(sampler2D map, int slot, vec4 uv) {
    if (!hasMap(slot)) return 1.0;
    return uMapRange[slot].x + uMapRange[slot].y * dot(texture(map, mapCoordinates(slot, uv)), uMapChannel[slot]);
}

MapSamples sampleMaps(vec4 uv) {
    MapSamples s;
    s.ka = colourMap(uMapKa, 0, uv);
    s.kd = colourMap(uMapKd, 1, uv);
    s.ks = colourMap(uMapKs, 2, uv);
    s.ns = scalarMap(uMapNs, 3, uv);
    s.d = scalarMap(uMapD, 4, uv);
    s.metalness = hasMap(7) ? clamp(scalarMap(uMapPm, 7, uv), 0.0, 1.0) : 0.0;
    s.roughness = hasMap(8) ? clamp(scalarMap(uMapPr, 8, uv), 0.0, 1.0) : -1.0;
    s.ke = colourMap(uMapKe, 9, uv);
    s.occlusion = clamp(scalarMap(uMapOcclusion, 10, uv), 0.0, 1.0);
    return s;
}

// gltf_materials.h's shininessFromRoughness: the Phong exponent of GGX's width alpha = r^2.
float shininessFromRoughness(float r) {
    float alpha = r * r;
    return alpha <= 0.0 ? 1000000.0 : clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 1000000.0);
}

// The material at this point (core's materialAt): each map times its term (the vertex colour,
// mesh.h, multiplies Oa and Od with map_Ka and map_Kd: the callers pass ka and kd times it); map_Pr's roughness in
// place of n, then n map_Ns kept at least 1, as n is; last map_Pm's metalness (withMetalness).
// The coefficients carry the energy normalisation (lobeScale): shininess.w is its specular
// constant c, the lobe's scale (n + c) / (c pi), 0 when it is off; a texel's own n rescales it,
// as the CPU reference's lobeScale of materialAt's n does.
Material withMaps(Material m, vec3 ka, vec3 kd, vec3 ks, float ns, float metalness, float roughness) {
    m.ambient.rgb *= ka;
    m.diffuse.rgb *= kd;
    m.specular.rgb *= ks;
    float n = roughness >= 0.0 ? shininessFromRoughness(roughness) : m.shininess.x;
    n = max(1.0, n * ns);
    float c = m.shininess.w;
    if (c > 0.0 && n != m.shininess.x) m.specular.a *= (n + c) / (m.shininess.x + c);
    m.shininess.x = n;
    if (metalness > 0.0) {
        const float kPi = 3.14159265358979;
        float diffuseScale = c > 0.0 ? 1.0 / kPi : 1.0;
        float specularScale = c > 0.0 ? (n + c) / (c * kPi) : 1.0;
        vec3 base = m.diffuse.rgb * (m.diffuse.a / diffuseScale);
        vec3 dielectric = m.specular.rgb * (m.specular.a / specularScale);
        m.specular = vec4(mix(dielectric, base, metalness), specularScale);
        m.diffuse.a *= 1.0 - metalness;
        m.ambient.a *= 1.0 - metalness;
    }
    return m;
}

// Which side of the surface the viewer at the origin sees, from the interpolated normal: +1 the
// side it points to, -1 the other. The mapped normal is turned by this, not by its own direction:
// at a bump's rim the mapped normal may face away from the viewer on the side it sees, and is
// then dark (as the real rim would be), not lit from behind.
float viewerSide(vec3 P, vec3 interpolatedNormal) { return dot(interpolatedNormal, -P) < 0.0 ? -1.0 : 1.0; }

float bumpHeight(vec2 st) { return dot(texture(uMapBump, st), uMapChannel[5]); }

// A map alone, for the map views (core's mapViewColour): its value at uv, or what no map means
// (1 for the colour and scalar maps, a height of 0, the flat normal's (0.5, 0.5, 1)). The bump
// map's height and the normal map's texels as stored, before -bm.
vec3 mapView(int slot, MapSamples maps, vec4 uv) {
    if (slot == 0) return maps.ka;
    if (slot == 1) return maps.kd;
    if (slot == 2) return maps.ks;
    if (slot == 3) return vec3(maps.ns);
    if (slot == 4) return vec3(maps.d);
    if (slot == 5) return hasMap(5) ? vec3(bumpHeight(mapCoordinates(5, uv))) : vec3(0.0);
    if (slot == 7) return vec3(maps.metalness);
    if (slot == 8) return vec3(hasMap(8) ? maps.roughness : 1.0);
    if (slot == 9) return maps.ke;
    if (slot == 10) return vec3(maps.occlusion);
    return hasMap(6) ? texture(uMapNorm, mapCoordinates(6, uv)).rgb : vec3(0.5, 0.5, 1.0);
}

// The normal the part's normal and bump maps make of the interpolated normal N (eye space, not
// normalised) in the tangent frame `tangent` (xyz along u, w the bitangent's sign), by
// core/include/phong/core/normal_maps.h's rule: the normal map's tangent-space vector first, in
// the interpolated frame as MikkTSpace bakes it, then the bump map's slope per texel (central
// differences one base-level texel apart) tilting it. Unit length.
vec3 perturbedNormal(vec3 N, vec4 tangent, vec4 uv) {
    vec3 T = tangent.xyz;
    if (hasMap(6)) {
        vec3 B = tangent.w * cross(N, T);
        vec3 Ts = T;
        mapAxes(6, Ts, B);
        vec3 v = texture(uMapNorm, mapCoordinates(6, uv)).rgb * 2.0 - 1.0;
        N = uMapRange[6].y * (v.x * Ts + v.y * B) + v.z * N;
    }
    N = normalize(N);
    if (hasMap(5)) {
        T = normalize(T - N * dot(N, T));
        vec3 B = tangent.w * cross(N, T);
        mapAxes(5, T, B);
        vec2 st = mapCoordinates(5, uv);
        vec2 texel = 1.0 / vec2(textureSize(uMapBump, 0));
        float ds = 0.5 * (bumpHeight(st + vec2(texel.x, 0.0)) - bumpHeight(st - vec2(texel.x, 0.0)));
        float dt = 0.5 * (bumpHeight(st + vec2(0.0, texel.y)) - bumpHeight(st - vec2(0.0, texel.y)));
        N = normalize(N - uMapRange[5].y * (ds * T + dt * B));
    }
    return N;
}
