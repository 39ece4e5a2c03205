// End-to-end test of the explorer page: built by trunk (dist/), served on a
// free loopback port, driven in headless Debian Chromium by playwright-core.
// Every read-out is compared with the native CLI (`ortho3r classify/indices
// --json`) for the same manipulator. Screenshots go to target/e2e/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { createServer } from 'node:net';
import { mkdirSync, existsSync, writeFileSync, unlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const ROOT = process.env.ORTHO3R_ROOT ?? path.resolve(import.meta.dirname, '../..');
const DIST = path.join(ROOT, 'dist');
const SHOTS = path.join(ROOT, 'target', 'e2e');
const CLI = path.join(ROOT, 'target', 'release', 'ortho3r');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

let server, browser, base;

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); });
  });
}

async function waitForServer(url, ms = 15000) {
  const t0 = Date.now();
  while (Date.now() - t0 < ms) {
    try { const r = await fetch(url); if (r.ok) return; } catch { /* not yet */ }
    await new Promise(r => setTimeout(r, 100));
  }
  throw new Error(`server at ${url} did not start`);
}

function cli(...args) {
  return JSON.parse(execFileSync(CLI, args, { encoding: 'utf8' }));
}

/** A page that records its own console errors; `done(page)` checks there
 * were none and closes it (each test on its own: no order dependence). */
/** A page in a fresh context. Every wait of the suite waits for a condition;
 * the timeouts are generous (a loaded 2-core machine), never the point. */
async function openPage(options) {
  const page = await browser.newPage(options);
  page.setDefaultTimeout(60000);
  return page;
}

/** A context whose pages share its options, with the suite's timeouts. */
async function openContext(options) {
  const ctx = await browser.newContext(options);
  ctx.setDefaultTimeout(60000);
  return ctx;
}

async function newPage() {
  const page = await openPage({ viewport: { width: 1700, height: 1300 } });
  page.consoleErrors = [];
  page.on('console', m => { if (m.type() === 'error') page.consoleErrors.push(m.text()); });
  page.on('pageerror', e => page.consoleErrors.push(String(e)));
  return page;
}

async function done(page) {
  assert.deepEqual(page.consoleErrors, [], 'no console errors');
  await page.close();
}

async function load(page, hash) {
  await page.goto(`${base}/${hash}`);
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 60000 });
}

async function text(page, id) {
  return (await page.locator(`#${id}`).textContent()).trim();
}

/** The client position of the value (x, y) on a panel, from the transform
 * the page publishes on the canvas (`data-view`: x0,x1,y0,y1,px0,px1,py0,py1). */
async function toClient(page, id, x, y) {
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  const [view, w, h] = await page.evaluate(id => {
    const c = document.getElementById(id); return [c.dataset.view, c.width, c.height];
  }, id);
  const [x0, x1, y0, y1, px0, px1, py0, py1] = view.split(',').map(Number);
  const u = px0 + (x - x0) / (x1 - x0) * (px1 - px0);
  const v = py0 + (y1 - y) / (y1 - y0) * (py1 - py0);
  const box = await page.locator(`#${id}`).boundingBox();
  return { x: box.x + u * box.width / w, y: box.y + v * box.height / h };
}

const mapPoint = (page, d3, d4) => toClient(page, 'param-map', d3, d4);

before(async () => {
  assert.ok(existsSync(path.join(DIST, 'index.html')), 'dist/ missing: run trunk build first');
  assert.ok(existsSync(CLI), 'target/release/ortho3r missing: cargo build --release -p ortho3r-cli');
  mkdirSync(SHOTS, { recursive: true });
  const port = await freePort();
  server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '-d', DIST],
    { stdio: 'ignore' });
  base = `http://127.0.0.1:${port}`;
  await waitForServer(`${base}/index.html`);
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic',
      '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});

after(async () => {
  await browser?.close();
  server?.kill();
});

test('reference manipulator loads from the hash', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  assert.equal(await text(page, 'val-d3'), '2.0000');
  assert.equal(await text(page, 'val-d4'), '1.5000');
  assert.equal(await text(page, 'val-r2'), '1.0000');
  assert.equal(await text(page, 'val-wt'), 'WT3');
  assert.equal(await text(page, 'val-cusps'), '4');
  assert.equal(await text(page, 'val-nodes'), '0');
  assert.equal(await text(page, 'val-aspects'), '2');
  assert.equal(await text(page, 'error'), '');
  await page.screenshot({ path: path.join(SHOTS, 'page-wt3.png'), fullPage: true });
  for (const id of ['param-map', 'section', 'joint-space']) {
    await page.locator(`#${id}`).screenshot({ path: path.join(SHOTS, `${id}.png`) });
  }
  await done(page);
});

test('read-outs equal the native CLI for manipulators of every topology', async () => {
  const page = await newPage();
  const cases = [
    [2.234, 0.119, 1], [1.173, 0.363, 1], [4.538, 1.4, 1], [0.553, 0.634, 1], [0.507, 1.028, 1],
    [2.132, 2.818, 1], [2.491, 4.781, 1], [0.071, 0.923, 1], [0.451, 4.802, 1], [3, 1.7, 1],
    [1.5, 2.5, 0.5], [2.5, 1.2, 2], [2, 1.5, 0],
  ];
  const seen = new Set();
  for (const [d3, d4, r2] of cases) {
    await load(page, `#d3=${d3}&d4=${d4}&r2=${r2}`);
    const c = cli('classify', String(d3), String(d4), String(r2), '--json');
    const ix = cli('indices', String(d3), String(d4), String(r2), '--json');
    const label = `(${d3}, ${d4}, ${r2})`;
    assert.equal(await text(page, 'val-wt'), c.surfaces.wt, label);
    assert.equal(await text(page, 'val-domain'), String(c.surfaces.domain), label);
    assert.equal(await text(page, 'val-cusps'), String(c.geometry.cusps), label);
    assert.equal(await text(page, 'val-nodes'), String(c.geometry.nodes), label);
    assert.equal(await text(page, 'val-aspects'), String(c.geometry.aspects), label);
    for (const [id, key] of [['val-kinv-mean', 'kinv_mean'], ['val-kinv-max', 'kinv_max'],
      ['val-prop4', 'prop4'], ['val-prop2', 'prop2'], ['val-prop-reach', 'prop_reachable'],
      ['val-vol4', 'vol4'], ['val-vol2', 'vol2'], ['val-vol-reach', 'vol_reachable']]) {
      assert.equal(await text(page, id), ix[key].toFixed(4), `${label} ${id}`);
    }
    for (const [id, v] of [['val-d3', d3], ['val-d4', d4], ['val-r2', r2]]) {
      assert.equal(await text(page, id), v.toFixed(4), `${label} ${id}`);
    }
    const g = c.geometry;
    assert.equal(await text(page, 'val-cavity'), g.cavity ? 'yes' : 'no', label);
    assert.equal(await text(page, 'val-generic'), g.generic ? 'yes' : 'no', label);
    assert.equal(await text(page, 'val-axial-void'), g.axial_void ? 'yes' : 'no', label);
    assert.equal(await text(page, 'val-quaternary'), g.four_solution_region ? 'quaternary' : 'binary', label);
    assert.equal(await text(page, 'val-triplet'), `(${g.regions.cavities}, ${g.regions.two}, ${g.regions.four})`, label);
    const surf = await text(page, 'val-surface');
    assert.ok(surf.endsWith(` ${c.surface_offset >= 0 ? 'above' : 'below'} ${c.nearest_surface}`), `${label} ${surf}`);
    seen.add(c.surfaces.wt);
  }
  assert.ok(seen.size >= 9, `only ${[...seen]} covered`);
  await done(page);
});

test('a manipulator next to a surface says so instead of a confident count', async () => {
  const page = await newPage();
  // 0.23 % above C1 (the WT2 swallowtail is small there): counts are right
  await load(page, '#d3=1.8849&d4=0.2183&r2=1');
  assert.equal(await text(page, 'val-surface'), '0.23 % above C1');
  assert.equal(await text(page, 'val-nodes'), '2');
  assert.match(await text(page, 'val-agree'), /surfaces and geometry agree/);
  // 0.005 % above C1: below the certain-count margin
  const c1 = cli('classify', '1.8849', '0.2183', '1', '--json');
  assert.equal(c1.nearest_surface, 'C1');
  const d4 = (0.2183 / (1 + c1.surface_offset)) * 1.00005;
  await load(page, `#d3=1.8849&d4=${d4}&r2=1`);
  assert.match(await text(page, 'val-agree'), /near a boundary/);
  assert.match(await text(page, 'val-surface'), /% above C1$/);
  assert.ok(await page.locator('#val-nodes.near-boundary').count() === 1);
  await done(page);
});

test('clicking and dragging the map selects and rewrites the hash', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  const p = await mapPoint(page, 3.0, 1.0);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => location.hash !== '#d3=2&d4=1.5&r2=1');
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  const d3 = Number(await text(page, 'val-d3'));
  const d4 = Number(await text(page, 'val-d4'));
  assert.ok(Math.abs(d3 - 3.0) < 0.03 && Math.abs(d4 - 1.0) < 0.03, `clicked (3, 1), got (${d3}, ${d4})`);
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /^#d3=[\d.]+&d4=[\d.]+&r2=1$/);
  // drag from (1, 1) to (4, 3): the selection follows the pointer
  const a = await mapPoint(page, 1.0, 1.0);
  const b = await mapPoint(page, 4.0, 3.0);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 8 });
  await page.mouse.up();
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.ok(Math.abs(Number(await text(page, 'val-d3')) - 4.0) < 0.03);
  assert.ok(Math.abs(Number(await text(page, 'val-d4')) - 3.0) < 0.03);
  const h2 = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
  assert.ok(Math.abs(Number(h2.get('d3')) - 4.0) < 0.03 && Math.abs(Number(h2.get('d4')) - 3.0) < 0.03, `hash ${h2}`);
  assert.equal(h2.get('r2'), '1');
  // back button returns to the previous selection
  await page.goBack();
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.ok(Math.abs(Number(await text(page, 'val-d3')) - 3.0) < 0.03);
  await done(page);
});

test('bad hashes and bad input show an error and keep a valid state', async () => {
  const page = await newPage();
  for (const [hash, needle] of [['#d3=abc&d4=1&r2=1', 'not a number'], ['#d3=2&d4=-1&r2=1', 'd4'],
    ['#d3=2&r2=1', 'missing d4']]) {
    await load(page, hash);
    const err = await text(page, 'error');
    assert.ok(err.includes(needle), `${hash}: "${err}"`);
    assert.equal(await text(page, 'val-wt'), 'WT3', 'falls back to the default manipulator');
  }
  await load(page, '#d3=3&d4=1.7&r2=1');
  assert.equal(await text(page, 'error'), '');
  await page.fill('#d3-input', 'banana');
  await page.click('#apply');
  assert.match(await text(page, 'error'), /not a number/);
  assert.equal(await text(page, 'val-d3'), '3.0000', 'last valid state kept');
  await page.fill('#d3-input', '1e9');
  await page.click('#apply');
  assert.match(await text(page, 'error'), /outside the validated range/);
  await page.fill('#d3-input', '-2');
  await page.click('#apply');
  assert.match(await text(page, 'error'), /d3 must be > 0/);
  assert.equal(await text(page, 'val-d3'), '3.0000');
  await page.screenshot({ path: path.join(SHOTS, 'page-error.png') });
  // the rejected field is marked for the eye and for assistive technology
  await page.fill('#d3-input', 'abc');
  await page.press('#d3-input', 'Enter');
  assert.equal(await page.getAttribute('#d3-input', 'aria-invalid'), 'true');
  await page.fill('#d3-input', '2');
  await page.press('#d3-input', 'Enter');
  assert.equal(await page.getAttribute('#d3-input', 'aria-invalid'), 'false');
  await done(page);
});

test('click-to-ready latency (browser timing, reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  // a settled page: the engine's warm-up, then the workers' (crates/web/src/browser/warm.rs)
  const t0 = Date.now();
  await page.waitForFunction(() => document.body.dataset.engine === 'warm' && document.body.dataset.workers === 'warm');
  console.log(`the page settled ${Date.now() - t0} ms after it was ready`);
  const times = [], syncs = [];
  for (let k = 0; k < 24; k++) {
    const p = await mapPoint(page, 0.5 + 4 * ((k * 7) % 24) / 24, 0.3 + 4 * ((k * 5) % 24) / 24);
    const ms = await page.evaluate(({ x, y }) => new Promise(resolve => {
      // (consecutive points differ in d3: the read-outs change with the robot)
      const shown = () => ['val-d3', 'val-d4'].map(id => document.getElementById(id).textContent).join();
      const before = shown();
      const t0 = performance.now();
      const el = document.elementFromPoint(x, y);
      for (const type of ['pointerdown', 'pointerup']) {
        el.dispatchEvent(new PointerEvent(type, { clientX: x, clientY: y, bubbles: true, buttons: 1, pointerId: 1 }));
      }
      // the page computes and draws synchronously (the URL follows after
      // the frame): at the next frame the read-outs show the new robot
      const sync = performance.now() - t0;
      requestAnimationFrame(() => resolve(shown() !== before ? [performance.now() - t0, sync] : [-1, sync]));
    }), p);
    assert.ok(ms[0] >= 0, 'the read-outs did not change at the frame after the click');
    // ... and the URL once the page is ready
    await page.waitForFunction(() => document.body.dataset.state === 'ready');
    times.push(ms[0]);
    syncs.push(ms[1]);
  }
  // the URL says what the page shows (written after the frame)
  const [inUrl, onPage] = await page.evaluate(() => [new URLSearchParams(location.hash.slice(1)),
    ['val-d3', 'val-d4'].map(id => Number(document.getElementById(id).textContent))].map(String));
  const url = new URLSearchParams(inUrl);
  assert.deepEqual([Number(url.get('d3')), Number(url.get('d4'))].map(v => v.toFixed(4)),
    onPage.split(',').map(v => Number(v).toFixed(4)), `URL ${inUrl}, page ${onPage}`);
  const detail = await page.evaluate(() => {
    const e = document.getElementById('val-time'); return `compute=${e.dataset.computeMs} ${e.dataset.panels}`;
  });
  console.log(`last click breakdown (ms): ${detail}`);
  times.sort((a, b) => a - b);
  syncs.sort((a, b) => a - b);
  console.log(`click -> drawn (synchronous work): median ${syncs[12].toFixed(1)} ms, worst ${syncs.at(-1).toFixed(1)} ms`);
  // drag: updates per second while the pointer moves with the button held
  const a = await mapPoint(page, 1.0, 1.0);
  const rate = await page.evaluate(({ x, y }) => {
    const el = document.getElementById('param-map');
    const ev = (type, cx, cy) => new PointerEvent(type, { clientX: cx, clientY: cy, bubbles: true, buttons: 1, pointerId: 1 });
    el.dispatchEvent(ev('pointerdown', x, y));
    const t0 = performance.now();
    const n = 40;
    for (let k = 1; k <= n; k++) {
      el.dispatchEvent(ev('pointermove', x + 6 * k, y - 3 * k));
    }
    const dt = performance.now() - t0;
    el.dispatchEvent(ev('pointerup', x + 240, y - 120));
    return n / (dt / 1000);
  }, a);
  console.log(`drag: ${rate.toFixed(0)} selections per second`);
  // keyboard: ArrowRight nudges d3 by 1 % of the window (0.05)
  const before = Number(await text(page, 'val-d3'));
  await page.focus('#param-map');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.ok(Math.abs(Number(await text(page, 'val-d3')) - before - 0.05) < 1e-9, 'arrow key nudges d3');
  const median = times[Math.floor(times.length / 2)];
  console.log(`click -> ready: median ${median.toFixed(1)} ms, worst ${times.at(-1).toFixed(1)} ms over ${times.length} clicks`);
  await done(page);
});

test('any 3R: typing alpha3 = 87 redraws every panel for that robot, read-outs equal the CLI, family returns', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  const shot = id => page.evaluate(i => document.getElementById(i).toDataURL(), id);
  const before = { section: await shot('section'), joint: await shot('joint-space') };
  await page.fill('#a3-input', '87');
  await page.press('#a3-input', 'Enter');
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && location.hash.includes('a3=87'));
  const c = cli('classify', '2', '1.5', '1', '--alpha3', '87', '--json');
  assert.equal(c.family, 'general');
  assert.equal(await text(page, 'val-cuspidal'), c.cuspidal ? 'yes' : 'no');
  assert.equal(await text(page, 'val-cusps'), String(c.geometry.cusps));
  assert.equal(await text(page, 'val-nodes'), String(c.geometry.nodes));
  assert.equal(await text(page, 'val-aspects'), String(c.geometry.aspects));
  assert.equal(await text(page, 'val-wt'), '—', 'no WT label outside the family');
  assert.equal(await text(page, 'val-quaternary'), c.geometry.max_solutions === 4 ? 'quaternary' : 'binary');
  assert.notEqual(await shot('section'), before.section, 'the section is redrawn for the robot');
  assert.notEqual(await shot('joint-space'), before.joint, 'the joint space is redrawn');
  assert.match(await page.getAttribute('#arm', 'data-caption'), /max K⁻¹/, 'the arm draws the robot at its best-conditioned posture');
  assert.match(await text(page, 'path-verdict'), /Pick a preset/, 'the path lab is ready for the robot');
  // hovering the section counts the robot's own solutions
  const box = await page.locator('#section').boundingBox();
  await page.mouse.move(box.x + box.width * 0.55, box.y + box.height * 0.5);
  await page.waitForFunction(() => /inverse solution/.test(document.getElementById('section-hover').textContent));
  const hover = await text(page, 'section-hover');
  const [, rho, z, n] = hover.match(/ρ = ([-\d.]+), z = ([-\d.]+): (\d+) inverse/);
  const ik = cli('ik', '2', '1.5', '1', rho, '0', z, '--alpha3', '87', '--json');
  assert.equal(Number(n), ik.count, `the hover counts the robot's solutions at (${rho}, ${z})`);
  // a click there: the arm draws each of the robot's postures of the point
  const armBefore = await shot('arm');
  await page.mouse.down();
  await page.mouse.up();
  await page.waitForFunction(() => / of the point$/.test(document.getElementById('arm').dataset.caption || ''));
  const caption = await page.getAttribute('#arm', 'data-caption');
  assert.equal(Number(caption.match(/^(\d+) posture/)[1]), ik.count, `the arm shows every posture: ${caption}`);
  assert.notEqual(await shot('arm'), armBefore, 'the arm is redrawn in the postures');
  // the path lab follows the robot: its cusp loop changes posture, drawn on
  // both panels, and the CLI says the same of the same points
  const [sectionBefore, jointBefore] = [await shot('section'), await shot('joint-space')];
  await page.selectOption('#path-preset', 'cusp');
  await page.waitForFunction(() => location.hash.includes('path=') && document.body.dataset.state === 'ready');
  assert.match(await text(page, 'path-verdict'), /changes posture/);
  assert.notEqual(await shot('section'), sectionBefore, 'the loop is drawn on the section');
  assert.notEqual(await shot('joint-space'), jointBefore, 'its branches are drawn in joint space');
  const pts = (await page.inputValue('#path-points')).split(';').map(q => q.trim().split(',').map(Number));
  const csv = path.join(tmpdir(), `ortho3r-general-loop-${process.pid}.csv`);
  writeFileSync(csv, 'x,y,z\n' + [...pts, pts[0]].map(([r, z]) => `${r},0,${z}`).join('\n') + '\n');
  const lab = cli('path', '2', '1.5', '1', '--csv', csv, '--alpha3', '87', '--json');
  assert.match(lab.verdict, /changes posture/, `the CLI on the page's loop: ${lab.verdict}`);
  unlinkSync(csv);
  // Compare: the nearest non-cuspidal robot of the same twists follows the
  // same loop and keeps every posture; the CLI agrees; again: back
  await page.click('#path-compare');
  await page.waitForFunction(() => document.getElementById('path-msg').textContent.includes('same twists'));
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && !location.hash.startsWith('#d3=2&d4=1.5&'));
  assert.equal(await page.inputValue('#a3-input'), '87', 'the twists stay');
  assert.equal(await text(page, 'val-cuspidal'), 'no');
  assert.doesNotMatch(await text(page, 'path-verdict'), /changes posture/);
  const hc = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
  const nc = cli('classify', hc.get('d3'), hc.get('d4'), '1', '--alpha3', '87', '--json');
  assert.equal(nc.cuspidal, false, `the CLI on (${hc.get('d3')}, ${hc.get('d4')})`);
  assert.match(await text(page, 'path-compare'), /Back to \(2, 1.5, 1\)/);
  await page.click('#path-compare');
  await page.waitForFunction(() => location.hash.startsWith('#d3=2&d4=1.5&r2=1') && document.body.dataset.state === 'ready');
  assert.match(await text(page, 'path-verdict'), /changes posture/);
  await page.click('#path-clear');
  await page.waitForFunction(() => !location.hash.includes('path='));
  // the posture change: the robot's own, animated (the arm moves)
  await page.click('#posture');
  assert.match(await text(page, 'posture-msg'), /Cuspidal: .*without meeting det J = 0/);
  const still = await shot('arm');
  await page.waitForFunction(s => document.getElementById('arm').toDataURL() !== s, still);
  await page.screenshot({ path: path.join(SHOTS, 'general-robot.png') });
  // the map is the robot's neighbours' classes, not the family's plane;
  // family-only values are not claimed
  assert.match(await text(page, 'map-heading'), /Classes over d3 \/ d2 × d4 \/ d2 \(r2 = 1, r3 = 0, α2 = -90°, α3 = 87°\)/);
  assert.equal(await text(page, 'val-axial-void'), '—');
  // the section zooms for this robot too
  const unzoomed = await shot('section');
  await page.click('#section-zoom-in');
  await page.waitForFunction(() => location.hash.includes('swin=') && document.body.dataset.state === 'ready');
  assert.notEqual(await shot('section'), unzoomed, 'the zoom redraws the section');
  await page.click('#section-zoom-reset');
  await page.waitForFunction(() => !location.hash.includes('swin='));
  // a twist outside the validated domain is refused, its field marked
  await page.fill('#a2-input', '0');
  await page.click('#apply');
  await page.waitForFunction(() => document.getElementById('a2-input').getAttribute('aria-invalid') === 'true');
  assert.match(await text(page, 'error'), /alpha2/);
  assert.equal(await text(page, 'val-wt'), '—', 'the robot shown is kept');
  // one click back to the family, the lengths kept
  await page.click('#family');
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && !location.hash.includes('a3='));
  assert.equal(await text(page, 'val-wt'), 'WT3');
  assert.equal(await text(page, 'val-cuspidal'), 'yes');
  assert.equal(await page.inputValue('#a3-input'), '90');
  assert.equal(await shot('section'), before.section, 'the family section again, pixel for pixel');
  // a shared link with a clicked point lists the twisted robot's solutions
  const link = await newPage();
  await load(link, '#d3=2&d4=1.5&r2=1&a2=-90&a3=87&r3=0&pick=1.946,0.0461');
  const want = cli('ik', '2', '1.5', '1', '1.946', '0', '0.0461', '--alpha3', '87', '--json');
  const listed = await text(link, 'ik-out');
  assert.match(listed, new RegExp(`${want.count} solutions?`), listed);
  for (const q of want.solutions) assert.ok(listed.includes(`θ2 = ${(q[1] * 180 / Math.PI).toFixed(1)}°`), `${listed} lists θ2 of ${q}`);
  await done(link);
  // Back returns to the twisted robot
  await page.goBack();
  await page.waitForFunction(() => location.hash.includes('a3=87') && document.body.dataset.state === 'ready');
  await page.waitForFunction(() => document.getElementById('val-wt').textContent.trim() === '—');
  assert.equal(await page.inputValue('#a3-input'), '87');
  await done(page);
});

/** The class-map read-out under the pointer at the map's values (x, y). */
async function hoverClass(page, x, y) {
  const p = await mapPoint(page, x, y);
  // the read-out emptied first: the wait is for this point's text
  await page.evaluate(() => { document.getElementById('hover').textContent = ''; });
  await page.mouse.move(p.x, p.y);
  await page.waitForFunction(() => / \(map\)$/.test(document.getElementById('hover').textContent.trim()));
  return (await text(page, 'hover')).replace(/^.*?: /, '').replace(/ \(map\)$/, '');
}

test('an iso-value overlay over a class map: each robot\'s mean K⁻¹ and 4-solution area under the classes\' boundaries, its value in the hover equal to the CLI (timing reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1&mx=d3:1:3&my=alpha3:80:100');
  await page.waitForFunction(() => document.getElementById('overlay-status').hasAttribute('data-class-full-ms'),
    null, { timeout: 600000 });
  const classes = await page.evaluate(() => document.getElementById('param-map').toDataURL());
  await page.selectOption('#overlay', 'kinv-mean');
  await page.waitForFunction(() => location.hash.includes('ov=kinv-mean'));
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.fullMs !== undefined,
    null, { timeout: 600000 });
  console.log(`mean K⁻¹ over the class map d3 × α3 (200 × 162): full ${await page.getAttribute('#overlay-status', 'data-full-ms')} ms`);
  assert.match(await text(page, 'map-note'), /colours: mean K⁻¹ of each robot/);
  assert.match(await text(page, 'map-heading'), /^Classes over d3/, 'still the class map');
  await page.waitForFunction(c => document.getElementById('param-map').toDataURL() !== c, classes);
  // the value under the pointer is the robot's mean K⁻¹ (the adaptive map
  // interpolates where that is accurate)
  for (const [x, y] of [[2.5, 87], [1.4, 95]]) {
    const p = await mapPoint(page, x, y);
    await page.evaluate(() => { document.getElementById('hover').textContent = ''; });
    await page.mouse.move(p.x, p.y);
    await page.waitForFunction(() => /\(map\) · mean K⁻¹ = [\d.]+$/.test(document.getElementById('hover').textContent.trim()));
    const hover = await text(page, 'hover');
    const [, hx, hy] = hover.match(/^d3 = ([\d.]+), α3 = ([\d.]+)°/);
    const v = Number(hover.match(/mean K⁻¹ = ([\d.]+)$/)[1]);
    const ix = cli('indices', hx, '1.5', '1', '--alpha3', hy, '--json');
    assert.ok(Math.abs(v - ix.kinv_mean) < 3e-3, `(${hx}, ${hy}): the map ${v}, indices ${ix.kinv_mean}`);
  }
  // the 4-solution area ratio over the same axes: its value under the
  // pointer is the CLI's (a fully solved grid of the section) within 5e-3
  await page.selectOption('#overlay', 'prop4');
  await page.waitForFunction(() => location.hash.includes('ov=prop4') && document.getElementById('overlay-status').dataset.fullMs === undefined);
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.fullMs !== undefined,
    null, { timeout: 600000 });
  console.log(`4-solution area ratio over the class map d3 × α3 (200 × 162): full ${await page.getAttribute('#overlay-status', 'data-full-ms')} ms`);
  assert.match(await text(page, 'map-note'), /colours: 4-solution area ratio of each robot/);
  for (const [x, y] of [[2.5, 87], [1.4, 95]]) {
    const p = await mapPoint(page, x, y);
    await page.evaluate(() => { document.getElementById('hover').textContent = ''; });
    await page.mouse.move(p.x, p.y);
    await page.waitForFunction(() => /\(map\) · 4-solution area ratio = [\d.]+$/.test(document.getElementById('hover').textContent.trim()));
    const hover = await text(page, 'hover');
    const [, hx, hy] = hover.match(/^d3 = ([\d.]+), α3 = ([\d.]+)°/);
    const v = Number(hover.match(/4-solution area ratio = ([\d.]+)$/)[1]);
    const ix = cli('indices', hx, '1.5', '1', '--alpha3', hy, '--json');
    assert.ok(Math.abs(v - ix.prop4) < 5e-3, `(${hx}, ${hy}): the map ${v}, indices ${ix.prop4}`);
  }
  await done(page);
});

test('a map over any two parameters: typed axes, drawn coarse to fine in the workers, classes equal the CLI, click, keys, Back (timing reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  assert.equal(await text(page, 'map-heading'), 'Parameter plane (d3, d4) for the current r2');
  // choosing a parameter fills in its range; typed ranges take decimal commas
  await page.selectOption('#my-param', 'alpha3');
  assert.equal(await page.inputValue('#my-min'), '1');
  assert.equal(await page.inputValue('#my-max'), '179');
  await page.fill('#mx-min', '0,5');
  await page.fill('#mx-max', '4');
  await page.fill('#my-min', '40');
  await page.fill('#my-max', '140');
  const t0 = Date.now();
  await page.press('#my-max', 'Enter');
  await page.waitForFunction(() => location.hash.includes('&mx=d3:0.5:4&my=alpha3:40:140'));
  await page.waitForFunction(() => document.getElementById('overlay-status').hasAttribute('data-class-first-ms'));
  const first = Date.now() - t0;
  await page.waitForFunction(() => document.getElementById('overlay-status').hasAttribute('data-class-full-ms'),
    null, { timeout: 600000 });
  const st = await page.evaluate(() => ({ ...document.getElementById('overlay-status').dataset }));
  console.log(`class map d3 × α3 (200 × 162 cells, ${st.workers} workers): first picture ${st.classFirstMs} ms ` +
    `(${first} ms from Enter), full map ${st.classFullMs} ms, ${st.classComputed} of 32400 cells classified`);
  assert.match(await text(page, 'overlay-status'), /^class map d3 × α3 complete in [\d.]+ s, first picture [\d.]+ s \(adaptive: \d+ of 32400 cells classified/);
  assert.match(await text(page, 'map-heading'), /Classes over d3 \/ d2 × α3 \(°\) \(d4 = 1.5, r2 = 1, r3 = 0, α2 = -90°\)/);
  // the legend lists the classes present, each in words
  const legend = await page.locator('#wt-legend li').allTextContents();
  assert.ok(legend.length >= 2, `classes listed: ${legend}`);
  for (const l of legend) assert.match(l, /^(\d+ cusps?, \d+ nodes?, [24] solutions|\d+ rarer class(es)? \(\d+ cells?\))/);
  assert.match(await text(page, 'map-help'), /Black lines trace where the class changes/);
  const swatches = await page.locator('#wt-legend li i').evaluateAll(is => is.map(i => i.dataset.color));
  assert.equal(new Set(swatches).size, legend.length, `one colour per entry: ${swatches}`);
  // each class has a sample sketch: its robot's images, as many cusps ▲
  // and nodes ● as the words say, inside the viewport beside them
  await page.waitForFunction(() => document.querySelector('#wt-legend li .class-sketch svg') !== null);
  const sketches = await page.locator('#wt-legend li').evaluateAll(lis => lis.map(li => {
    const svg = li.querySelector('.class-sketch svg');
    return svg && { text: li.textContent, cusps: svg.querySelectorAll('.cusp').length,
      nodes: svg.querySelectorAll('.node').length, lines: svg.querySelectorAll('polyline').length };
  }));
  for (const [k, sk] of sketches.entries()) {
    if (!sk) { assert.match(legend[k], /rarer/, `only the rarer classes lack a sketch: ${legend[k]}`); continue; }
    const [, c, n] = sk.text.match(/^(\d+) cusps?, (\d+) nodes?/);
    assert.deepEqual([sk.cusps, sk.nodes], [Number(c), Number(n)], `the sketch of "${sk.text}"`);
    assert.ok(sk.lines > 0, `the sketch of "${sk.text}" draws the images`);
  }
  const sketchBox = await page.locator('#wt-legend li .class-sketch svg').first().boundingBox();
  assert.ok(Math.abs(sketchBox.width - 44) <= 3 && Math.abs(sketchBox.height - 44) <= 3, `a sketch is drawn at its size: ${JSON.stringify(sketchBox)}`);
  // sampled cells: where the map's class is the same two cells either way,
  // it is the CLI's class of the robot there
  let compared = 0;
  for (const [x, y] of [[1.2, 60], [2.0, 87], [3.5, 120], [0.8, 130], [2.8, 50], [1.6, 100]]) {
    const dx = 3.5 / 200 * 2, dy = 100 / 162 * 2;
    const here = await hoverClass(page, x, y);
    const around = [];
    for (const [u, v] of [[x - dx, y], [x + dx, y], [x, y - dy], [x, y + dy]]) around.push(await hoverClass(page, u, v));
    if (around.some(a => a !== here)) continue;
    const c = cli('classify', String(x), '1.5', '1', '--alpha3', String(y), '--json');
    const sol = c.geometry.max_solutions ?? (c.geometry.four_solution_region ? 4 : 2);
    const want = `${c.geometry.cusps} cusp`;
    assert.ok(here.startsWith(want), `(${x}, ${y}): map says "${here}", classify ${JSON.stringify(c.geometry)}`);
    assert.ok(here.includes(`${c.geometry.nodes} node`) && here.includes(`${sol} solutions`), `(${x}, ${y}): ${here}`);
    compared++;
  }
  assert.ok(compared >= 4, `${compared} cells compared`);
  // a click selects the robot of the point: every panel follows it
  const p = await mapPoint(page, 2.5, 87);
  const before = await page.evaluate(() => location.hash);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(h => location.hash !== h && location.hash.includes('a3=')
    && document.body.dataset.state === 'ready', before);
  const [d3, a3] = [await page.inputValue('#d3-input'), await page.inputValue('#a3-input')];
  assert.ok(Math.abs(Number(d3) - 2.5) < 0.03 && Math.abs(Number(a3) - 87) < 0.7, `clicked (${d3}, ${a3})`);
  const c = cli('classify', d3, '1.5', '1', '--alpha3', a3, '--json');
  assert.equal(await text(page, 'val-cusps'), String(c.geometry.cusps));
  assert.equal(await text(page, 'val-cuspidal'), c.cuspidal ? 'yes' : 'no');
  assert.equal(await text(page, 'val-wt'), '—');
  assert.equal(await page.getAttribute('#overlay-status', 'data-class-gen'), st.classGen, 'the map stays: only its axes\' values changed');
  // the arrow keys step along the axes
  await page.focus('#param-map');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(d3 => Math.abs(document.getElementById('d3-input').value - d3 - 0.035) < 1e-9, Number(d3));
  await page.keyboard.press('ArrowUp');
  await page.waitForFunction(a3 => Math.abs(document.getElementById('a3-input').value - a3 - 1) < 1e-9, Number(a3));
  await page.screenshot({ path: path.join(SHOTS, 'class-map.png') });
  const box = await page.locator('#param-map').boundingBox();
  assert.ok(box.width > 300 && box.height > 250, 'the map is drawn at its size');
  // axes that make no map are refused, their fields marked, the map kept
  await page.fill('#mx-min', '5');
  await page.click('#map-axes-apply');
  await page.waitForFunction(() => document.getElementById('mx-min').getAttribute('aria-invalid') === 'true');
  assert.match(await text(page, 'error'), /MIN < MAX/);
  assert.ok((await page.evaluate(() => location.hash)).includes('mx=d3:0.5:4'));
  // Back, through the key steps and the click, to the family's map
  while ((await page.evaluate(() => location.hash)).includes('mx=')) {
    const h = await page.evaluate(() => location.hash);
    await page.goBack();
    await page.waitForFunction(h => location.hash !== h, h);
  }
  await page.waitForFunction(() => document.body.dataset.state === 'ready'
    && document.getElementById('map-heading').textContent.startsWith('Parameter plane (d3, d4)'));
  assert.equal(await page.inputValue('#my-param'), 'd4');
  assert.equal(await page.inputValue('#mx-min'), '0');
  assert.equal(await text(page, 'val-wt'), 'WT3');
  await done(page);
});

/** The RGB of a canvas at the value (x, y) of its plot (its data-view). */
async function pixelAt(page, id, x, y) {
  return page.evaluate(([id, x, y]) => {
    const c = document.getElementById(id);
    const [x0, x1, y0, y1, px0, px1, py0, py1] = c.dataset.view.split(',').map(Number);
    const u = Math.round(px0 + (x - x0) / (x1 - x0) * (px1 - px0));
    const v = Math.round(py0 + (y1 - y) / (y1 - y0) * (py1 - py0));
    return Array.from(c.getContext('2d').getImageData(u, v, 1, 1).data.slice(0, 3));
  }, [id, x, y]);
}

test('joint stops: typed and applied, the box and the lost solutions drawn, both counts read out, Back', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  const shot = id => page.evaluate(i => document.getElementById(i).toDataURL(), id);
  const before = { section: await shot('section'), outside: await pixelAt(page, 'joint-space', 150, 20), inside: await pixelAt(page, 'joint-space', 10, 20) };
  assert.match(await text(page, 'val-cuspidal-limits'), /^— \(no stops\)/);
  await page.fill('#lim2-input', '−60:60');
  await page.press('#lim2-input', 'Enter');
  await page.waitForFunction(() => document.body.dataset.state === 'ready' && location.hash.includes('lim=,-60:60,'));
  const c = cli('classify', '2', '1.5', '1', '--limits=,-60:60,', '--json');
  assert.equal(c.cuspidal_within_limits, false);
  assert.equal(await text(page, 'val-cuspidal'), 'yes', 'the robot itself is cuspidal');
  assert.match(await text(page, 'val-cuspidal-limits'), /^no/, 'not within θ2 in [−60°, 60°], as the CLI says');
  assert.equal(await page.inputValue('#lim2-input'), '-60:60');
  // joint space: outside the box veiled (darker), inside untouched
  const out = await pixelAt(page, 'joint-space', 150, 20);
  const inn = await pixelAt(page, 'joint-space', 10, 20);
  assert.ok(out.reduce((a, b) => a + b) < before.outside.reduce((a, b) => a + b) - 60, `θ2 = 150° is veiled: ${before.outside} -> ${out}`);
  assert.deepEqual(inn, before.inside, 'θ2 = 10° is inside the box, drawn as before');
  assert.notEqual(await shot('section'), before.section, 'the section shows the stops');
  assert.match((await page.locator('#section-legend').textContent()), /lost to the stops/);
  // a click counts the solutions within the stops, as the CLI does
  const p = await toClient(page, 'section', 2.2, 0.3);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => document.getElementById('ik-out').textContent.includes('within the stops'));
  const listed = await text(page, 'ik-out');
  const [, rho, z] = listed.match(/ρ = ([-\d.]+), z = ([-\d.]+)/);
  const ik = cli('ik', '2', '1.5', '1', rho, '0', z, '--limits=,-60:60,', '--json');
  assert.ok(listed.includes(`(${ik.count} within the stops)`), listed);
  assert.equal((listed.match(/outside the stops/g) ?? []).length, ik.outside_limits, listed);
  // the hover counts both too
  await page.mouse.move(p.x + 1, p.y);
  await page.waitForFunction(() => /within the stops/.test(document.getElementById('section-hover').textContent));
  const hv = await text(page, 'section-hover');
  const [, hr, hz, hn, hk] = hv.match(/ρ = ([-\d.]+), z = ([-\d.]+): (\d+) inverse solutions?, (\d+) within the stops/);
  const hik = cli('ik', '2', '1.5', '1', hr, '0', hz, '--limits=,-60:60,', '--json');
  assert.deepEqual([Number(hn), Number(hk)], [hik.count + hik.outside_limits, hik.count], hv);
  await page.screenshot({ path: path.join(SHOTS, 'joint-stops.png') });
  // wider stops: a posture change survives (the CLI's example)
  await page.fill('#lim1-input', '-120:60');
  await page.fill('#lim2-input', '-120:120');
  await page.click('#apply');
  await page.waitForFunction(() => location.hash.includes('lim=-120:60,-120:120,') && document.body.dataset.state === 'ready');
  const w = cli('classify', '2', '1.5', '1', '--limits=-120:60,-120:120,', '--json');
  assert.equal(w.cuspidal_within_limits, true);
  assert.match(await text(page, 'val-cuspidal-limits'), /^yes: \(/);
  // a box that is not one: refused, the field marked, the stops kept
  await page.fill('#lim3-input', '90:-90');
  await page.press('#lim3-input', 'Enter');
  await page.waitForFunction(() => document.getElementById('lim3-input').getAttribute('aria-invalid') === 'true');
  assert.match(await text(page, 'error'), /MIN < MAX/);
  assert.ok((await page.evaluate(() => location.hash)).includes('lim=-120:60,-120:120,'));
  // Back: the first stops again, then none
  await page.goBack();
  await page.waitForFunction(() => location.hash.includes('lim=,-60:60,') && document.body.dataset.state === 'ready');
  await page.waitForFunction(() => /^no/.test(document.getElementById('val-cuspidal-limits').textContent.trim()));
  assert.equal(await page.inputValue('#lim1-input'), '');
  // (the click on the section was a history entry of its own: pick=)
  for (let k = 0; k < 3 && (await page.evaluate(() => location.hash)).includes('lim='); k++) {
    const from = await page.evaluate(() => location.hash);
    await page.goBack();
    await page.waitForFunction(h => location.hash !== h && document.body.dataset.state === 'ready', from);
  }
  assert.ok(!(await page.evaluate(() => location.hash)).includes('lim='), 'Back reaches the page without stops');
  await page.waitForFunction(() => /no stops/.test(document.getElementById('val-cuspidal-limits').textContent));
  assert.deepEqual(await pixelAt(page, 'joint-space', 150, 20), before.outside, 'no veil without stops');
  await done(page);
});

test('section click lists every inverse solution and draws the postures', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  // (ρ, z) = (2.2, 0.3) is in the 4-solution region of WT3 (2, 1.5, 1)
  const p = await toClient(page, 'section', 2.2, 0.3);
  await page.mouse.move(p.x, p.y);
  assert.match(await text(page, 'section-hover'), /4 inverse solutions$/);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => document.getElementById('ik-out').textContent.includes('solutions'));
  await page.locator('#joint-space').scrollIntoViewIfNeeded();
  const jb = await page.locator('#joint-space').boundingBox();
  await page.mouse.move(jb.x + jb.width / 2, jb.y + jb.height / 2);
  assert.match(await text(page, 'joint-hover'), /aspect [12] of 2, K⁻¹ = 0\.\d{4}$/);
  assert.match(await text(page, 'ik-out'), /: 4 solutions/);
  await page.locator('#arm').screenshot({ path: path.join(SHOTS, 'arm.png') });
  await done(page);
});

test('posture change: animated for a cuspidal manipulator, explained for a non-cuspidal one', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  await page.click('#posture');
  assert.match(await text(page, 'posture-msg'), /^Cuspidal: two postures/);
  await page.waitForTimeout(1500);
  await page.locator('#joint-space').screenshot({ path: path.join(SHOTS, 'posture-joint-space.png') });
  await page.locator('#section').screenshot({ path: path.join(SHOTS, 'posture-section.png') });
  await load(page, '#d3=2.234&d4=0.119&r2=1');
  await page.click('#posture');
  assert.match(await text(page, 'posture-msg'), /^Not cuspidal/);
  await done(page);
});

test('iso-value overlay fills in web workers, coarse first (timing reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=3&d4=1.7&r2=1');
  await page.selectOption('#overlay', 'kinv-mean');
  const status = page.locator('#overlay-status');
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.coarseMs !== undefined, null, { timeout: 30000 });
  const coarse = Number(await status.getAttribute('data-coarse-ms'));
  // the page stays responsive while the workers compute: a click is served
  const p = await mapPoint(page, 2.0, 1.5);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.fullMs !== undefined, null, { timeout: 60000 });
  const full = Number(await status.getAttribute('data-full-ms'));
  console.log(`iso-map mean K^-1 200x162 in workers: coarse picture ${coarse} ms, full ${full} ms`);
  assert.equal(await text(page, 'error'), '', 'no drawing error while the overlay fills');
  assert.ok(coarse <= full);
  await page.locator('#param-map').screenshot({ path: path.join(SHOTS, 'overlay-kinv-mean.png') });
  // changing r2 cancels and restarts the map
  await page.fill('#r2-input', '2');
  await page.press('#r2-input', 'Enter');
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.equal(await status.getAttribute('data-full-ms'), null, 'restarted for the new r2');
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.coarseMs !== undefined, null, { timeout: 30000 });
  await done(page);
});

test('every overlay at full resolution: coarse and full times (reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=3&d4=1.7&r2=1');
  const status = page.locator('#overlay-status');
  const lines = [];
  for (const index of ['kinv-mean', 'kinv-max', 'prop4']) {
    // chosen from the drop-down, as a person does
    await page.focus('#overlay');
    await page.selectOption('#overlay', index);
    await page.waitForFunction((ix) => {
      const d = document.getElementById('overlay-status').dataset;
      return d.index === ix && d.fullMs !== undefined;
    }, index, { timeout: 120000 });
    const coarse = Number(await status.getAttribute('data-coarse-ms'));
    const full = Number(await status.getAttribute('data-full-ms'));
    const msg = await status.textContent();
    assert.ok(coarse > 0 && coarse <= full, `${index}: coarse ${coarse}, full ${full}`);
    assert.match(msg, /of 32400 pixels computed/, `${index}: the status names the full 200x162 grid`);
    assert.equal(await text(page, 'error'), '', `${index}: no error while filling`);
    await page.locator('#param-map').screenshot({ path: path.join(SHOTS, `overlay-${index}.png`) });
    lines.push(`${index}: coarse ${coarse} ms, full ${full} ms (${msg.match(/(\d+) of 32400/)[1]} computed)`);
  }
  console.log(`overlays 200x162 in 2 workers: ${lines.join('; ')}`);
  // switched off: no timings left behind for a script to mistake for a map
  await page.selectOption('#overlay', 'none');
  await page.waitForFunction(() => !location.hash.includes('ov='), null, { timeout: 20000 });
  assert.equal(await status.getAttribute('data-full-ms'), null);
  assert.equal(await status.getAttribute('data-index'), null);
  assert.equal(await text(page, 'overlay-status'), '');
  await done(page);
});

test('a worker script that fails to load: the overlay says the workers are unavailable', async () => {
  // A deployment that lost worker.js. The service worker is blocked: once it
  // controls the page (it claims clients as soon as it is installed, which on
  // a loaded machine can come before the page starts its workers) it fetches
  // worker.js itself, past page.route, and the workers would load after all.
  const ctx = await openContext({ viewport: { width: 1700, height: 1300 }, serviceWorkers: 'block' });
  await ctx.route('**/worker.js', r => r.fulfill({ status: 404, body: 'missing' }));
  const page = await ctx.newPage();
  await load(page, '#d3=3&d4=1.7&r2=1');
  // both workers have reported their failure (a condition, not a fixed wait)
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.workers === '0',
    null, { timeout: 60000 });
  await page.selectOption('#overlay', 'kinv-mean');
  await page.waitForFunction(() => document.getElementById('overlay-status').textContent.includes('unavailable'),
    null, { timeout: 60000 });
  assert.match(await text(page, 'overlay-status'), /^web workers are unavailable: iso-value overlays are off$/);
  // the rest of the page works: a click selects
  const p = await mapPoint(page, 2.0, 1.5);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.ok(Math.abs(Number(await text(page, 'val-d3')) - 2.0) < 0.03);
  // (the 404s are console errors of their own: not checked here)
  await ctx.close();
});

/** Waits for the design search to finish; returns its timings and front size. */
async function designDone(page, timeout = 60000) {
  await page.waitForFunction(() => document.getElementById('design-status').dataset.fullMs !== undefined, null, { timeout });
  return page.evaluate(() => {
    const d = document.getElementById('design-status').dataset;
    return { first: Number(d.firstMs), full: Number(d.fullMs), front: Number(d.front) };
  });
}

test('design study: typed query runs, the front appears, a click selects, the hash round-trips', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  // a designer fills the form: max mean K^-1, min length, r2 fixed, a box
  await page.selectOption('#design-obj-1', 'kinv_mean');
  await page.selectOption('#design-sense-1', 'max');
  await page.selectOption('#design-obj-2', 'length');
  await page.selectOption('#design-sense-2', 'min');
  await page.fill('#design-d3', '0.5:4');
  await page.fill('#design-d4', '0.5:4');
  await page.fill('#design-r2', '1:1');
  await page.press('#design-r2', 'Enter');
  const t = await designDone(page);
  assert.ok(t.front >= 3, `front of ${t.front}`);
  assert.equal(await text(page, 'design-error'), '');
  const hash = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
  assert.equal(hash.get('dmax'), 'kinv_mean');
  assert.equal(hash.get('dmin'), 'length');
  assert.equal(hash.get('dr2'), '1:1');
  assert.equal(hash.get('dd3'), '0.5:4');
  // the table has a row per design, sorted by the first objective
  const rows = await page.locator('#design-rows tr').count();
  assert.equal(rows, t.front);
  const col = (name) => page.evaluate(n => {
    const k = [...document.querySelectorAll('#design-table th')].findIndex(th => th.dataset.sort === n);
    return [...document.querySelectorAll('#design-rows tr')].map(tr => Number(tr.children[k].textContent));
  }, name);
  const means = await col('kinv_mean');
  assert.ok(means.every((v, i) => i === 0 || means[i - 1] >= v), 'sorted by mean K^-1');
  // the sorted column says its direction (an arrow, aria-sort), the others none
  const sorts = () => page.evaluate(() => [...document.querySelectorAll('#design-table th')]
    .filter(th => th.hasAttribute('aria-sort')).map(th => [th.dataset.sort, th.getAttribute('aria-sort'),
      getComputedStyle(th, '::after').content]));
  assert.deepEqual(await sorts(), [['kinv_mean', 'descending', '" ▼"']]);
  // sorting by length (click the header) reverses the trade-off
  await page.click('#design-table th[data-sort="length"]');
  const lengths = await col('length');
  assert.ok(lengths.every((v, i) => i === 0 || lengths[i - 1] <= v), 'sorted by length, shortest first');
  assert.deepEqual(await sorts(), [['length', 'ascending', '" ▲"']]);
  // the headers and the plot's axes speak the page's words, not the CSV's
  assert.equal((await page.locator('#design-table th[data-sort="kinv_mean"]').textContent()).trim(), 'mean K⁻¹');
  // a click on a design of the front plot selects it in every panel
  const [d3, d4, m, len] = await page.evaluate(() => {
    const head = [...document.querySelectorAll('#design-table th')].map(th => th.dataset.sort);
    const tr = document.querySelectorAll('#design-rows tr')[1];
    const v = n => Number(tr.children[head.indexOf(n)].textContent);
    return [v('d3'), v('d4'), v('kinv_mean'), v('length')];
  });
  const p = await toClient(page, 'design-front', m, len);
  await page.mouse.move(p.x, p.y);
  assert.match(await text(page, 'design-hover'), /^d3 = /);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  const h2 = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
  assert.ok(Math.abs(Number(h2.get('d3')) - d3) < 1e-3 && Math.abs(Number(h2.get('d4')) - d4) < 1e-3,
    `selected (${h2.get('d3')}, ${h2.get('d4')}) vs (${d3}, ${d4})`);
  assert.equal(h2.get('dmax'), 'kinv_mean', 'the study stays in the hash');
  assert.ok(Math.abs(Number(await text(page, 'val-d3')) - d3) < 1e-3);
  assert.equal(await page.locator('#design-rows tr.selected').count(), 1);
  // the keyboard: focus the third row, Enter selects that design
  const third = await page.evaluate(() => {
    const tr = document.querySelectorAll('#design-rows tr')[2];
    return [Number(tr.children[0].textContent), Number(tr.children[1].textContent)];
  });
  await page.focus('#design-rows tr:nth-child(3)');
  await page.keyboard.press('Enter');
  await page.waitForFunction(d => Math.abs(Number(document.getElementById('val-d3').textContent) - d) < 1e-3, third[0]);
  assert.ok(Math.abs(Number(await text(page, 'val-d4')) - third[1]) < 1e-3);
  // the keyboard on the plot itself: Tab reaches it, an arrow highlights the
  // neighbouring design (its values read out), Enter selects it
  await page.focus('#design-front');
  await page.keyboard.press('ArrowRight');
  const read = await text(page, 'design-hover');
  const got = read.match(/^d3 = ([\d.]+), d4 = ([\d.]+)/);
  assert.ok(got, read);
  await page.keyboard.press('Enter');
  await page.waitForFunction(d => Math.abs(Number(document.getElementById('val-d3').textContent) - d) < 1e-3, Number(got[1]));
  assert.ok(Math.abs(Number(await text(page, 'val-d4')) - Number(got[2])) < 1e-3);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'design-front', 'the focus stays on the plot');
  // the shared URL runs the same study in a new page, form filled in
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  const url = await page.evaluate(() => location.hash);
  const other = await newPage();
  await load(other, url);
  const t2 = await designDone(other);
  assert.equal(t2.front, t.front);
  assert.equal(await other.inputValue('#design-r2'), '1:1');
  assert.equal(await other.inputValue('#design-obj-2'), 'length');
  assert.equal(await other.inputValue('#design-sense-2'), 'min');
  await page.locator('#design').screenshot({ path: path.join(SHOTS, 'design-study.png') });
  await done(other);
  // a constraint changed after the run: the front shown is marked stale
  // until Run, and changing it back makes it current again
  assert.equal(await page.getAttribute('#design-status', 'data-stale'), '0');
  await page.fill('#design-d4', '0.5:3');
  await page.waitForFunction(() => document.getElementById('design-status').dataset.stale === '1');
  assert.match(await text(page, 'design-status'), /^stale: the form has changed since this front was run \(press Run\)/);
  assert.ok(await page.evaluate(() => Number(getComputedStyle(document.getElementById('design-front')).opacity) < 0.6),
    'the stale front is faded');
  await page.fill('#design-d4', '0.5:4');
  await page.waitForFunction(() => document.getElementById('design-status').dataset.stale === '0');
  await page.setChecked('#design-wt-WT3', false);
  await page.waitForFunction(() => document.getElementById('design-status').dataset.stale === '1');
  await done(page);
});

test('design study: bad input is explained, the default search is timed (reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  await page.fill('#design-d3', '4:1');
  await page.click('#design-run');
  assert.match(await text(page, 'design-error'), /d3 range/);
  assert.doesNotMatch(await text(page, 'design-error'), /invalid design query/, 'a sentence, not a parser prefix');
  await page.fill('#design-d3', '');
  // no topology ticked: refused, nothing runs as if all nine were
  for (let k = 1; k <= 9; k++) await page.setChecked(`#design-wt-WT${k}`, false);
  await page.click('#design-run');
  assert.match(await text(page, 'design-error'), /^tick at least one topology/);
  assert.equal(await text(page, 'design-status'), '', 'no study started');
  assert.ok(!(await page.evaluate(() => location.hash)).includes('dmax'), 'no study in the URL');
  for (let k = 1; k <= 9; k++) await page.setChecked(`#design-wt-WT${k}`, true);
  // a bound typed while "bound on" is — : refused with what to do
  await page.fill('#design-bound-min', '0.2');
  await page.click('#design-run');
  assert.match(await text(page, 'design-error'), /^choose what the bound 0\.2 is on/);
  await page.selectOption('#design-bound-obj', 'prop4');
  await page.fill('#design-bound-min', '');
  await page.click('#design-run');
  assert.match(await text(page, 'design-error'), /bound on 4-solution area/);
  await page.selectOption('#design-bound-obj', '');
  // an empty feasible set says so
  await page.fill('#design-d3', '0.1:0.3');
  await page.fill('#design-d4', '0.1:0.3');
  await page.fill('#design-r2', '1:1');
  for (let k = 1; k <= 9; k++) await page.setChecked(`#design-wt-WT${k}`, k === 7);
  await page.click('#design-run');
  await page.waitForFunction(() => document.getElementById('design-error').textContent.includes('no design satisfies'), null, { timeout: 30000 });
  // the default study (max mean K^-1 and prop4 over the whole box), from the URL
  await load(page, '#d3=2&d4=1.5&r2=1&dmax=');
  const t = await designDone(page, 120000);
  console.log(`design search in the page (2 workers, max kinv_mean & prop4, whole box): first front ${t.first} ms, refined ${t.full} ms, ${t.front} designs`);
  assert.ok(t.front > 5 && t.first <= t.full);
  assert.equal(await text(page, 'design-error'), '');
  await done(page);
});

test('design study of a twisted robot: it designs robots of the editor\'s twists, equals the CLI, a pick keeps the twists (timing reported)', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1&a3=87');
  // the studio says which robots it designs; the family's margin is greyed out
  assert.match(await text(page, 'design-robots'), /α3 = 87°/);
  assert.ok(await page.evaluate(() => document.querySelector('#design-obj-1 option[value="margin"]').disabled));
  await page.selectOption('#design-obj-1', 'kinv_mean');
  await page.selectOption('#design-sense-1', 'max');
  await page.selectOption('#design-obj-2', 'length');
  await page.selectOption('#design-sense-2', 'min');
  await page.selectOption('#design-cuspidal', 'yes');
  await page.fill('#design-d3', '1.8:2.4');
  await page.fill('#design-d4', '1.2:1.8');
  await page.fill('#design-r2', '1:1');
  // a topology names the family's classes: unticking one is explained
  await page.setChecked('#design-wt-WT5', false);
  await page.click('#design-run');
  await page.waitForFunction(() => /classes of the paper's family/.test(document.getElementById('design-error').textContent));
  await page.setChecked('#design-wt-WT5', true);
  await page.press('#design-r2', 'Enter');
  const t = await designDone(page, 300000);
  assert.equal(await text(page, 'design-error'), '');
  console.log(`design search of a twisted robot (α3 = 87°) in the page (2 workers): first front ${t.first} ms, refined ${t.full} ms, ${t.front} designs`);
  // the CLI's study of the same robots: the same best mean K⁻¹
  const c = cli('design', '--alpha3', '87', '--maximize', 'kinv_mean', '--minimize', 'length', '--cuspidal', 'yes',
    '--d3', '1.8:2.4', '--d4', '1.2:1.8', '--r2', '1:1', '--json');
  assert.equal(c.alpha3, 87);
  const best = Math.max(...c.front.map(d => d.kinv_mean));
  const head = await page.evaluate(() => [...document.querySelectorAll('#design-table th')].map(th => th.dataset.sort));
  const table = await page.evaluate(() => [...document.querySelectorAll('#design-rows tr')].map(tr => [...tr.children].map(td => td.textContent)));
  assert.equal(table.length, t.front);
  const pageBest = Math.max(...table.map(r => Number(r[head.indexOf('kinv_mean')])));
  assert.ok(Math.abs(pageBest - best) < 1e-3, `page ${pageBest} vs CLI ${best}`);
  assert.ok(Math.abs(t.front - c.front.length) <= Math.max(3, 0.2 * c.front.length), `fronts of ${t.front} and ${c.front.length}`);
  // no topology outside the family: every row's WT is —, every design cuspidal
  assert.ok(table.every(r => r[head.indexOf('wt')] === '—' && r[head.indexOf('cuspidal')] === 'yes'), JSON.stringify(table[0]));
  // pick a design with the keyboard: the robot of the study's twists is selected
  const second = table[1];
  await page.focus('#design-rows tr:nth-child(2)');
  await page.keyboard.press('Enter');
  await page.waitForFunction(d => Math.abs(Number(document.getElementById('val-d3').textContent) - d) < 1e-3,
    Number(second[head.indexOf('d3')]));
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  const h = new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));
  assert.equal(h.get('a3'), '87', 'the pick keeps the twists');
  assert.equal(await page.inputValue('#a3-input'), '87');
  assert.equal(await text(page, 'val-cuspidal'), 'yes');
  assert.equal(await text(page, 'val-wt'), '—');
  // the read-outs of the picked robot are the CLI's
  const k = cli('classify', String(h.get('d3')), String(h.get('d4')), '1', '--alpha3', '87', '--json');
  assert.equal(await text(page, 'val-cusps'), String(k.geometry.cusps));
  await done(page);
});

test('panels export as SVG and PNG files', async () => {
  const page = await newPage();
  await load(page, '#d3=2.491&d4=4.781&r2=1');
  for (const id of ['param-map', 'section', 'joint-space']) {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`button[data-export-svg="${id}"]`)]);
    assert.equal(dl.suggestedFilename(), `ortho3r-${id}-d3_2.491-d4_4.781-r2_1.svg`, 'the parameters in the name');
    const file = path.join(SHOTS, `${id}.svg`);
    await dl.saveAs(file);
    const svg = (await import('node:fs')).readFileSync(file, 'utf8');
    assert.ok(svg.startsWith('<svg') && svg.includes('<polyline'), `${id}.svg is a vector drawing`);
    // (the title may wrap over lines in a narrow panel)
    assert.ok(svg.includes('(2.491,') && svg.includes('4.781,') && svg.includes('WT7'), `${id}.svg names its manipulator`);
    const [png] = await Promise.all([page.waitForEvent('download'), page.click(`button[data-export="${id}"]`)]);
    assert.equal(png.suggestedFilename(), `ortho3r-${id}-d3_2.491-d4_4.781-r2_1.png`);
    const [ph, ch] = await page.evaluate(id => [Number(document.getElementById('last-svg').dataset.pngHeight), document.getElementById(id).height], id);
    assert.ok(ph > ch, `the PNG (${ph} px) has a legend strip below the panel (${ch} px)`);
  }
  assert.equal(await text(page, 'error'), '');
  // for slides: the PNG at 3× the panel's pixels, redrawn (read from the file)
  await page.selectOption('#png-scale', '3');
  const [big] = await Promise.all([page.waitForEvent('download'), page.click('button[data-export="section"]')]);
  const bigFile = path.join(SHOTS, 'section-3x.png');
  await big.saveAs(bigFile);
  const head = (await import('node:fs')).readFileSync(bigFile);
  const [fw, fh] = [head.readUInt32BE(16), head.readUInt32BE(20)];
  const cw = await page.evaluate(() => document.getElementById('section').width);
  assert.equal(fw, 3 * cw, `a 3× PNG is ${3 * cw} px wide (${fw})`);
  assert.ok(fh > 3 * (await page.evaluate(() => document.getElementById('section').height)), 'with its legend strip');
  await page.selectOption('#png-scale', '1');
  // the exported section renders in the browser like the page's own panel
  const svgPage = await newPage();
  for (const id of ['section', 'param-map', 'joint-space']) {
    await svgPage.goto('file://' + path.join(SHOTS, `${id}.svg`));
    assert.equal(await svgPage.locator('parsererror').count(), 0, `${id}.svg is well-formed`);
    await svgPage.screenshot({ path: path.join(SHOTS, `${id}-svg.png`) });
  }
  await done(svgPage);
  await done(page);
});


// ---- the path lab (issue #12) ----

const sectionPoint = (page, rho, z) => toClient(page, 'section', rho, z);

test('path lab: a loop drawn by clicks around a cusp changes posture; drag, hash, redraw time', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  await page.check('#path-draw');
  // four clicks around the cusp at (1.355, -0.505), then a double-click on the first
  const pts = [[1.75, -0.5], [1.355, -0.1], [0.95, -0.5], [1.355, -0.9]];
  for (const [rho, z] of pts) {
    const p = await sectionPoint(page, rho, z);
    await page.mouse.click(p.x, p.y);
  }
  assert.equal((await page.inputValue('#path-points')).split(';').length, 4);
  const first = await sectionPoint(page, ...pts[0]);
  await page.mouse.dblclick(first.x, first.y);
  await page.waitForFunction(() => location.hash.includes('pclosed=1'));
  assert.ok(await page.isChecked('#path-closed'), 'the loop is closed');
  const verdict = await text(page, 'path-verdict');
  assert.match(verdict, /^Repeating this loop changes posture/, verdict);
  assert.match(verdict, /closed path, \d+ waypoints/);
  // the same loop through the CLI (its vertices as CSV waypoints, closed by
  // repeating the first): the same posture exchange
  const csv = 'x,y,z\n' + [...pts, pts[0]].map(([r, z]) => `${r},0,${z}`).join('\n') + '\n';
  const fromCli = JSON.parse(execFileSync(CLI, ['path', '2', '1.5', '1', '--csv', '-', '--json'], { input: csv, encoding: 'utf8' }));
  const exchange = fromCli.verdict.match(/after one turn ([^;]*)/)[1];
  assert.ok(verdict.includes(exchange), `page: ${verdict}\nCLI: ${fromCli.verdict}`);
  assert.match(await text(page, 'path-branches'), /returns as posture #/);
  // the posture list offers every branch
  const options = await page.locator('#path-posture option').count();
  assert.ok(options >= 4, `${options} posture options`);
  // drag the second point outwards: the path is retracked, the hash follows
  const hash0 = await page.evaluate(() => location.hash);
  const a = await sectionPoint(page, ...pts[1]);
  const b = await sectionPoint(page, 1.355, 0.05);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  const times = [];
  for (let k = 1; k <= 5; k++) {
    await page.mouse.move(a.x + (b.x - a.x) * k / 5, a.y + (b.y - a.y) * k / 5);
    times.push(Number(await page.locator('#path-status').getAttribute('data-ms')));
  }
  await page.mouse.up();
  await page.waitForFunction(h => location.hash !== h, hash0);
  // the dragged point is where the pointer left it (to the section's pixel)
  const moved = (await page.inputValue('#path-points')).split(';')[1].split(',').map(Number);
  assert.ok(Math.abs(moved[0] - 1.355) < 0.03 && Math.abs(moved[1] - 0.05) < 0.03, `moved to ${moved}`);
  const edit = Math.max(...times);
  console.log(`# path lab: redraw after a path edit (drag), ms: ${times.map(t => t.toFixed(1)).join(', ')} (max ${edit.toFixed(1)}; tracking ${await page.locator('#path-status').getAttribute('data-track-ms')} ms)`);
  assert.ok(times.every(t => t > 0), 'every drag step reported its time');
  // the hash restores the path in a fresh page
  const h = await page.evaluate(() => location.hash);
  const page2 = await newPage();
  await load(page2, h);
  assert.equal(await page2.inputValue('#path-points'), await page.inputValue('#path-points'));
  assert.equal(await text(page2, 'path-verdict'), await text(page, 'path-verdict'));
  await page.screenshot({ path: path.join(SHOTS, 'path-lab.png'), fullPage: true });
  await done(page2);
  await done(page);
});

test('path lab: preset, typed points with Enter, posture and animation, the non-cuspidal comparison', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  await page.selectOption('#path-preset', 'cusp');
  await page.waitForFunction(() => location.hash.includes('path='));
  assert.match(await text(page, 'path-verdict'), /changes posture/);
  // a preset the manipulator lacks: a message, the path kept
  const kept = await page.inputValue('#path-points');
  await page.selectOption('#path-preset', 'node');
  assert.match(await text(page, 'path-msg'), /no node/);
  assert.equal(await page.inputValue('#path-points'), kept);
  // choose the posture that comes back as another one and animate it
  const branches = await text(page, 'path-branches');
  const m = branches.match(/posture #(\d+) \([^)]*\): goes round and returns as posture #(\d+)/g)
    .map(s => s.match(/#(\d+).*#(\d+)/)).find(x => x[1] !== x[2]);
  assert.ok(m, branches);
  await page.selectOption('#path-posture', String(Number(m[1]) - 1));
  await page.waitForFunction(k => location.hash.includes(`pposture=${k}`), m[1]);
  await page.click('#path-animate');
  // the arm moves: screenshots taken until one differs (a condition, not a fixed wait)
  const armShot = async () => page.screenshot({ clip: await page.locator('#arm').boundingBox() });
  const mid = await armShot();
  let moved = false;
  for (let t0 = Date.now(); !moved && Date.now() - t0 < 60000;) moved = !mid.equals(await armShot());
  assert.ok(moved, 'the arm moved');
  // typed points and Enter: a small loop inside the 4-solution region
  await page.fill('#path-points', '2,0.5; 2.05,0.55; 1.97,0.56');
  await page.check('#path-closed');
  await page.press('#path-points', 'Enter');
  await page.waitForFunction(() => location.hash.includes('path=2,0.5;2.05,0.55;1.97,0.56&pclosed=1'));
  assert.match(await text(page, 'path-verdict'), /all 4 postures can follow the whole path/i);
  assert.match(await text(page, 'path-verdict'), /returns as itself/);
  // bad typed points: a message, the last path kept
  await page.fill('#path-points', '2,0.5; banana');
  await page.click('#path-apply');
  assert.match(await text(page, 'path-msg'), /must be ρ,z/);
  assert.match(page.url(), /path=2,0.5;2.05,0.55;1.97,0.56/);
  // back to the cusp loop, then compare with a non-cuspidal manipulator
  await page.selectOption('#path-preset', 'cusp');
  await page.click('#path-compare');
  await page.waitForFunction(() => !location.hash.startsWith('#d3=2&d4=1.5&'));
  assert.equal(await text(page, 'val-cusps'), '0');
  assert.doesNotMatch(await text(page, 'path-verdict'), /changes posture/);
  assert.match(await text(page, 'path-compare'), /Back to \(2, 1.5, 1\)/);
  assert.match(await text(page, 'path-msg'), /nearest non-cuspidal manipulator with the same r2 = 1, [\d.]+ away .* reaches every point of the path/);
  await page.click('#path-compare');
  await page.waitForFunction(() => location.hash.startsWith('#d3=2&d4=1.5&r2=1'));
  assert.match(await text(page, 'path-verdict'), /changes posture/);
  await done(page);
});

test('the URL keeps the view; arrowing through the overlay list starts one computation; off-map notes', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  const gen0 = Number(await page.locator('#overlay-status').getAttribute('data-gen'));
  await page.focus('#overlay');
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  await page.waitForFunction(() => location.hash.includes('ov=kinv-max'), null, { timeout: 20000 });
  const gen1 = Number(await page.locator('#overlay-status').getAttribute('data-gen'));
  assert.equal(gen1 - gen0, 1, 'one computation for two steps of the keyboard');
  // one notch of the wheel over the map: one new computation, even after the
  // browser hands the written hash back
  const c = await mapPoint(page, 2.1234, 1.6543);
  await page.mouse.move(c.x, c.y);
  await page.evaluate(() => { window.hashEchoes = 0; addEventListener('hashchange', () => { window.hashEchoes += 1; }); });
  await page.mouse.wheel(0, 120);
  await page.waitForFunction(() => location.hash.includes('win='), null, { timeout: 20000 });
  // the page has handled the browser's echo of the hash it wrote (its own
  // listener runs before this one)
  await page.waitForFunction(() => window.hashEchoes >= 1, null, { timeout: 20000 });
  const gen2 = Number(await page.locator('#overlay-status').getAttribute('data-gen'));
  assert.equal(gen2 - gen1, 1, 'one computation for one wheel step');
  await page.click('#reset-view');
  await page.waitForFunction(() => !location.hash.includes('win='), null, { timeout: 20000 });
  await page.check('#kinv-heat');
  const p = await toClient(page, 'section', 2.2, 0.3);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => location.hash.includes('pick='));
  const h = await page.evaluate(() => location.hash);
  assert.match(h, /ov=kinv-max&heat=1&pick=/);
  // a fresh page from the link: the same overlay, heat map and clicked point
  const page2 = await newPage();
  await load(page2, h);
  assert.equal(await page2.inputValue('#overlay'), 'kinv-max');
  assert.ok(await page2.isChecked('#kinv-heat'));
  assert.equal(await text(page2, 'ik-out'), await text(page, 'ik-out'));
  await done(page2);
  // a selection off the map, an r2 beyond the slider: said under the map
  await page.fill('#d3-input', '2');
  await page.fill('#d4-input', '50');
  await page.fill('#r2-input', '10');
  await page.press('#r2-input', 'Enter');
  await page.waitForFunction(() => location.hash.startsWith('#d3=2&d4=50&r2=10'));
  assert.match(await text(page, 'map-note'), /outside the map's window.*r2 = 10 is beyond the slider/);
  await done(page);
});

test('the guided tour: eleven steps with next/previous, a deep link, leave anywhere; the glossary', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  assert.ok(await page.locator('#tour').isHidden());
  await page.click('#tour-start');
  assert.ok(await page.locator('#tour').isVisible());
  const titles = [];
  const STEPS = 11;
  for (let k = 1; k <= STEPS; k++) {
    assert.equal(await text(page, 'tour-count'), `step ${k} of ${STEPS}`);
    titles.push(await text(page, 'tour-title'));
    assert.ok(await page.locator('.tour-look').count() >= 1, `step ${k} points at something`);
    // what the step points at comes on screen (the page scrolls to it)
    await page.waitForFunction(() => [...document.querySelectorAll('.tour-look')].some(e => {
      const r = e.getBoundingClientRect();
      return r.width > 0 && r.bottom > 0 && r.top < innerHeight;
    }), null, { timeout: 20000 }).catch(() => assert.fail(`step ${k}: its outlined element is on screen`));
    await page.waitForFunction(k => location.hash.endsWith(`tour=${k}`), k);
    if (k === 3) assert.match(await text(page, 'ik-out'), /4 solutions/);
    if (k === 5) assert.equal(await text(page, 'val-cavity'), 'yes');
    if (k === 11) {
      // not exactly orthogonal: no WT label, still cuspidal, as the CLI says
      const c = cli('classify', '2', '1.5', '1', '--alpha3', '87', '--json');
      assert.equal(await text(page, 'val-wt'), '—');
      assert.equal(await text(page, 'val-cuspidal'), c.cuspidal ? 'yes' : 'no');
      assert.equal(await text(page, 'val-cusps'), String(c.geometry.cusps));
      assert.equal(await page.inputValue('#a3-input'), '87');
      // the map runs over the robot's neighbours, d3 × α3
      assert.match(await text(page, 'map-heading'), /^Classes over d3 \/ d2 × α3 \(°\)/);
      await page.waitForFunction(() => document.getElementById('overlay-status').hasAttribute('data-class-first-ms'));
      assert.match((await page.locator('#wt-legend li').allTextContents()).join('|'), /2 cusps.*\|.*4 cusps|4 cusps.*\|.*2 cusps/);
    }
    if (k < STEPS) await page.click('#tour-next');
  }
  assert.equal(new Set(titles).size, STEPS);
  assert.ok(await page.isDisabled('#tour-next'));
  await page.click('#tour-prev');
  assert.equal(await text(page, 'tour-count'), `step ${STEPS - 1} of ${STEPS}`);
  assert.equal(await text(page, 'val-wt'), 'WT3', 'back to the family: the step before has no twists');
  // leave: the step's state stays, the panel goes
  await page.click('#tour-leave');
  assert.ok(await page.locator('#tour').isHidden());
  await page.waitForFunction(() => !location.hash.includes('tour='));
  // a deep link to the posture-change step animates at the clicked point
  const page2 = await newPage();
  await load(page2, '#tour=4');
  assert.equal(await text(page2, 'tour-count'), 'step 4 of 11');
  assert.match(await text(page2, 'posture-msg'), /of the clicked point \(ρ, z\) = \(2\.200, 0\.300\)/);
  await page2.screenshot({ path: path.join(SHOTS, 'tour-step4.png') });
  await done(page2);
  // the glossary: a click on a read-out's name opens it at that term
  await page.click('th[data-term="kinv-mean"]');
  assert.ok(await page.locator('#glossary').isVisible());
  assert.match(await page.locator('#glossary dt.current').textContent(), /mean K⁻¹/);
  assert.match(await page.locator('th[data-term="kinv-mean"]').getAttribute('title'), /higher is better/);
  await page.click('#glossary button');
  assert.ok(await page.locator('#glossary').isHidden());
  // from the keyboard: focus a term, Enter
  await page.focus('th[data-term="cavity"]');
  await page.keyboard.press('Enter');
  assert.ok(await page.locator('#glossary').isVisible(), 'Enter on a term opens the glossary');
  assert.match(await page.locator('#glossary dt.current').textContent(), /toroidal cavity/);
  await page.keyboard.press('Escape');
  assert.ok(await page.locator('#glossary').isHidden());
  // Escape leaves the tour, but not while the glossary is open over it
  await page.click('#tour-start');
  assert.ok(await page.locator('#tour').isVisible());
  await page.click('th[data-term="cavity"]');
  await page.keyboard.press('Escape');
  assert.ok(await page.locator('#glossary').isHidden());
  assert.ok(await page.locator('#tour').isVisible(), 'the first Escape only closes the glossary');
  // an Escape typed in a field stays the field's
  await page.focus('#d3-input');
  await page.keyboard.press('Escape');
  assert.ok(await page.locator('#tour').isVisible(), 'Escape in a field keeps the tour');
  await page.focus('#tour-next');
  await page.keyboard.press('Escape');
  assert.ok(await page.locator('#tour').isHidden(), 'Escape leaves the tour');
  await page.waitForFunction(() => !location.hash.includes('tour='));
  await done(page);
});

// ---- the second walk-through (a teacher at 1280 × 720) ----

/** A 1280 × 720 page (a projector) that records its errors. */
async function projector() {
  const page = await openPage({ viewport: { width: 1280, height: 720 } });
  page.consoleErrors = [];
  page.on('pageerror', e => page.consoleErrors.push(String(e)));
  return page;
}

/** The box of `sel` is inside the viewport. */
async function onScreen(page, sel) {
  const b = await page.locator(sel).boundingBox();
  const vp = page.viewportSize();
  return b && b.width > 0 && b.x >= -1 && b.y >= -1 && b.x + b.width <= vp.width + 1 && b.y + b.height <= vp.height + 1;
}

test('the first screen says where to start; the glossary opens at its top with every term', async () => {
  const page = await projector();
  await load(page, '');
  assert.ok(await onScreen(page, '#welcome'), 'the welcome line is on the first screen');
  assert.match(await text(page, 'welcome'), /New here\? Take the tour/);
  await page.click('#welcome');
  await page.waitForFunction(() => document.getElementById('tour-count').textContent.trim() === 'step 1 of 11');
  assert.ok(await page.locator('#welcome').isHidden(), 'not while touring');
  await page.click('#tour-leave');
  // the glossary from its button: the title and the first terms in view
  await page.click('#glossary-open');
  assert.ok(await page.locator('#glossary').isVisible());
  const top = await page.evaluate(() => {
    const d = document.getElementById('glossary'), t = document.getElementById('glossary-title').getBoundingClientRect();
    const r = d.getBoundingClientRect();
    return { scroll: d.scrollTop, titleInside: t.top >= r.top - 1 && t.bottom <= r.bottom + 1 };
  });
  assert.ok(top.scroll === 0 && top.titleInside, `the glossary opens at its top ${JSON.stringify(top)}`);
  const terms = await page.locator('#glossary dt').allTextContents();
  for (const t of ['S1 / S2', 'WS1 / WS2', 'C1–C4 (cusp surfaces)', 'E1–E3 (node surfaces)', 'Pareto front']) {
    assert.ok(terms.includes(t), `the glossary defines ${t}`);
  }
  await page.keyboard.press('Escape');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('Back through three Applies ends at the page as it opened: the default manipulator', async () => {
  const page = await projector();
  await load(page, '');
  assert.equal(await text(page, 'val-d3'), '2.0000');
  for (const [d3, d4, r2] of [['3', '1', '2'], ['1', '2', '0.8'], ['1.5', '2.25', '0.5']]) {
    await page.fill('#d3-input', d3);
    await page.fill('#d4-input', d4);
    await page.fill('#r2-input', r2);
    await page.click('#apply');
    await page.waitForFunction(d => location.hash.startsWith(`#d3=${d}&`), d3);
  }
  for (let k = 0; k < 3; k++) {
    const h = await page.evaluate(() => location.hash);
    await page.goBack();
    await page.waitForFunction(h => location.hash !== h, h);
  }
  assert.equal(await page.evaluate(() => location.hash), '');
  await page.waitForFunction(() => document.getElementById('val-d3').textContent === '2.0000');
  assert.deepEqual([await text(page, 'val-d3'), await text(page, 'val-d4'), await text(page, 'val-r2')],
    ['2.0000', '1.5000', '1.0000']);
  assert.equal(await page.inputValue('#d3-input'), '2.0000');
  assert.equal(await text(page, 'error'), '');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('legends list only what their panel draws', async () => {
  const page = await projector();
  await load(page, '#d3=2&d4=1.5&r2=1');
  const items = id => page.locator(`#${id} li`).allTextContents();
  assert.ok(!(await items('section-legend')).includes('node'), 'a WT3 has no node');
  let joint = await items('joint-legend');
  assert.ok(joint.some(l => l.startsWith('aspects')) && !joint.some(l => l.includes('K⁻¹')), joint.join(' | '));
  await page.check('#kinv-heat');
  await page.waitForFunction(() => document.getElementById('joint-legend').textContent.includes('K⁻¹ = 0'));
  joint = await items('joint-legend');
  assert.ok(!joint.some(l => l.startsWith('aspects')), joint.join(' | '));
  await page.uncheck('#kinv-heat');
  await page.fill('#d3-input', '3');
  await page.fill('#d4-input', '0.5');
  await page.press('#d4-input', 'Enter');
  await page.waitForFunction(() => document.getElementById('section-legend').textContent.includes('node'));
  await page.close();
});

test('the section zooms on a projector: the wheel about the pointer, the buttons, the URL, a new manipulator', async () => {
  const page = await projector();
  await load(page, '#d3=2&d4=1.5&r2=1');
  const view = async () => (await page.getAttribute('#section', 'data-view')).split(',').map(Number);
  const [x0, x1] = await view();
  // four wheel steps in at the cusp (1.355, -0.505): it stays under the pointer
  const p = await toClient(page, 'section', 1.355, -0.505);
  await page.mouse.move(p.x, p.y);
  for (let k = 0; k < 4; k++) {
    const before = (await view())[1];
    await page.mouse.wheel(0, -100);
    await page.waitForFunction(b => Number(document.getElementById('section').dataset.view.split(',')[1]) !== b, before);
  }
  const z = await view();
  assert.ok((x1 - x0) / (z[1] - z[0]) > 2.3, `zoomed ${(x1 - x0) / (z[1] - z[0])}×`);
  const q = await toClient(page, 'section', 1.355, -0.505);
  assert.ok(Math.hypot(q.x - p.x, q.y - p.y) < 3, 'the cusp stays under the pointer');
  await page.waitForFunction(() => location.hash.includes('swin='));
  assert.match(await text(page, 'section-zoom-level'), /^zoomed ×2\.4/);
  await page.locator('#section').screenshot({ path: path.join(SHOTS, 'section-zoomed.png') });
  // a click still lands where it points
  const c = await toClient(page, 'section', 1.5, -0.3);
  await page.mouse.click(c.x, c.y);
  await page.waitForFunction(() => location.hash.includes('pick='));
  const pick = (await page.evaluate(() => location.hash)).match(/pick=([-\d.]+),([-\d.]+)/).slice(1).map(Number);
  assert.ok(Math.abs(pick[0] - 1.5) < 0.01 && Math.abs(pick[1] + 0.3) < 0.01, `picked ${pick}`);
  // the buttons: out, then the whole workspace
  await page.click('#section-zoom-out');
  await page.waitForFunction(w => Number(document.getElementById('section').dataset.view.split(',')[1]) - Number(document.getElementById('section').dataset.view.split(',')[0]) > w, z[1] - z[0]);
  await page.click('#section-zoom-reset');
  await page.waitForFunction(() => !location.hash.includes('swin='));
  assert.deepEqual((await view()).slice(0, 2), [x0, x1]);
  // zoomed again, then another manipulator: its whole workspace
  await page.click('#section-zoom-in');
  await page.waitForFunction(() => location.hash.includes('swin='));
  await page.fill('#d3-input', '3');
  await page.press('#d3-input', 'Enter');
  await page.waitForFunction(() => location.hash.startsWith('#d3=3&') && !location.hash.includes('swin='));
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('the path lab on a projector: the key fact first and next to the drawing, the posture that changes chosen, the arm says what it became', async () => {
  const page = await projector();
  await load(page, '#d3=2&d4=1.5&r2=1');
  await page.selectOption('#path-preset', 'cusp');
  await page.waitForFunction(() => location.hash.includes('path='));
  // the verdict starts with what the loop does
  assert.match(await text(page, 'path-verdict'), /^Repeating this loop changes posture: after one turn posture #(\d) returns as posture #(\d)/);
  // under the section where the loop is drawn, the same key fact, on the screen with the section
  await page.locator('#section').scrollIntoViewIfNeeded();
  assert.match(await text(page, 'section-path'), /^Path: Repeating this loop changes posture/);
  assert.ok(await onScreen(page, '#section-path'), 'the key fact is on screen with the section');
  // the posture chosen is the one that changes (the URL names none)
  const [, a, b] = (await text(page, 'path-verdict')).match(/posture #(\d) returns as posture #(\d)/);
  const chosen = await page.evaluate(() => Number(document.getElementById('path-posture').value) + 1);
  assert.equal(chosen, Number(a), 'the lab chose the posture that comes back as another');
  assert.ok(!(await page.evaluate(() => location.hash)).includes('pposture'));
  // animate: the arm says which posture it came back as
  await page.click('#path-animate');
  await page.waitForFunction(b => (document.getElementById('arm').dataset.caption || '').includes(`→ #${b}`), b, { timeout: 60000 });
  assert.match(await page.getAttribute('#arm', 'data-caption'), new RegExp(`^posture #${a} → #${b}: one turn changed the posture`));
  // Compare: its message is read in full (its box shows all of it)
  await page.click('#path-compare');
  await page.waitForFunction(() => document.getElementById('path-msg').textContent.includes('nearest non-cuspidal'));
  const clip = await page.evaluate(() => { const e = document.getElementById('path-msg'); return [e.scrollHeight, e.clientHeight]; });
  assert.ok(clip[0] <= clip[1] + 1, `the compare message fits its box (${clip[0]} px in ${clip[1]} px)`);
  // nothing drawn over it: the element at its middle is itself
  const free = await page.evaluate(() => {
    const e = document.getElementById('path-msg'); e.scrollIntoView({ block: 'center' });
    const r = e.getBoundingClientRect(); const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    return e.contains(hit);
  });
  assert.ok(free, 'the compare message is not under another element');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

/** What the current tour step names, the tour box and the viewport, as
 * client boxes. */
async function tourBoxes(page) {
  return page.evaluate(() => {
    const r = e => { const b = e.getBoundingClientRect(); return { x: b.left, y: b.top, r: b.right, b: b.bottom, w: b.width, h: b.height }; };
    return {
      looks: [...document.querySelectorAll('.tour-look')].map(e => ({ id: e.id, ...r(e) })),
      tour: r(document.getElementById('tour')), vw: innerWidth, vh: innerHeight,
    };
  });
}

/** Why the step's boxes fail: each named element shown, inside the
 * viewport, not under the tour box (empty when all is well). */
function tourFaults(bx) {
  const f = [];
  const t = bx.tour;
  for (const l of bx.looks) {
    const box = `[${l.x.toFixed(0)}, ${l.y.toFixed(0)}, ${l.r.toFixed(0)}, ${l.b.toFixed(0)}]`;
    if (!(l.w > 0 && l.h > 0)) f.push(`#${l.id} is not shown`);
    else if (l.x < -1 || l.y < -1 || l.r > bx.vw + 1 || l.b > bx.vh + 1) f.push(`#${l.id} ${box} leaves the ${bx.vw}×${bx.vh} viewport`);
    else if (l.x < t.r && t.x < l.r && l.y < t.b && t.y < l.b) f.push(`#${l.id} ${box} is under the tour box`);
  }
  return f;
}

for (const [name, options] of [
  ['a projector (1280 × 720)', { viewport: { width: 1280, height: 720 } }],
  ['a phone (390 × 844)', { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true }],
]) {
  test(`every tour step shows what its text names on ${name}, beside the tour box`, async () => {
    const ctx = await openContext(options);
    const page = await ctx.newPage();
    page.consoleErrors = [];
    page.on('pageerror', e => page.consoleErrors.push(String(e)));
    await load(page, '#d3=2&d4=1.5&r2=1');
    const tag = options.viewport.width > 700 ? '1280' : 'phone';
    await page.click('#tour-start');
    for (let k = 1; k <= 11; k++) {
      await page.waitForFunction(k => location.hash.endsWith(`tour=${k}`)
        && document.getElementById('tour-count').textContent.trim() === `step ${k} of 11`, k);
      const want = await page.evaluate(() => document.querySelectorAll('.tour-look').length);
      assert.ok(want >= 1, `step ${k} names something`);
      // the map of step 11 drawn whole before the picture is taken (its
      // speed on this screen reported)
      if (k === 11) {
        await page.waitForFunction(() => document.getElementById('overlay-status').hasAttribute('data-class-full-ms'),
          null, { timeout: 600000 });
        const st = await page.evaluate(() => ({ ...document.getElementById('overlay-status').dataset }));
        console.log(`${name}, step 11: class map d3 × α3 first picture ${st.classFirstMs} ms, full ${st.classFullMs} ms, ${st.classComputed} cells`);
      }
      const bx = await tourBoxes(page);
      await page.screenshot({ path: path.join(SHOTS, `tour-${tag}-step${k}.png`) });
      assert.deepEqual(tourFaults(bx), [], `${name}, step ${k} (${await text(page, 'tour-title')})`);
      if (k < 11) await page.click('#tour-next');
    }
    // leaving the tour brings every panel back
    await page.click('#tour-leave');
    assert.ok(await page.locator('#design').isVisible() && await page.locator('#path-lab').isVisible());
    assert.deepEqual(page.consoleErrors, []);
    await ctx.close();
  });
}

/** The boxes of every panel and canvas, rounded to the pixel. */
async function boxes(page) {
  return page.evaluate(() => [...document.querySelectorAll('main > .panel, canvas')].map(e => {
    const r = e.getBoundingClientRect();
    return `${e.id || e.querySelector('h2')?.textContent}: ${Math.round(r.x)},${Math.round(r.y + scrollY)} ${Math.round(r.width)}x${Math.round(r.height)}`;
  }));
}

for (const [w, h] of [[1280, 720], [1920, 1080]]) {
  test(`a stable layout at ${w}x${h}: no panel moves or resizes when texts change`, async () => {
    const page = await openPage({ viewport: { width: w, height: h } });
    page.consoleErrors = [];
    page.on('pageerror', e => page.consoleErrors.push(String(e)));
    await load(page, '#d3=2&d4=1.5&r2=1');
    if (w === 1280) {
      // a projector: the map, the section and the main read-outs on the first screen
      for (const id of ['param-map', 'section', 'val-wt', 'val-kinv-mean', 'val-prop4']) {
        const b = await page.locator(`#${id}`).boundingBox();
        assert.ok(b.x >= 0 && b.x + b.width <= w && b.y >= 0 && b.y + b.height <= h, `${id} at ${JSON.stringify(b)}`);
      }
    }
    const before = await boxes(page);
    const steps = [];
    // hovers over the three panels
    for (const [id, x, y] of [['param-map', 2.5, 2.5], ['section', 2.2, 0.3], ['joint-space', 20, 40]]) {
      await page.locator(`#${id}`).scrollIntoViewIfNeeded();
      const p = await toClient(page, id, x, y);
      await page.mouse.move(p.x, p.y);
      steps.push(`hover ${id}`);
      assert.deepEqual(await boxes(page), before, `after hover on ${id}`);
    }
    // a click on the section lists four solutions
    await page.locator('#section').scrollIntoViewIfNeeded();
    const p = await toClient(page, 'section', 2.2, 0.3);
    await page.mouse.click(p.x, p.y);
    assert.match(await text(page, 'ik-out'), /4 solutions/);
    assert.deepEqual(await boxes(page), before, 'after the IK list');
    await page.click('#posture');
    assert.deepEqual(await boxes(page), before, 'after the posture message');
    await page.click('details summary');
    // a help text may make its panel taller, never wider or moved
    const noHeight = b => b.replace(/x\d+$/, '');
    assert.equal(noHeight((await boxes(page))[0]), noHeight(before[0]), 'the map panel after opening its help');
    await page.evaluate(() => scrollTo(0, 0));
    await page.screenshot({ path: path.join(SHOTS, `layout-${w}x${h}.png`) });
    void steps;
    await done(page);
  });
}

test('offline: after the first visit the page works without the network', async () => {
  const page = await newPage();
  await load(page, '#d3=3&d4=1.7&r2=1');
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(() => caches.has('ortho3r-v1'));
  await page.context().setOffline(true);
  await page.reload();
  await page.waitForFunction(() => document.body.dataset.state === 'ready', null, { timeout: 20000 });
  assert.equal(await text(page, 'val-kinv-mean'), '0.2289', 'computed offline');
  // the workers load offline too: an overlay fills
  await page.selectOption('#overlay', 'kinv-mean');
  await page.waitForFunction(() => document.getElementById('overlay-status').dataset.coarseMs !== undefined, null, { timeout: 20000 });
  await page.context().setOffline(false);
  await done(page);
});

test('embeddable: ?embed=section shows that panel alone at the frame size, with a link', async () => {
  const page = await openPage({ viewport: { width: 600, height: 400 } });
  page.consoleErrors = [];
  await page.goto(`${base}/?embed=section#d3=2&d4=1.5&r2=1`);
  await page.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.equal(await page.locator('body').getAttribute('data-embed'), 'section');
  const box = await page.locator('#section').boundingBox();
  assert.ok(box.height >= 390 && box.width >= 200 && box.width <= 0.7 * 400, `canvas ${box.width}x${box.height}`);
  // the workspace fills the drawing: ρ runs to about ρmax = 4.66, not 15
  const view = (await page.getAttribute('#section', 'data-view')).split(',').map(Number);
  assert.ok(view[1] < 1.4 * 4.662, `ρ runs to ${view[1]}`);
  for (const id of ['param-map', 'joint-space', 'arm', 'd3-input']) assert.ok(await page.locator(`#${id}`).isHidden(), `${id} hidden`);
  assert.match(await page.locator('#embed-link').getAttribute('href'), /^\.\/#d3=2&d4=1.5&r2=1/);
  // the legend beside the drawing, inside the frame
  const leg = await page.locator('#section-legend').boundingBox();
  assert.ok(leg && leg.x >= box.x + box.width - 1 && leg.x + leg.width <= 601, `legend ${JSON.stringify(leg)}`);
  // a click answers with the point's solutions, on screen
  const p = await toClient(page, 'section', 2.2, 0.3);
  await page.mouse.click(p.x, p.y);
  await page.waitForFunction(() => location.hash.includes('pick='));
  assert.match(await text(page, 'ik-out'), /4 solutions/);
  const ik = await page.locator('#ik-out').boundingBox();
  assert.ok(ik.y >= 0 && ik.y + 20 <= 400 && ik.x + ik.width <= 601, `solutions at ${JSON.stringify(ik)}`);
  await page.screenshot({ path: path.join(SHOTS, 'embed-section.png') });
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
  // an unknown panel name: the whole page, saying what is accepted
  const bogus = await openPage({ viewport: { width: 1280, height: 720 } });
  await bogus.goto(`${base}/?embed=bogus#d3=2&d4=1.5&r2=1`);
  await bogus.waitForFunction(() => document.body.dataset.state === 'ready');
  assert.match(await text(bogus, 'error'), /\?embed= takes map, section, joint or arm \(not "bogus"\)/);
  assert.ok(await bogus.locator('#param-map').isVisible());
  await bogus.close();
});

test('a report of the design: one HTML file with the panels, every read-out, the link and the date', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1&pick=2.2,0.3');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#report')]);
  assert.equal(dl.suggestedFilename(), 'ortho3r-report-d3_2-d4_1.5-r2_1.html');
  const file = path.join(SHOTS, 'report.html');
  await dl.saveAs(file);
  const html = (await import('node:fs')).readFileSync(file, 'utf8');
  assert.equal((html.match(/<svg/g) || []).length, 3, 'map, section, joint space as SVG');
  for (const what of ['parameter plane', 'workspace half-section', 'joint space']) {
    assert.ok(html.includes(`ortho3r — ${what}`), `the ${what} carries its legend strip`);
  }
  assert.match(html, /<img alt="the arm" src="data:image\/png;base64,/);
  assert.match(html, /<td id="val-wt">WT3<\/td>/);
  assert.match(html, /<td id="val-kinv-mean">0.2094<\/td>/);
  assert.match(html, /href="http:\/\/127.0.0.1:\d+\/#d3=2&amp;d4=1.5&amp;r2=1&amp;pick=2.2,0.3"/);
  assert.match(html, /Made on \d{4}-\d\d-\d\dT/);
  // the read-outs alone, as CSV
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#readouts-csv')]);
  assert.equal(csv.suggestedFilename(), 'ortho3r-readouts-d3_2-d4_1.5-r2_1.csv');
  await csv.saveAs(path.join(SHOTS, 'readouts.csv'));
  const rows = (await import('node:fs')).readFileSync(path.join(SHOTS, 'readouts.csv'), 'utf8');
  assert.match(rows, /^quantity,value\n/);
  assert.match(rows, /\ntopology,WT3\n/);
  // it renders on its own
  const view = await newPage();
  await view.goto('file://' + file);
  assert.equal(await view.locator('svg').count(), 3);
  await done(view);
  await done(page);
});

async function axe(page) {
  await page.addScriptTag({ path: path.join(ROOT, 'tests/e2e/node_modules/axe-core/axe.min.js') });
  const r = await page.evaluate(() => axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21aa'] } }));
  return r.violations.filter(v => v.impact === 'serious' || v.impact === 'critical')
    .map(v => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map(n => n.target.join(' ')).join(', ')}`);
}

test('accessible: axe-core finds no serious or critical violation; canvases are described; keyboard picking', async () => {
  const page = await newPage();
  await load(page, '#d3=2&d4=1.5&r2=1');
  assert.deepEqual(await axe(page), []);
  // every canvas says what it shows
  for (const id of ['param-map', 'section', 'joint-space', 'arm']) {
    const c = page.locator(`#${id}`);
    assert.equal(await c.getAttribute('role'), 'img');
    assert.ok((await c.getAttribute('aria-label')).length > 40, `${id} has a text alternative`);
  }
  assert.match(await page.locator('#section').getAttribute('aria-label'), /4 cusps/);
  // the section takes the keyboard: focus, arrows move the picked point, its solutions are listed
  await page.focus('#section');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => location.hash.includes('pick='));
  const first = await text(page, 'ik-out');
  assert.match(first, /solution/);
  await page.keyboard.press('Shift+ArrowUp');
  await page.waitForFunction(f => document.getElementById('ik-out').textContent.trim() !== f, first);
  // joint space: arrows move a read-out cursor
  await page.focus('#joint-space');
  await page.keyboard.press('ArrowLeft');
  assert.match(await text(page, 'joint-hover'), /θ2 = .*aspect \d of 2/);
  // with the tour and the glossary open, still clean
  await page.click('#tour-start');
  assert.deepEqual(await axe(page), []);
  await done(page);
});

test('HiDPI: canvases carry the device pixel ratio and clicks still land on their values', async () => {
  const ctx = await openContext({ viewport: { width: 1400, height: 1000 }, deviceScaleFactor: 2 });
  const page = await ctx.newPage();
  page.consoleErrors = [];
  page.on('pageerror', e => page.consoleErrors.push(String(e)));
  await load(page, '#d3=2&d4=1.5&r2=1');
  for (const id of ['param-map', 'section', 'joint-space', 'arm']) {
    const [w, css] = await page.evaluate(id => { const c = document.getElementById(id); return [c.width, c.getBoundingClientRect().width]; }, id);
    assert.ok(Math.abs(w - 2 * css) < 2, `${id}: ${w} canvas px for ${css} CSS px`);
  }
  await page.locator('#section').scrollIntoViewIfNeeded();
  const p = await toClient(page, 'section', 2.2, 0.3);
  await page.mouse.click(p.x, p.y);
  // (rAF polling is throttled in this second browser context: poll by time)
  await page.waitForFunction(() => location.hash.includes('pick='), null, { polling: 100 });
  const pick = (await page.evaluate(() => location.hash)).match(/pick=([\d.-]+),([\d.-]+)/).slice(1).map(Number);
  assert.ok(Math.abs(pick[0] - 2.2) < 0.02 && Math.abs(pick[1] - 0.3) < 0.02, `picked ${pick}`);
  await page.locator('#param-map').scrollIntoViewIfNeeded();
  const m = await toClient(page, 'param-map', 3.0, 1.7);
  await page.mouse.click(m.x, m.y);
  await page.waitForFunction(() => !location.hash.startsWith('#d3=2&'), null, { polling: 100 });
  const d = (await page.evaluate(() => location.hash)).match(/d3=([\d.]+)&d4=([\d.]+)/).slice(1).map(Number);
  assert.ok(Math.abs(d[0] - 3.0) < 0.02 && Math.abs(d[1] - 1.7) < 0.02, `selected ${d}`);
  // a new r2 re-classifies the map (at CSS pixels, enlarged to the device's)
  const r2ms = [];
  for (const r2 of ['0.7', '1.3', '0.9']) {
    await page.fill('#r2-input', r2);
    const t0 = await page.evaluate(() => performance.now());
    await page.press('#r2-input', 'Enter');
    await page.waitForFunction(r => location.hash.includes(`r2=${r}`) && document.body.dataset.state === 'ready', r2, { polling: 10 });
    r2ms.push(await page.evaluate(t => performance.now() - t, t0));
  }
  console.log(`  [timing] DPR 2, a new r2 (map re-classified, every panel redrawn): ${r2ms.map(t => t.toFixed(0)).join(', ')} ms`);
  await page.screenshot({ path: path.join(SHOTS, 'hidpi.png') });
  assert.deepEqual(page.consoleErrors, []);
  await ctx.close();
});

test('a phone (390x844): no sideways scrolling, a tap selects, a pinch zooms the map', async () => {
  const ctx = await openContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 1 });
  const page = await ctx.newPage();
  page.consoleErrors = [];
  page.on('pageerror', e => page.consoleErrors.push(String(e)));
  await load(page, '#d3=2&d4=1.5&r2=1');
  const sw = await page.evaluate(() => document.scrollingElement.scrollWidth);
  assert.ok(sw <= 390, `the page is ${sw} px wide`);
  const box = await page.locator('#param-map').boundingBox();
  assert.ok(box.width <= 390 && box.width > 300, `map ${box.width} px wide`);
  // a tap on the (scaled) map selects that manipulator
  const p = await toClient(page, 'param-map', 3.0, 1.7);
  await page.touchscreen.tap(p.x, p.y);
  await page.waitForFunction(() => !location.hash.startsWith('#d3=2&'), null, { polling: 100 });
  const d = (await page.evaluate(() => location.hash)).match(/d3=([\d.]+)&d4=([\d.]+)/).slice(1).map(Number);
  assert.ok(Math.abs(d[0] - 3) < 0.05 && Math.abs(d[1] - 1.7) < 0.05, `tapped ${d}`);
  // a pinch (two touch pointers moving apart) zooms in about their middle
  await page.evaluate(({ x, y }) => {
    const c = document.getElementById('param-map');
    const ev = (type, id, px) => c.dispatchEvent(new PointerEvent(type, { pointerId: id, clientX: px, clientY: y, pointerType: 'touch', isPrimary: id === 11, bubbles: true }));
    ev('pointerdown', 11, x - 20); ev('pointerdown', 12, x + 20);
    for (let k = 1; k <= 6; k++) { ev('pointermove', 11, x - 20 - 8 * k); ev('pointermove', 12, x + 20 + 8 * k); }
    ev('pointerup', 11, x - 68); ev('pointerup', 12, x + 68);
  }, { x: box.x + box.width / 2, y: box.y + box.height / 2 });
  await page.waitForFunction(() => location.hash.includes('win='), null, { polling: 100 });
  // the pinch selected nothing: the tapped manipulator stays
  const after = (await page.evaluate(() => location.hash)).match(/d3=([\d.]+)&d4=([\d.]+)/).slice(1).map(Number);
  assert.deepEqual(after, d, 'a pinch does not select');
  // a one-finger drag moves the selection
  const a0 = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const beforeDrag = await page.evaluate(() => location.hash);
  await page.evaluate(({ x, y }) => {
    const c = document.getElementById('param-map');
    const ev = (type, px) => c.dispatchEvent(new PointerEvent(type, { pointerId: 21, clientX: px, clientY: y, pointerType: 'touch', isPrimary: true, bubbles: true }));
    ev('pointerdown', x); for (let k = 1; k <= 5; k++) ev('pointermove', x + 6 * k); ev('pointerup', x + 30);
  }, a0);
  await page.waitForFunction(h => location.hash !== h, beforeDrag, { polling: 100 });
  const win = (await page.evaluate(() => location.hash)).match(/win=([^&]+)/)[1].split(',').map(Number);
  assert.ok(win[1] - win[0] < 4, `zoomed in: d3 span ${win[1] - win[0]}`);
  await page.screenshot({ path: path.join(SHOTS, 'phone.png'), fullPage: false });
  // the tour on a phone: its text folds away, leaving a strip with the buttons
  await page.click('#tour-start');
  const open = await page.locator('#tour').boundingBox();
  assert.ok(open.height <= 0.36 * 844, `tour box ${open.height} px high`);
  await page.click('#tour-fold');
  const folded = await page.locator('#tour').boundingBox();
  assert.ok(folded.height < 0.15 * 844 && folded.height < open.height, `folded tour box ${folded.height} px high`);
  assert.equal(await page.getAttribute('#tour-fold', 'aria-expanded'), 'false');
  await page.click('#tour-next');
  assert.equal(await text(page, 'tour-count'), 'step 2 of 11');
  assert.ok(await page.locator('#tour-text').isHidden(), 'it stays folded from step to step');
  await page.screenshot({ path: path.join(SHOTS, 'phone-tour-folded.png'), fullPage: false });
  await page.click('#tour-fold');
  assert.ok(await page.locator('#tour-text').isVisible());
  await page.click('#tour-leave');
  assert.deepEqual(page.consoleErrors, []);
  await ctx.close();
});
