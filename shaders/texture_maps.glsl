// A part's texture maps (core/include/phong/core/texture_map.h), for the programs compiled with
// TEXTURED: the forward program and the G-buffer pass sample them per fragment. The MTL rule: a
// map's value multiplies its colour or scalar (Oa map_Ka, Od map_Kd, Os map_Ks, n map_Ns); map_d
// is a cut-out (a fragment where it is under one half is discarded).
//
// Slots, in kMapSlots order: 0 Ka, 1 Kd, 2 Ks, 3 Ns, 4 d. Colour maps are sRGB textures (the GL
// decodes each texel to linear before filtering); scalar maps are linear, their channel picked by
// uMapChannel (-imfchan: the weights of r, g, b, a). Per slot: uMapTransform = (-s u v, -o u v),
// uMapRange = (-mm base, gain). A slot whose bit is clear in uMapMask reads as 1.

uniform sampler2D uMapKa;
uniform sampler2D uMapKd;
uniform sampler2D uMapKs;
uniform sampler2D uMapNs;
uniform sampler2D uMapD;
uniform int uMapMask;
uniform vec4 uMapTransform[5];
uniform vec4 uMapChannel[5];
uniform vec2 uMapRange[5];

struct MapSamples {
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float ns;
    float d;
};

bool hasMap(int slot) { return (uMapMask & (1 << slot)) != 0; }

vec2 mapCoordinates(int slot, vec2 uv) { return uv * uMapTransform[slot].xy + uMapTransform[slot].zw; }

vec3 colourMap(sampler2D map, int slot, vec2 uv) {
    if (!hasMap(slot)) return vec3(1.0);
    return uMapRange[slot].x + uMapRange[slot].y * texture(map, mapCoordinates(slot, uv)).rgb;
}

float scalarMap(sampler2D map, int slot, vec2 uv) {
    if (!hasMap(slot)) return 1.0;
    return uMapRange[slot].x + uMapRange[slot].y * dot(texture(map, mapCoordinates(slot, uv)), uMapChannel[slot]);
}

MapSamples sampleMaps(vec2 uv) {
    MapSamples s;
    s.ka = colourMap(uMapKa, 0, uv);
    s.kd = colourMap(uMapKd, 1, uv);
    s.ks = colourMap(uMapKs, 2, uv);
    s.ns = scalarMap(uMapNs, 3, uv);
    s.d = scalarMap(uMapD, 4, uv);
    return s;
}

// The material at this point: each map times its term; n map_Ns is kept at least 1, as n is.
Material withMaps(Material m, vec3 ka, vec3 kd, vec3 ks, float ns) {
    m.ambient.rgb *= ka;
    m.diffuse.rgb *= kd;
    m.specular.rgb *= ks;
    m.shininess.x = max(1.0, m.shininess.x * ns);
    return m;
}
