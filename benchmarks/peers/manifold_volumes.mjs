// Manifold's volumes of the four booleans of one pair, the reference that
// tests/data/reference/manifold_boolean_volumes.tsv stores (written by
// scripts/manifold-reference-volumes.sh; the tests read the file and never need npm):
//   MANIFOLD_3D=.../node_modules/manifold-3d node manifold_volumes.mjs A.off B.off
// prints one line: status, the volumes of A and B as Manifold built them, then those of A u B, A n B,
// A - B and B - A, in full precision. Manifold rounds the input to float32 and collapses faces it
// finds degenerate, so its volumes differ from the doubles'; its operands' volumes tell by how much.
import { readOff } from './off_mesh.mjs';

const [fileA, fileB] = process.argv.slice(2);
const { default: Module } = await import(`${process.env.MANIFOLD_3D}/manifold.js`);
const wasm = await Module();
wasm.setup();
const { Manifold, Mesh } = wasm;
const [a, b] = [fileA, fileB].map((path) => {
  const mesh = new Mesh(readOff(path));
  mesh.merge();  // welds copies of a position, as Manifold's own OBJ import does
  return new Manifold(mesh);
});
const status = [a, b].map((m) => m.status()).find((s) => s !== 'NoError') ?? 'NoError';
const results = [a, b, a.add(b), a.intersect(b), a.subtract(b), b.subtract(a)];
console.log([status, ...results.map((m) => m.volume().toPrecision(17))].join('\t'));
