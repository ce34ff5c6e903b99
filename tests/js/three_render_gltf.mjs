// Renders a glTF model with three.js, as a glTF viewer does, for the side-by-side comparison with
// our renderer (tests/cli/peer_cli.sh, tests/js/README.md):
//
//   node three_render_gltf.mjs MODEL.gltf|.glb ENVIRONMENT.hdr OUT.png [WIDTHxHEIGHT]
//
// three.js (this folder's pinned copy) draws in Debian's chromium, headless, WebGL2 on SwiftShader,
// driven by puppeteer-core (which downloads nothing: CHROMIUM names the browser, default
// /usr/bin/chromium). The scene is lit by the HDR alone (scene.environment through three's PMREM, no
// lamps; the model's own KHR_lights_punctual lights are dropped, as our --lights-rig none drops
// them), drawn with PBR Neutral and sRGB output over black, framed as our --render frames a glTF
// model: from +Z, azimuth 30 and elevation 25 degrees, the bounding sphere just fitting a 45 degree
// field of view. Files are served from 127.0.0.1 on a port the system picks, and only the model's
// folder, the environment and three's own files are served.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const [modelArg, environmentArg, outArg, sizeArg = '256x256'] = process.argv.slice(2);
if (!modelArg || !environmentArg || !outArg) {
    console.error('usage: node three_render_gltf.mjs MODEL.gltf|.glb ENVIRONMENT.hdr OUT.png [WIDTHxHEIGHT]');
    process.exit(2);
}
const size = /^(\d+)x(\d+)$/.exec(sizeArg);
if (!size) {
    console.error(`three_render_gltf: size "${sizeArg}": expected WIDTHxHEIGHT`);
    process.exit(2);
}
const [width, height] = [Number(size[1]), Number(size[2])];
const model = path.resolve(modelArg);
const environment = path.resolve(environmentArg);
for (const file of [model, environment]) {
    if (!fs.statSync(file, { throwIfNoEntry: false })?.isFile()) {
        console.error(`three_render_gltf: ${file}: not a readable file`);
        process.exit(2);
    }
}

// The URL roots the page may read, each a folder on disk.
const roots = {
    '/three/': path.join(here, 'node_modules/three/'),
    '/model/': path.dirname(model) + path.sep,
    '/environment/': path.dirname(environment) + path.sep,
};
const types = { '.js': 'text/javascript', '.html': 'text/html', '.png': 'image/png', '.jpg': 'image/jpeg',
                '.jpeg': 'image/jpeg', '.gltf': 'model/gltf+json', '.glb': 'model/gltf-binary' };

const page = `<!doctype html><html><body style="margin:0;background:#000">
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { RGBELoader } from 'three/addons/loaders/RGBELoader.js';
window.render = async (modelUrl, environmentUrl, width, height) => {
    const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height);
    renderer.setClearColor(0x000000, 1);
    renderer.toneMapping = THREE.NeutralToneMapping;
    renderer.toneMappingExposure = 1;
    renderer.outputColorSpace = THREE.SRGBColorSpace;
    document.body.appendChild(renderer.domElement);

    const hdr = await new RGBELoader().loadAsync(environmentUrl);
    hdr.mapping = THREE.EquirectangularReflectionMapping;
    const pmrem = new THREE.PMREMGenerator(renderer);
    const scene = new THREE.Scene();
    scene.environment = pmrem.fromEquirectangular(hdr).texture;
    scene.background = null;

    const gltf = await new GLTFLoader().loadAsync(modelUrl);
    const lights = [];
    gltf.scene.traverse((o) => { if (o.isLight) lights.push(o); });
    for (const light of lights) light.removeFromParent();
    scene.add(gltf.scene);

    const sphere = new THREE.Box3().setFromObject(gltf.scene).getBoundingSphere(new THREE.Sphere());
    const fov = 45;
    const camera = new THREE.PerspectiveCamera(fov, width / height, sphere.radius * 0.01, sphere.radius * 10);
    const azimuth = THREE.MathUtils.degToRad(30), elevation = THREE.MathUtils.degToRad(25);
    const direction = new THREE.Vector3(Math.sin(azimuth) * Math.cos(elevation), Math.sin(elevation),
                                        Math.cos(azimuth) * Math.cos(elevation));
    const halfY = THREE.MathUtils.degToRad(fov / 2);
    const halfX = Math.atan(Math.tan(halfY) * width / height);
    const distance = sphere.radius / Math.sin(Math.min(halfX, halfY));
    camera.position.copy(sphere.center).addScaledVector(direction, distance);
    camera.lookAt(sphere.center);
    renderer.render(scene, camera);
    return { png: renderer.domElement.toDataURL('image/png'), lightsDropped: lights.length };
};
window.ready = true;
</script></body></html>`;

const server = http.createServer((request, response) => {
    const url = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    if (url === '/favicon.ico') {
        response.writeHead(204);
        response.end();
        return;
    }
    if (url === '/') {
        response.writeHead(200, { 'content-type': 'text/html' });
        response.end(page);
        return;
    }
    const root = Object.keys(roots).find((prefix) => url.startsWith(prefix));
    const file = root && path.resolve(roots[root], '.' + url.slice(root.length - 1));
    if (!file || !file.startsWith(roots[root]) || !fs.statSync(file, { throwIfNoEntry: false })?.isFile()) {
        response.writeHead(404);
        response.end();
        return;
    }
    response.writeHead(200, { 'content-type': types[path.extname(file).toLowerCase()] ?? 'application/octet-stream' });
    fs.createReadStream(file).pipe(response);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
           `--window-size=${width},${height}`],
});
let status = 0;
try {
    const tab = await browser.newPage();
    const errors = [];
    tab.on('pageerror', (error) => errors.push(String(error)));
    tab.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
    await tab.goto(origin + '/');
    await tab.waitForFunction('window.ready === true', { timeout: 30000 });
    const result = await tab.evaluate((args) => window.render(...args), [
        '/model/' + encodeURIComponent(path.basename(model)),
        '/environment/' + encodeURIComponent(path.basename(environment)), width, height]);
    fs.writeFileSync(outArg, Buffer.from(result.png.split(',')[1], 'base64'));
    if (errors.length) console.error(`three_render_gltf: the page reported: ${errors.join('; ')}`);
    if (result.lightsDropped) console.error(`three_render_gltf: ${result.lightsDropped} light(s) of the model dropped`);
} catch (error) {
    console.error(`three_render_gltf: ${model}: ${error.message ?? error}`);
    status = 1;
} finally {
    await browser.close();
    server.close();
}
process.exit(status);
