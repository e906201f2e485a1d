// Runs the Khronos glTF validator on one file and prints its report's issues as JSON
// ({numErrors, numWarnings, numInfos, numHints, messages: [{code, message, severity, pointer}]}).
// Exit status: 0 when validated (whatever it found), 2 when the validator could not run.
const fs = require('fs');
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('gltf-validator is not installed (make deps installs it into build/npm): ' + e.message);
  process.exit(2);
}
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {uri: file, maxIssues: 200})
  .then((report) => console.log(JSON.stringify(report.issues)))
  .catch((error) => { console.error('validation failed: ' + error); process.exit(2); });
