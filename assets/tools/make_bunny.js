// Converts the Stanford bunny of the npm package `bunny` (public domain,
// 1839 vertices, 3674 triangles, closed and consistently wound) into
// assets/bunny.gltf: one mesh, unit height standing on y = 0, centred in x
// and z, with area-weighted normals and the buffer embedded as base64.
//
//   npm install bunny && node assets/tools/make_bunny.js
//
// The output is committed; this script is only needed to make it again.
'use strict';
const fs = require('fs');
const path = require('path');
const bunny = require('bunny');

const P = bunny.positions, C = bunny.cells;
const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (const p of P) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
const scale = 1 / (hi[1] - lo[1]);
const centre = [(lo[0] + hi[0]) / 2, lo[1], (lo[2] + hi[2]) / 2];
const pos = P.map(p => p.map((v, k) => (v - centre[k]) * scale));

// Closedness: every undirected edge in exactly two triangles, once each way.
const uses = new Map();
for (const c of C) for (let k = 0; k < 3; k++) {
  const key = c[k] + ',' + c[(k + 1) % 3];
  if (uses.has(key)) throw new Error('edge ' + key + ' is used twice in the same direction');
  uses.set(key, 1);
}
for (const key of uses.keys()) {
  const [a, b] = key.split(',');
  if (!uses.has(b + ',' + a)) throw new Error('edge ' + key + ' has no opposite: the mesh is open');
}

const nrm = pos.map(() => [0, 0, 0]);
for (const [a, b, c] of C) {
  const e1 = pos[b].map((v, k) => v - pos[a][k]), e2 = pos[c].map((v, k) => v - pos[a][k]);
  const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
  for (const i of [a, b, c]) for (let k = 0; k < 3; k++) nrm[i][k] += n[k];
}
for (const n of nrm) { const l = Math.hypot(...n); for (let k = 0; k < 3; k++) n[k] /= l; }

const nv = pos.length, ni = C.length * 3;
const posBytes = nv * 12, idxBytes = ni * 2, idxPad = (4 - (idxBytes % 4)) % 4;
const buf = Buffer.alloc(2 * posBytes + idxBytes + idxPad);
pos.forEach((p, i) => p.forEach((v, k) => buf.writeFloatLE(v, i * 12 + k * 4)));
nrm.forEach((n, i) => n.forEach((v, k) => buf.writeFloatLE(v, posBytes + i * 12 + k * 4)));
C.flat().forEach((v, i) => buf.writeUInt16LE(v, 2 * posBytes + i * 2));
const pmin = [0, 1, 2].map(k => Math.min(...pos.map(p => Math.fround(p[k]))));
const pmax = [0, 1, 2].map(k => Math.max(...pos.map(p => Math.fround(p[k]))));

const gltf = {
  asset: { version: '2.0', generator: 'shadelab assets/tools/make_bunny.js',
           copyright: 'Stanford bunny: Stanford Computer Graphics Laboratory; npm package bunny, public domain' },
  scene: 0, scenes: [{ nodes: [0] }], nodes: [{ name: 'bunny', mesh: 0 }],
  meshes: [{ name: 'bunny', primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, mode: 4 }] }],
  buffers: [{ byteLength: buf.length, uri: 'data:application/octet-stream;base64,' + buf.toString('base64') }],
  bufferViews: [
    { buffer: 0, byteOffset: 0, byteLength: posBytes, target: 34962 },
    { buffer: 0, byteOffset: posBytes, byteLength: posBytes, target: 34962 },
    { buffer: 0, byteOffset: 2 * posBytes, byteLength: idxBytes, target: 34963 },
  ],
  accessors: [
    { bufferView: 0, componentType: 5126, count: nv, type: 'VEC3', min: pmin, max: pmax },
    { bufferView: 1, componentType: 5126, count: nv, type: 'VEC3' },
    { bufferView: 2, componentType: 5123, count: ni, type: 'SCALAR' },
  ],
};
const out = path.join(__dirname, '..', 'bunny.gltf');
fs.writeFileSync(out, JSON.stringify(gltf) + '\n');
console.log('wrote', out, nv, 'vertices', C.length, 'triangles');
