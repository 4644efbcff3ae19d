#!/usr/bin/env node
// Validates a .glb/.gltf with the Khronos glTF validator (installed by scripts/install-deps.sh into
// .tools/node_modules). Usage: node validate_gltf.js VALIDATOR_DIR FILE. Prints the issue counts
// and every error/warning; exit 0 = no errors, 1 = errors, 2 = failure (viewers.md §7).
const fs = require('fs');
const path = require('path');
const [validatorDir, file] = process.argv.slice(2);
if (!validatorDir || !file) {
  console.error('usage: validate_gltf.js VALIDATOR_DIR FILE');
  process.exit(2);
}
let validator;
try {
  validator = require(path.resolve(validatorDir));
} catch (e) {
  console.error('cannot load gltf-validator from ' + validatorDir + ': ' + e.message);
  process.exit(2);
}
const bytes = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(bytes, {
  uri: path.basename(file),
  externalResourceFunction: (uri) => new Promise((resolve, reject) => {
    fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, data) => err ? reject(err) : resolve(new Uint8Array(data)));
  }),
}).then((report) => {
  const i = report.issues;
  console.log(`errors ${i.numErrors} warnings ${i.numWarnings} infos ${i.numInfos} hints ${i.numHints}`);
  for (const m of i.messages) if (m.severity <= 1) console.log(`${m.severity === 0 ? 'ERROR' : 'WARNING'} ${m.code} ${m.pointer || ''} ${m.message}`);
  process.exit(i.numErrors > 0 ? 1 : 0);
}).catch((e) => {
  console.error('validation failed: ' + e);
  process.exit(2);
});
