// Manifold (npm's manifold-3d, its WASM build) on the same OFF files as meshpro's booleans: the
// manifolds built from the meshes and the boolean timed apart, medians of the repetitions, in this
// process alone. Appends CSV rows in the harness's format (see benchmarks/harness.h):
//   MANIFOLD_3D=.../node_modules/manifold-3d node manifold_boolean.mjs A.off B.off OPERATION INPUT_NAME REPETITIONS CSV
// OPERATION is union, intersection or difference. Manifold computes lazily: the boolean is
// forced by asking for the result's triangle count.
import { appendFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { readOff } from './off_mesh.mjs';

const [fileA, fileB, operation, inputName, repetitionsText, csv] = process.argv.slice(2);
const repetitions = Number(repetitionsText);
const { default: Module } = await import(`${process.env.MANIFOLD_3D}/manifold.js`);

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const wasm = await Module();
wasm.setup();
const { Manifold, Mesh } = wasm;
const meshes = [readOff(fileA), readOff(fileB)];
const faces = (meshes[0].triVerts.length + meshes[1].triVerts.length) / 3;
const build = [], boolean = [];
let outputFaces = 0, status = 'ok';
try {
  for (let r = 0; r < repetitions; ++r) {
    const t0 = performance.now();
    const [a, b] = meshes.map((m) => new Manifold(new Mesh(m)));
    const t1 = performance.now();
    const result = operation === 'union' ? a.add(b) : operation === 'intersection' ? a.intersect(b) : a.subtract(b);
    outputFaces = result.numTri();
    const t2 = performance.now();
    if (a.status() !== 'NoError' || b.status() !== 'NoError') status = 'failed';
    build.push((t1 - t0) / 1000);
    boolean.push((t2 - t1) / 1000);
    for (const m of [a, b, result]) m.delete();
  }
} catch (e) {
  console.error(`  manifold-3d ${operation} ${inputName} failed: ${e.message}`);
  status = 'failed';
}
const peakMb = process.resourceUsage().maxRSS / 1024;
const rows = [['Manifold build', build], ['Manifold boolean', boolean]].map(([tool, times]) =>
    [operation, inputName, faces, tool, times.length ? median(times) : 0, peakMb, outputFaces, repetitions, status, ''].join(','));
appendFileSync(csv, rows.join('\n') + '\n');
for (const row of rows) console.log('  ' + row);
