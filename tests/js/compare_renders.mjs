// Compares two renders of one model by statistics that do not depend on exact framing
// (tests/cli/peer_cli.sh): over each image's model pixels (any channel above 0: both are drawn
// over black), the mean colour in CIELAB and the median lightness.
//
//   node compare_renders.mjs OURS.png THEIRS.png
//
// prints one JSON object: {"ours": {"pixels", "lab", "median_L"}, "theirs": {...},
// "delta_e": the CIE76 distance between the two means, "delta_median_L": ours minus theirs}.
// The images are sRGB-encoded 8-bit PNGs; CIELAB is taken under D65 (sRGB's white).
import fs from 'node:fs';
import { PNG } from 'pngjs';

const decodeSrgb = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const labF = (t) => (t > (6 / 29) ** 3 ? Math.cbrt(t) : t / (3 * (6 / 29) ** 2) + 4 / 29);

function lab(r8, g8, b8) {
    const [r, g, b] = [r8, g8, b8].map((c) => decodeSrgb(c / 255));
    // linear sRGB to XYZ (IEC 61966-2-1), relative to the D65 white.
    const x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
    const y = 0.2126729 * r + 0.7151522 * g + 0.072175 * b;
    const z = (0.0193339 * r + 0.119192 * g + 0.9503041 * b) / 1.08883;
    const [fx, fy, fz] = [x, y, z].map(labF);
    return [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)];
}

function statistics(file) {
    let png;
    try {
        png = PNG.sync.read(fs.readFileSync(file));
    } catch (error) {
        console.error(`compare_renders: ${file}: ${error.message}`);
        process.exit(2);
    }
    const sum = [0, 0, 0];
    const lightness = [];
    for (let i = 0; i < png.data.length; i += 4) {
        const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
        if (r === 0 && g === 0 && b === 0) continue;
        const c = lab(r, g, b);
        for (let k = 0; k < 3; ++k) sum[k] += c[k];
        lightness.push(c[0]);
    }
    if (lightness.length === 0) {
        console.error(`compare_renders: ${file}: no model pixels (the image is black)`);
        process.exit(1);
    }
    lightness.sort((a, b) => a - b);
    const round = (v) => Math.round(v * 100) / 100;
    return { pixels: lightness.length, lab: sum.map((s) => round(s / lightness.length)),
             median_L: round(lightness[Math.floor(lightness.length / 2)]) };
}

const [oursFile, theirsFile] = process.argv.slice(2);
if (!oursFile || !theirsFile) {
    console.error('usage: node compare_renders.mjs OURS.png THEIRS.png');
    process.exit(2);
}
const ours = statistics(oursFile);
const theirs = statistics(theirsFile);
const deltaE = Math.hypot(...ours.lab.map((v, k) => v - theirs.lab[k]));
console.log(JSON.stringify({ ours, theirs, delta_e: Math.round(deltaE * 100) / 100,
                             delta_median_L: Math.round((ours.median_L - theirs.median_L) * 100) / 100 }));
