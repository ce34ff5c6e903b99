#pragma once
// A material as three.js's MeshPhongMaterial in three's own JSON (Material.toJSON's format, read
// by THREE.MaterialLoader), for --export-material three. The mapping (docs/file-formats.md,
// "three.js"): color = kd Od and specular = ks Os, as sRGB hex numbers (three's colour management
// reads hex as sRGB); shininess = n; opacity = d (transparent below 1); emissive 0. map_Kd is its
// `map`, map_Ks its `specularMap`, bump its `bumpMap` (bumpScale bm), norm its `normalMap`
// (normalScale [bm, bm]), map_d its `alphaMap`; each texture's repeat and offset are -s and -o.
// Each image is a data URL of its PNG or JPEG bytes (webImage: one inside a glTF file included,
// other kinds encoded as PNG), as three's own toJSON writes images, so the file needs nothing
// beside it; one that cannot be read keeps its path as the url, with a note.
// What three's Phong has no place for (ka Oa, map_Ka, map_Ns) is kept in userData.phong and named
// in `notes`.
#include "phong/core/json_place.h"
#include "phong/core/material.h"

#include <string>
#include <vector>

namespace phong {

struct ThreeExport {
    Json json;
    std::vector<std::string> notes; // what has no three.js meaning, each once
};
ThreeExport materialToThreeJson(const Material& material);

} // namespace phong
