// The OFF reader the Manifold scripts share: OFF as meshpro writes it (counts, points, "n a b c ..."
// faces; '#' comments allowed), as the arrays of Manifold's Mesh. A polygon becomes a fan of
// triangles around its first corner, as meshpro's exact path splits a convex polygon.
import { readFileSync } from 'node:fs';

export function readOff(path) {
  const words = readFileSync(path, 'latin1').replace(/#[^\n]*/g, '').split(/\s+/).filter((w) => w.length);
  let i = words[0].endsWith('OFF') ? 1 : 0;
  const nv = Number(words[i++]), nf = Number(words[i++]);
  i++;  // edge count
  const vertProperties = new Float32Array(3 * nv);
  for (let k = 0; k < 3 * nv; ++k) vertProperties[k] = Number(words[i++]);
  const triangles = [];
  for (let f = 0; f < nf; ++f) {
    const n = Number(words[i++]);
    if (!(n >= 3)) throw new Error(`${path}: face ${f} has ${words[i - 1]} corners`);
    const corners = words.slice(i, i + n).map(Number);
    i += n;
    for (let k = 1; k + 1 < n; ++k) triangles.push(corners[0], corners[k], corners[k + 1]);
  }
  const triVerts = Uint32Array.from(triangles);
  return { numProp: 3, vertProperties, triVerts };
}
