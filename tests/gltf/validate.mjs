// Validates a .glb or .gltf file with the Khronos glTF-Validator.
//   node tests/gltf/validate.mjs FILE.glb
// Prints every message on stderr ("SEVERITY CODE pointer: message") and one JSON summary on
// stdout. Exits 0 when the report has no errors and no warnings, 1 when it has, 2 when the file
// cannot be read or validated at all.
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import validator from 'gltf-validator';

const SEVERITY = ['ERROR', 'WARNING', 'INFO', 'HINT'];

async function main() {
  const file = process.argv[2];
  if (!file || process.argv.length > 3) {
    console.error('usage: node validate.mjs FILE.glb');
    return 2;
  }
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    return 2;
  }
  let report;
  try {
    report = await validator.validateBytes(bytes, {
      uri: basename(file),
      maxIssues: 0,  // report every issue
      writeTimestamp: false,
    });
  } catch (e) {
    console.error(`${file}: not validated: ${e}`);
    return 2;
  }
  const issues = report.issues;
  for (const m of issues.messages) {
    console.error(`${SEVERITY[m.severity] ?? m.severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
  const summary = {
    file,
    validator: report.validatorVersion,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages.map((m) => ({
      code: m.code, severity: SEVERITY[m.severity] ?? m.severity, pointer: m.pointer ?? '',
      message: m.message,
    })),
    info: report.info,
  };
  console.log(JSON.stringify(summary));
  return issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1;
}

process.exitCode = await main();
