// Writes a .glb of one UV sphere whose material is what most real glTF assets carry: the factors
// left at 1 and the metal and roughness painted in a metallicRoughnessTexture (B metal, G rough),
// beside a base colour texture. Made at test time for the three.js side by side (peer_cli.sh):
//
//   node make_metal_rough_sphere.mjs OUT.glb [--masked]
//
// The metal texture is eight vertical bands, metal and dielectric by turns; the roughness rises
// from 0.15 at the top of the image to 0.9 at the bottom; the base colour is a warm gold at left
// going to a brick red at right, so a metal band's reflection takes the base colour's tint.
// --masked: the base colour's alpha cuts the sphere (alphaMode MASK, alphaCutoff 0.5, drawn from
// both sides): every other band of 4 texels is 0, the rest runs from 0.3 at the top to 1 at the
// bottom, so the upper third of those bands is cut too and the rest is opaque, however grey.
import { writeFileSync } from "node:fs";
import { PNG } from "pngjs";

const out = process.argv[2];
const masked = process.argv[3] === "--masked";
if (!out || (process.argv[3] && !masked)) {
  console.error("usage: node make_metal_rough_sphere.mjs OUT.glb [--masked]");
  process.exit(2);
}

function png(width, height, texel) {
  const image = new PNG({ width, height });
  for (let y = 0; y < height; ++y)
    for (let x = 0; x < width; ++x) {
      const [r, g, b, a = 255] = texel(x, y);
      const i = (y * width + x) * 4;
      image.data[i] = r;
      image.data[i + 1] = g;
      image.data[i + 2] = b;
      image.data[i + 3] = a;
    }
  return PNG.sync.write(image);
}

const size = 64;
const metalRough = png(size, size, (x, y) => [0, Math.round(255 * (0.15 + (0.75 * y) / (size - 1))), Math.floor(x / 8) % 2 ? 0 : 255]);
const baseColour = png(size, size, (x, y) => {
  const t = x / (size - 1);
  const alpha = !masked ? 255 : Math.floor(x / 4) % 2 ? 0 : Math.round(255 * (0.3 + (0.7 * y) / (size - 1)));
  return [Math.round(230 - 40 * t), Math.round(180 - 120 * t), Math.round(80 - 30 * t), alpha];
});

// The sphere: longitude u from 0 to 1, latitude v from 0 (north pole, glTF's top of the image) to 1.
const rings = 32, segments = 64;
const positions = [], normals = [], uvs = [], indices = [];
for (let i = 0; i <= rings; ++i) {
  const v = i / rings, theta = v * Math.PI;
  for (let j = 0; j <= segments; ++j) {
    const u = j / segments, phi = u * 2 * Math.PI;
    const n = [Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)];
    positions.push(...n);
    normals.push(...n);
    uvs.push(u, v);
  }
}
for (let i = 0; i < rings; ++i)
  for (let j = 0; j < segments; ++j) {
    const a = i * (segments + 1) + j, b = a + segments + 1;
    indices.push(a, b, a + 1, a + 1, b, b + 1);
  }

const chunks = [];
let length = 0;
const views = [];
function view(bytes) {
  const padding = (4 - (length % 4)) % 4;
  if (padding) {
    chunks.push(Buffer.alloc(padding));
    length += padding;
  }
  views.push({ buffer: 0, byteOffset: length, byteLength: bytes.length });
  chunks.push(bytes);
  length += bytes.length;
  return views.length - 1;
}
const floats = (a) => Buffer.from(new Float32Array(a).buffer);
const accessors = [
  { bufferView: view(floats(positions)), componentType: 5126, count: positions.length / 3, type: "VEC3", min: [-1, -1, -1], max: [1, 1, 1] },
  { bufferView: view(floats(normals)), componentType: 5126, count: normals.length / 3, type: "VEC3" },
  { bufferView: view(floats(uvs)), componentType: 5126, count: uvs.length / 2, type: "VEC2" },
  { bufferView: view(Buffer.from(new Uint32Array(indices).buffer)), componentType: 5125, count: indices.length, type: "SCALAR" },
];
const images = [
  { bufferView: view(baseColour), mimeType: "image/png" },
  { bufferView: view(metalRough), mimeType: "image/png" },
];
const gltf = {
  asset: { version: "2.0", generator: "phong-editor tests/js/make_metal_rough_sphere.mjs" },
  scene: 0,
  scenes: [{ nodes: [0] }],
  nodes: [{ name: "sphere", mesh: 0 }],
  meshes: [{ name: "sphere", primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 }, indices: 3, material: 0 }] }],
  materials: [
    {
      name: "painted metal",
      pbrMetallicRoughness: { baseColorTexture: { index: 0 }, metallicRoughnessTexture: { index: 1 } },
      ...(masked ? { alphaMode: "MASK", alphaCutoff: 0.5, doubleSided: true } : {}),
    },
  ],
  textures: [{ source: 0 }, { source: 1 }],
  images,
  accessors,
  bufferViews: views,
  buffers: [{ byteLength: length }],
};
const pad = (buffer, byte) => Buffer.concat([buffer, Buffer.alloc((4 - (buffer.length % 4)) % 4, byte)]);
const json = pad(Buffer.from(JSON.stringify(gltf)), 0x20);
const bin = pad(Buffer.concat(chunks), 0);
const header = Buffer.alloc(12);
header.writeUInt32LE(0x46546c67, 0);
header.writeUInt32LE(2, 4);
header.writeUInt32LE(12 + 8 + json.length + 8 + bin.length, 8);
const chunkHeader = (bytes, type) => {
  const h = Buffer.alloc(8);
  h.writeUInt32LE(bytes.length, 0);
  h.writeUInt32LE(type, 4);
  return h;
};
writeFileSync(out, Buffer.concat([header, chunkHeader(json, 0x4e4f534a), json, chunkHeader(bin, 0x004e4942), bin]));
