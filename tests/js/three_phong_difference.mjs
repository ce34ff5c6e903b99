// How three.js's MeshPhongMaterial differs from the seed's equation (7) for the same exported
// values (color = kd Od, specular = ks Os, shininess = n), computed on a sphere under one light:
//   node three_phong_difference.mjs
// three's terms are read from the installed package's own shader chunks first (the expressions
// below must be there, word for word, or this exits 1: a newer three that changed its Phong is
// noticed, not silently misdescribed). Then, over the visible half of a unit sphere seen from
// (0, 0, 4) with a white point light at (2, 2, 2), no ambient and no falloff, both are evaluated
// per point and summarised. Prints one JSON line per material.
//
// Equation (7), one light:   I = kd Od (N.L) + ks Os (R.V)^n
// three (r160, physically correct lights, the default since r155; its legacy mode multiplied
// every light by pi):        I = (N.L) [ color / pi + F_Schlick(specular, 1, V.H) (1/4) (n/2 + 1)/pi (N.H)^n ]
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const chunks = path.join(path.dirname(fileURLToPath(import.meta.url)), 'node_modules/three/src/renderers/shaders/ShaderChunk');
const premises = [
  ['common.glsl.js', 'return RECIPROCAL_PI * diffuseColor;'],
  ['common.glsl.js', 'float fresnel = exp2( ( - 5.55473 * dotVH - 6.98316 ) * dotVH );'],
  ['common.glsl.js', 'return f0 * ( 1.0 - fresnel ) + ( f90 * fresnel );'],
  ['bsdfs.glsl.js', 'return 0.25;'],
  ['bsdfs.glsl.js', 'return RECIPROCAL_PI * ( shininess * 0.5 + 1.0 ) * pow( dotNH, shininess );'],
  ['bsdfs.glsl.js', 'vec3 F = F_Schlick( specularColor, 1.0, dotVH );'],
  ['lights_phong_pars_fragment.glsl.js', 'vec3 irradiance = dotNL * directLight.color;'],
  ['lights_phong_pars_fragment.glsl.js', 'reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );'],
];
for (const [file, text] of premises) {
  if (!readFileSync(path.join(chunks, file), 'utf8').includes(text)) {
    console.error(`FAIL: three's ${file} no longer holds "${text}": the comparison's model of three is out of date`);
    process.exit(1);
  }
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const unit = (a) => scale(a, 1 / Math.sqrt(dot(a, a)));
const schlick = (f0, vh) => {
  const fresnel = 2 ** ((-5.55473 * vh - 6.98316) * vh);
  return f0 * (1 - fresnel) + fresnel;
};
const luminance = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

// The materials as exported: color = kd Od, specular = ks Os. The built-in Gold (its Kd and Ks,
// core/src/builtin_materials.cpp), the editor's default material, and that at two other n.
const materials = [
  { name: 'Gold', color: [0.75164, 0.60648, 0.22648], specular: [0.628281, 0.555802, 0.366065], n: 51.2 },
  { name: 'default (n 32)', color: [0.64, 0.16, 0.16], specular: [0.5, 0.5, 0.5], n: 32 },
  { name: 'default at n 8', color: [0.64, 0.16, 0.16], specular: [0.5, 0.5, 0.5], n: 8 },
  { name: 'default at n 256', color: [0.64, 0.16, 0.16], specular: [0.5, 0.5, 0.5], n: 256 },
];
const eye = [0, 0, 4], light = [2, 2, 2], side = 512;
for (const m of materials) {
  const { color, specular } = m;
  let points = 0, sumOurs = 0, sumThree = 0, sumAbs = 0, peakOurs = 0, peakThree = 0, diffuseRatio = 0;
  let specPeakOurs = 0, specPeakThree = 0;
  for (let j = 0; j < side; ++j)
    for (let i = 0; i < side; ++i) {
      const x = (2 * (i + 0.5)) / side - 1, y = (2 * (j + 0.5)) / side - 1;
      if (x * x + y * y >= 1) continue;
      const P = [x, y, Math.sqrt(1 - x * x - y * y)]; // the visible hemisphere, sampled evenly in the image
      const N = P, L = unit(sub(light, P)), V = unit(sub(eye, P));
      const nl = Math.max(dot(N, L), 0);
      if (nl <= 0) { ++points; continue; }
      const R = sub(scale(N, 2 * dot(N, L)), L);
      const H = unit([L[0] + V[0], L[1] + V[1], L[2] + V[2]]);
      const rv = Math.max(dot(R, V), 0), nh = Math.max(dot(N, H), 0), vh = Math.max(dot(V, H), 0);
      const ourDiffuse = scale(color, nl), ourSpecular = scale(specular, rv ** m.n);
      const threeDiffuse = scale(color, nl / Math.PI);
      const lobe = 0.25 * (m.n * 0.5 + 1) / Math.PI * nh ** m.n * nl;
      const threeSpecular = specular.map((f0) => schlick(f0, vh) * lobe);
      const ours = luminance(ourDiffuse) + luminance(ourSpecular), three = luminance(threeDiffuse) + luminance(threeSpecular);
      ++points;
      sumOurs += ours; sumThree += three; sumAbs += Math.abs(ours - three);
      peakOurs = Math.max(peakOurs, ours); peakThree = Math.max(peakThree, three);
      specPeakOurs = Math.max(specPeakOurs, luminance(ourSpecular)); specPeakThree = Math.max(specPeakThree, luminance(threeSpecular));
      diffuseRatio = luminance(threeDiffuse) / luminance(ourDiffuse);
    }
  const round = (v) => Number(v.toPrecision(4));
  console.log(JSON.stringify({
    material: m.name,
    diffuse_ratio: round(diffuseRatio),               // three / ours, the same at every point: 1/pi
    specular_peak_ratio: round(specPeakThree / specPeakOurs),
    mean_ours: round(sumOurs / points), mean_three: round(sumThree / points),
    mean_abs_difference: round(sumAbs / points),
    peak_ours: round(peakOurs), peak_three: round(peakThree),
  }));
}
