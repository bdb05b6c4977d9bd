// Validates glTF binaries with the Khronos glTF validator: every file must have no error and
// no warning. Usage: node test/validate.mjs FILE.glb...
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node test/validate.mjs FILE.glb...');
  process.exit(2);
}
let failed = 0;
for (const f of files) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(f)), { uri: f, maxIssues: 50 });
  const i = report.issues;
  const info = report.info || {};
  console.log(
    `${f}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints; ` +
      `${info.drawCallCount ?? '?'} draw calls, ${info.totalVertexCount ?? '?'} vertices, ${info.animationCount ?? 0} animations, morph targets: ${info.hasMorphTargets ?? false}, textures: ${info.hasTextures ?? false}`,
  );
  for (const m of i.messages) {
    if (m.severity <= 2) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  }
  if (i.numErrors > 0 || i.numWarnings > 0) failed++;
}
if (failed > 0) {
  console.error(`${failed} of ${files.length} files failed validation`);
  process.exit(1);
}
console.log(`all ${files.length} files valid`);
