// Runs Khronos' glTF-Validator (the npm package gltf-validator) over each file named on the
// command line and fails when any has an error or a warning: one line per file, then its
// issues. Usage: node validate_gltf.js VALIDATOR_DIR FILE...
// VALIDATOR_DIR holds node_modules/gltf-validator (third_party/install-deps.sh puts it there).
"use strict";
const fs = require("fs");
const path = require("path");

const [validatorDir, ...files] = process.argv.slice(2);
if (!validatorDir || files.length === 0) {
    console.error("usage: node validate_gltf.js VALIDATOR_DIR FILE...");
    process.exit(2);
}
const validator = require(path.resolve(validatorDir, "node_modules", "gltf-validator"));

async function validate(file) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
        uri: path.basename(file),
        maxIssues: 100,
        externalResourceFunction: (uri) =>
            fs.promises.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))),
    });
    const { numErrors, numWarnings, messages } = report.issues;
    console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings`);
    for (const m of messages)
        if (m.severity <= 1) console.log(`  ${m.severity === 0 ? "error" : "warning"} ${m.code} at ${m.pointer || "-"}: ${m.message}`);
    return numErrors + numWarnings === 0;
}

(async () => {
    let clean = true;
    for (const file of files) {
        try {
            clean = (await validate(file)) && clean;
        } catch (e) {
            console.log(`${file}: the validator failed: ${e}`);
            clean = false;
        }
    }
    process.exit(clean ? 0 : 1);
})();
