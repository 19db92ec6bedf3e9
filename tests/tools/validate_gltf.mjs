// Validates glTF files (.glb or .gltf) with the Khronos glTF validator, the acceptance check of
// slamm's exports (DESIGN.md section 5): prints each file's error, warning, info and hint
// counts and its first messages; exits 1 when any file has an error (or, with --strict, a
// warning), 2 when a file cannot be read or the validator cannot be loaded.
//
//   node tests/tools/validate_gltf.mjs [--strict] FILE...
//
// The validator is the npm package gltf-validator that cmake/setup-debian.sh installs into the
// repository's tools/node_modules; SLAMM_GLTF_VALIDATOR=<package folder> points elsewhere.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const validatorDir = process.env.SLAMM_GLTF_VALIDATOR ||
    path.resolve(here, '..', '..', 'tools', 'node_modules', 'gltf-validator');
const severities = ['error', 'warning', 'info', 'hint'];
const shownMessages = 10;

const args = process.argv.slice(2);
const strict = args.includes('--strict');
const files = args.filter((a) => a !== '--strict');
if (files.length === 0) {
  console.error('usage: validate_gltf.mjs [--strict] FILE...');
  process.exit(2);
}

let validator;
try {
  validator = createRequire(import.meta.url)(validatorDir);
} catch (e) {
  console.error(`validate_gltf: cannot load gltf-validator from ${validatorDir} ` +
                `(run cmake/setup-debian.sh): ${e.message}`);
  process.exit(2);
}

let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = await readFile(file);
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    process.exit(2);
  }
  let report;
  try {
    // maxIssues 0: report every issue, so the counts are exact.
    report = await validator.validateBytes(new Uint8Array(bytes), {
      uri: path.basename(file),
      maxIssues: 0,
      // A .glb written by slamm is self-contained; any external reference is a failure.
      externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
    });
  } catch (e) {
    // Rejection means the bytes are not recognisable as glTF or GLB at all.
    console.error(`${file}: not a glTF asset: ${e}`);
    failed = true;
    continue;
  }
  const issues = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}: numErrors ${issues.numErrors}, ` +
              `numWarnings ${issues.numWarnings}, numInfos ${issues.numInfos}, numHints ${issues.numHints}`);
  for (const m of issues.messages.slice(0, shownMessages)) {
    console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? m.offset ?? ''}: ${m.message}`);
  }
  if (issues.messages.length > shownMessages) {
    console.log(`  ... ${issues.messages.length - shownMessages} more`);
  }
  if (issues.numErrors > 0 || (strict && issues.numWarnings > 0)) failed = true;
}
process.exit(failed ? 1 : 0);
