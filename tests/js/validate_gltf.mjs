// Validates glTF files the editor exported with the Khronos glTF-Validator (the npm package
// `gltf-validator`, pinned in package-lock.json), loading their .bin and images from beside them:
//   node validate_gltf.mjs FILE.gltf|FILE.glb...
// Prints each file's counts as one JSON line and every issue at info level or above; exits 1 when
// any file has an error or a warning (the bar the exports are held to), 0 otherwise.
import validator from 'gltf-validator';
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) => readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const { numErrors, numWarnings, numInfos, numHints } = report.issues;
  console.log(JSON.stringify({ file, errors: numErrors, warnings: numWarnings, infos: numInfos, hints: numHints }));
  for (const m of report.issues.messages)
    if (m.severity <= 2) console.log(`  ${['error', 'warning', 'info'][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  if (numErrors > 0 || numWarnings > 0) failed = true;
}
process.exit(failed ? 1 : 0);
