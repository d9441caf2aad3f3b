// Validates glTF files with the Khronos glTF-Validator (npm package gltf-validator, which scripts/setup.sh
// installs into tools/node_modules; it is a library, not a command):
//
//   node tests/interop/validate_gltf.mjs [--no-infos] [--validator DIR] FILE.glb|FILE.gltf ...
//
// A .gltf's external buffers (.bin) are loaded relative to it. Prints, per file, the counts of errors,
// warnings, infos and hints and every message; exits 0 when no file has an error or a warning (nor an info,
// with --no-infos), 1 otherwise, 2 on usage errors or when the validator cannot be loaded.
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
let strictInfos = false;
let validatorDir = path.resolve(here, "../../tools/node_modules/gltf-validator");
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--no-infos") strictInfos = true;
  else if (args[i] === "--validator") validatorDir = path.resolve(args[++i] ?? "");
  else files.push(args[i]);
}
if (files.length === 0) {
  console.error("usage: node validate_gltf.mjs [--no-infos] [--validator DIR] FILE.glb|FILE.gltf ...");
  process.exit(2);
}

let validator;
try {
  validator = createRequire(import.meta.url)(validatorDir);
} catch (e) {
  console.error(`cannot load the glTF validator from ${validatorDir} (run scripts/setup.sh): ${e.message}`);
  process.exit(2);
}

const severityName = ["error", "warning", "info", "hint"];
let failed = 0;
for (const file of files) {
  const full = path.resolve(file);
  let report;
  try {
    report = await validator.validateBytes(new Uint8Array(fs.readFileSync(full)), {
      uri: path.basename(full),
      maxIssues: 0,  // unlimited
      writeTimestamp: false,
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          fs.readFile(path.resolve(path.dirname(full), decodeURIComponent(uri)), (err, data) =>
            err ? reject(err.toString()) : resolve(new Uint8Array(data)));
        }),
    });
  } catch (e) {
    console.log(`GLTF_VALIDATOR ${file}: validator could not read it: ${e}`);
    ++failed;
    continue;
  }
  const is = report.issues;
  const bad = is.numErrors > 0 || is.numWarnings > 0 || (strictInfos && is.numInfos > 0);
  const info = report.info || {};
  console.log(`GLTF_VALIDATOR ${file}: ${is.numErrors} errors, ${is.numWarnings} warnings, ${is.numInfos} infos, ` +
              `${is.numHints} hints (validator ${report.validatorVersion}; ${info.drawCallCount ?? "?"} draw calls, ` +
              `${info.totalVertexCount ?? "?"} vertices, ${info.animationCount ?? "?"} animations, ` +
              `${info.maxInfluences ?? "?"} max influences)${bad ? " FAILED" : ""}`);
  for (const m of is.messages)
    console.log(`  ${severityName[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? m.offset ?? ""}: ${m.message}`);
  if (bad) ++failed;
}
process.exit(failed ? 1 : 0);
