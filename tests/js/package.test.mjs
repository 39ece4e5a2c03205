// The npm package built by wasm-pack (target/npm/ortho3r) imported by node
// and checked against the native CLI: the same core through two front ends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync, mkdtempSync } from 'node:fs';
import path from 'node:path';
import os from 'node:os';

const ROOT = process.env.ORTHO3R_ROOT ?? path.resolve(import.meta.dirname, '../..');
const PKG = path.join(ROOT, 'target', 'npm', 'ortho3r');
const CLI = path.join(ROOT, 'target', 'release', 'ortho3r');
const cli = (...args) => JSON.parse(execFileSync(CLI, args.map(String), { encoding: 'utf8' }));

const m = await import(path.join(PKG, 'ortho3r.js'));
await m.default({ module_or_path: readFileSync(path.join(PKG, 'ortho3r_bg.wasm')) });

function rng(seed) {
  let s = seed >>> 0;
  return (a, b) => { s = (s * 1664525 + 1013904223) >>> 0; return a + (b - a) * s / 2 ** 32; };
}

test('the package: its manifest, TypeScript types and files', () => {
  const pkg = JSON.parse(readFileSync(path.join(PKG, 'package.json'), 'utf8'));
  assert.equal(pkg.types, 'ortho3r.d.ts');
  assert.ok(pkg.files.includes('ortho3r_bg.wasm'));
  const dts = readFileSync(path.join(PKG, 'ortho3r.d.ts'), 'utf8');
  for (const t of ['interface Classification', 'interface Indices', 'interface IkSolutions', 'interface AnalysisResult', 'interface MapResult', 'interface PathResult'])
    assert.ok(dts.includes(t), t);
  assert.match(dts, /export function classify\(d3: number, d4: number, r2: number, alpha2\?: number \| null, alpha3\?: number \| null, r3\?: number \| null\): Classification;/);
  assert.match(dts, /export function ik\(d3: number, d4: number, r2: number, x: number, y: number, z: number, alpha2\?: number \| null/);
  assert.match(dts, /r3\?: number \| null, limits\?: Array<any> \| null\): IkSolutions;/);
  assert.match(dts, /export function cuspidalWithinLimits\(d3: number, d4: number, r2: number, limits: /);
  assert.match(dts, /export function indicesWithinLimits\(d3: number, d4: number, r2: number, limits: .*\): IndicesWithinLimits;/);
  assert.match(dts, /export function trackPath\(d3: number, d4: number, r2: number, points: Float64Array \| number\[\], limits\?: Array<any> \| null\): PathResult;/);
});

test('classify and indices equal the CLI on random manipulators', () => {
  const r = rng(7);
  for (let k = 0; k < 25; k++) {
    const [d3, d4, r2] = [r(0.05, 5), r(0.05, 5), r(0, 4)];
    const c = m.classify(d3, d4, r2);
    const j = cli('classify', d3, d4, r2, '--json');
    assert.equal(c.nearest_surface, j.nearest_surface);
    assert.ok(Math.abs(c.surface_distance - j.surface_distance) < 1e-12);
    if (!j.near_boundary) assert.equal(c.cusps, j.geometry.cusps);
    if (k < 6) {
      const i = m.indices(d3, d4, r2);
      const ji = cli('indices', d3, d4, r2, '--json');
      const find = (o, key) => (o && typeof o === 'object') ? (key in o ? o[key] : Object.values(o).map(v => find(v, key)).find(v => v !== undefined)) : undefined;
      for (const key of ['kinv_mean', 'kinv_max', 'prop4', 'prop2', 'vol4', 'vol_reachable'])
        assert.ok(Math.abs(i[key] - find(ji, key)) < 1e-12, key);
    }
  }
  const many = m.classifyMany(new Float64Array([2, 1.5, 1, 3, 0.5, 1]));
  assert.deepEqual(many.map(c => c.wt), ['WT3', 'WT2']);
});

test('ik, analysis, map and trackPath equal the CLI; errors are thrown with the core message', () => {
  const s = m.ik(2, 1.5, 1, 2.2, 0.1, 0.3);
  const j = cli('ik', 2, 1.5, 1, 2.2, 0.1, 0.3, '--json');
  assert.equal(s.count, j.count);
  s.solutions.forEach((q, k) => q.forEach((v, c) => assert.ok(Math.abs(v - j.solutions[k][c]) < 1e-12)));
  const a = m.analysis(2, 1.5, 1);
  const g = cli('classify', 2, 1.5, 1, '--json').geometry;
  assert.equal(a.cusps.length, g.cusps);
  a.cusps.forEach((p, k) => assert.ok(Math.abs(p[0] - g.cusp_points[k][0]) < 1e-12));
  assert.ok(a.ws1.length > 50 && a.s1.length >= 1 && Array.isArray(a.s1[0][0]));
  const mp = m.map('wt', 1, 0.1, 5, 0.1, 5, 8, 6);
  assert.equal(mp.values.length, 48);
  assert.equal(mp.values[2 * 8 + 3], Number(m.classify(mp.d3[3], mp.d4[2], 1).wt.slice(2)));
  const pts = [];
  for (let k = 0; k < 120; k++) { const t = 2 * Math.PI * k / 119; pts.push(1.3555 + 0.4 * Math.cos(t), 0, -0.5047 + 0.4 * Math.sin(t)); }
  pts.splice(-3, 3, pts[0], pts[1], pts[2]);
  const t = m.trackPath(2, 1.5, 1, new Float64Array(pts));
  const csv = 'x,y,z\n' + Array.from({ length: pts.length / 3 }, (_, k) => pts.slice(3 * k, 3 * k + 3).join(',')).join('\n') + '\n';
  const jp = JSON.parse(execFileSync(CLI, ['path', '2', '1.5', '1', '--csv', '-', '--json'], { input: csv, encoding: 'utf8' }));
  assert.deepEqual(t.permutation, jp.permutation);
  assert.equal(t.verdict, jp.verdict);
  // within stops: the branches that reach one end there, as the CLI's
  const tl = m.trackPath(2, 1.5, 1, new Float64Array(pts), [null, [-120, 120], [-150, 150]]);
  const jl = JSON.parse(execFileSync(CLI, ['path', '2', '1.5', '1', '--csv', '-', '--json', '--limits=,-120:120,-150:150'], { input: csv, encoding: 'utf8' }));
  assert.equal(tl.verdict, jl.verdict);
  assert.match(tl.verdict, /joint stop/);
  assert.deepEqual(tl.branches.map(b => b.limit_at ?? null).map(v => v && v.map(x => x.toFixed(9))),
    jl.branches.map(b => b.limit_at ?? null).map(v => v && v.map(x => x.toFixed(9))));
  assert.ok(t.branches.every(b => b.limit_at === undefined), 'no stops: no limit_at');
  assert.throws(() => m.classify(-1, 1, 1), /d3 must be > 0 \(got -1\)/);
  assert.throws(() => m.map('banana', 1, 0, 5, 0, 5, 4, 4), /unknown map index/);
  // sizes are whole numbers (not truncated) and the cap is the Python package's
  assert.throws(() => m.map('wt', 1, 0, 5, 0, 5, 4.5, 4), /whole number/);
  assert.throws(() => m.map('wt', 1, 0, 5, 0, 5, 2001, 2000), /columns x rows <= 4000000/);
  assert.throws(() => m.map('kinv_mean', -1, 0, 5, 0, 5, 2, 2), /r2 must be >= 0/);
  assert.throws(() => m.trackPath(2, 1.5, 1, new Float64Array([1, 2])), /triples/);
});

test('the documented example runs (docs/packages.md)', () => {
  const text = readFileSync(path.join(ROOT, 'docs', 'packages.md'), 'utf8');
  const block = text.match(/## JavaScript[\s\S]*?```js\n([\s\S]*?)```/)[1];
  const dir = mkdtempSync(path.join(os.tmpdir(), 'ortho3r-js-'));
  const file = path.join(dir, 'example.mjs');
  writeFileSync(file, block.replaceAll("'./target/npm/ortho3r/", `'${PKG}/`));
  const out = execFileSync('node', [file], { encoding: 'utf8', cwd: ROOT });
  assert.match(out, /WT3/);
});

test('any 3R robot through the optional trailing arguments equals the CLI', () => {
  // the family's twists are the family
  assert.deepEqual(m.classify(2, 1.5, 1, -90, 90, 0), m.classify(2, 1.5, 1));
  const c = m.classify(2, 1.5, 1, undefined, 87);
  const j = cli('classify', 2, 1.5, 1, '--alpha3', 87, '--json');
  assert.equal(c.family, 'general');
  assert.equal(c.wt, null);
  assert.deepEqual([c.cusps, c.nodes, c.cuspidal], [j.geometry.cusps, j.geometry.nodes, j.cuspidal]);
  const s = m.ik(2, 1.5, 1, 2.2, 0, 0.3, -80, undefined, 0.1);
  const js = cli('ik', 2, 1.5, 1, 2.2, 0, 0.3, '--alpha2', -80, '--r3', 0.1, '--json');
  assert.equal(s.count, js.count);
  s.solutions.forEach((q, k) => q.forEach((v, i) => assert.ok(Math.abs(v - js.solutions[k][i]) < 1e-12)));
  assert.throws(() => m.classify(2, 1.5, 1, 0.5), /axes 1 and 2/);
});

test('joint limits: ik keeps the solutions inside the stops, the posture change within them, as the CLI says', () => {
  const all = m.ik(2, 1.5, 1, 2, 0.5, 0.3);
  const lim = m.ik(2, 1.5, 1, 2, 0.5, 0.3, undefined, undefined, undefined, [null, [-90, 90], null]);
  const j = cli('ik', 2, 1.5, 1, 2, 0.5, 0.3, '--limits=,-90:90,', '--json');
  assert.equal(lim.count, j.count);
  assert.equal(lim.outside_limits, j.outside_limits);
  assert.equal(lim.count + lim.outside_limits, all.count);
  assert.equal(all.outside_limits, undefined, 'no key without limits');
  for (const q of lim.solutions) assert.ok(Math.abs(q[1]) <= Math.PI / 2 + 1e-12);
  for (const [stops, flag] of [[[null, [-90, 90], null], ',-90:90,'], [[[-120, 60], [-120, 120], null], '-120:60,-120:120,']]) {
    const w = m.cuspidalWithinLimits(2, 1.5, 1, stops);
    const c = cli('classify', 2, 1.5, 1, `--limits=${flag}`, '--json');
    assert.equal(w.cuspidal_within_limits, c.cuspidal_within_limits, flag);
    assert.deepEqual(w.limits, c.limits, flag);
  }
  const box = m.indicesWithinLimits(2, 1.5, 1, [null, [-90, 90], null]);
  const ji = cli('indices', 2, 1.5, 1, '--limits=,-90:90,', '--json');
  for (const key of ['kinv_mean', 'kinv_max', 'prop4', 'prop3', 'prop2', 'prop1', 'prop_reachable', 'vol4', 'vol2', 'vol_reachable']) {
    // wasm's libm may differ from the native one in the last bit: a grid cell may flip
    assert.ok(Math.abs(box[key] - ji[key]) < 1e-4, `${key}: ${box[key]} vs ${ji[key]}`);
  }
  assert.deepEqual(box.limits, ji.limits);
  const free = m.cuspidalWithinLimits(2, 1.5, 1, null, -90, 87);
  assert.equal(free.cuspidal_within_limits, free.cuspidal);
  assert.throws(() => m.ik(2, 1.5, 1, 2, 0.5, 0.3, undefined, undefined, undefined, [[5, 1], null, null]), /MIN < MAX/);
  assert.throws(() => m.cuspidalWithinLimits(2, 1.5, 1, [[0, 1]]), /three \[min, max\] pairs/);
});

