// node validate.cjs FILE...: runs the Khronos glTF-Validator on each file; prints its counts; exits 1 on any error.
// External buffers and images are read relative to the file's folder, as a glTF reader finds them.
const fs = require('fs');
const path = require('path');
const npm = process.env.KEYFRAMER_NPM || path.join(__dirname, '../../build/npm');
let validator;
try {
  validator = require(path.join(npm, 'node_modules/gltf-validator'));
} catch (e) {
  // One line, not Node's stack trace: the validator is installed by the set-up script.
  console.error(`validate.cjs: the Khronos glTF-Validator is not installed in ${npm}; run tools/setup.sh`);
  process.exit(2);
}

(async () => {
  let failed = false;
  for (const file of process.argv.slice(2)) {
    const externalResourceFunction = (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      });
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {uri: file, externalResourceFunction});
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) {
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
    }
    if (i.numErrors > 0) failed = true;
  }
  process.exit(failed ? 1 : 0);
})().catch((e) => { console.error(`validate.cjs: ${e.message || e}`); process.exit(2); });
