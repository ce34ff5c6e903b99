// Reads a material the editor exported for three.js (--export-material three) with three's own
// MaterialLoader (the npm package `three`, pinned in package-lock.json), and checks what three
// made of it against the values it was exported from (a JSON file of the expected phong values:
// Od, kd, Os, ks, n, d, and optionally the maps' repeat and bm), so the mapping is checked by a
// program nobody here wrote:
//   node check_three_material.mjs EXPORTED.json EXPECTED.json
import * as THREE from 'three';
import { readFileSync } from 'node:fs';

const [exportedPath, expectedPath] = process.argv.slice(2);
const json = JSON.parse(readFileSync(exportedPath, 'utf8'));
const want = JSON.parse(readFileSync(expectedPath, 'utf8'));
const fail = (message) => {
  console.error(`FAIL ${exportedPath}: ${message}`);
  process.exit(1);
};

// MaterialLoader resolves map uuids through the textures it is given (ObjectLoader's job in a
// scene file); a Texture per entry, with the entry's repeat and offset, stands in for the images.
const textures = {};
for (const t of json.textures ?? []) {
  const texture = new THREE.Texture();
  texture.uuid = t.uuid;
  texture.name = t.name;
  texture.repeat.fromArray(t.repeat);
  texture.offset.fromArray(t.offset);
  textures[t.uuid] = texture;
}
const material = new THREE.MaterialLoader().setTextures(textures).parse(json);
if (!material.isMeshPhongMaterial) fail(`a ${material.type}, not a MeshPhongMaterial`);

// three keeps colours linear (its working colour space) and reads hex as sRGB: what it holds is
// kd Od and ks Os within 8-bit sRGB rounding.
const near = (a, b, tolerance) => Math.abs(a - b) <= tolerance;
const checkColour = (name, colour, k, O) => {
  ['r', 'g', 'b'].forEach((c, i) => {
    if (!near(colour[c], k * O[i], 0.006)) fail(`${name}.${c} is ${colour[c]}, expected ${k * O[i]}`);
  });
};
checkColour('color', material.color, want.kd, want.Od);
checkColour('specular', material.specular, want.ks, want.Os);
if (!near(material.shininess, want.n, 1e-4)) fail(`shininess ${material.shininess}, expected ${want.n}`);
if (!near(material.opacity, want.d, 1e-6)) fail(`opacity ${material.opacity}, expected ${want.d}`);
if (material.transparent !== (want.d < 1 || !!want.alphaMap)) fail(`transparent ${material.transparent}`);
if (material.emissive.getHex() !== 0) fail('emissive is not black');
if (want.map) {
  if (!material.map) fail('no map');
  if (material.map.name !== want.map.path) fail(`map is ${material.map.name}, expected ${want.map.path}`);
  if (!near(material.map.repeat.x, want.map.repeat[0], 1e-6) || !near(material.map.repeat.y, want.map.repeat[1], 1e-6))
    fail(`map repeat ${material.map.repeat.toArray()}`);
  // The image as three's toJSON writes one: a data URL of the file's bytes (Node's own base64),
  // or, where none could be made, the path.
  const texture = (json.textures ?? []).find((t) => t.uuid === json.map);
  const image = (json.images ?? []).find((i) => texture && i.uuid === texture.image);
  if (!image) fail('the map names no image');
  const url = want.map.imageFile
    ? `data:${want.map.mimeType};base64,${readFileSync(want.map.imageFile).toString('base64')}`
    : want.map.path;
  if (image.url !== url) fail(`the map's image url is ${image.url.slice(0, 80)}..., expected ${url.slice(0, 80)}...`);
} else if (material.map) fail('a map where none was expected');
if (want.bumpScale !== undefined) {
  if (!material.bumpMap) fail('no bumpMap');
  if (!near(material.bumpScale, want.bumpScale, 1e-6)) fail(`bumpScale ${material.bumpScale}, expected ${want.bumpScale}`);
}
console.log(`ok ${exportedPath}: ${material.type} "${material.name}"`);
