// Validates glb files with the Khronos glTF validator; exits 1 when any has an error or a
// warning (infos and hints are printed, not counted).
// usage: node validate_glb.js VALIDATOR_MODULE_DIR FILE.glb [FILE.glb ...]
const fs = require('fs');
const validator = require(process.argv[2]);

async function main(files) {
  let failed = false;
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    const s = report.issues;
    console.log(`gltf-validator ${report.validatorVersion}: ${file}: ${s.numErrors} errors, ` +
                `${s.numWarnings} warnings, ${s.numInfos} infos, ${s.numHints} hints`);
    const severity = ['error', 'warning', 'info', 'hint'];
    for (const m of s.messages) console.log(`  ${severity[m.severity] || m.severity} ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (s.numErrors > 0 || s.numWarnings > 0) failed = true;
  }
  return failed ? 1 : 0;
}

main(process.argv.slice(3)).then((code) => process.exit(code), (e) => {
  console.error(e);
  process.exit(1);
});
