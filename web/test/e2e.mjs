// End-to-end check of a report folder in headless Chromium (puppeteer-core, /usr/bin/chromium):
//
//   node test/e2e.mjs REPORT_DIR [--results PATH] [--screenshot-2d FILE] [--screenshot-3d FILE]
//                                [--chromium PATH]
//
// Prints one line per check; exits 1 with a one-line reason on the first failure (2 on bad usage).

import { cpSync, existsSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';
import { parseDataFile, decodePayload } from '../src/decode.js';
import { prepareWorld, prepareEpisode, EpisodeState } from '../src/episode.js';
import { PALETTE } from '../src/palette.js';

const t0 = Date.now();
let browser = null;
const temps = [];

function cleanup() {
  for (const d of temps) { try { rmSync(d, { recursive: true, force: true }); } catch { /* ignore */ } }
}

async function fail(msg) {
  console.log(`FAIL ${msg}`);
  if (browser) await browser.close().catch(() => {});
  cleanup();
  process.exit(1);
}

function pass(msg) {
  console.log(`ok   ${msg}`);
}

function usage(msg) {
  console.error(`e2e.mjs: ${msg}\nusage: node test/e2e.mjs REPORT_DIR [--results PATH] [--screenshot-2d FILE] [--screenshot-3d FILE] [--chromium PATH]`);
  process.exit(2);
}

function parseArgs(argv) {
  const o = { dir: null, results: null, shot2d: null, shot3d: null, chromium: process.env.CHROMIUM || '/usr/bin/chromium' };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const val = () => { if (i + 1 >= argv.length) usage(`${a} needs a value`); return argv[++i]; };
    if (a === '--results') o.results = val();
    else if (a === '--screenshot-2d') o.shot2d = resolve(val());
    else if (a === '--screenshot-3d') o.shot3d = resolve(val());
    else if (a === '--chromium') o.chromium = val();
    else if (a.startsWith('--')) usage(`unknown option ${a}`);
    else if (!o.dir) o.dir = resolve(a);
    else usage(`unexpected argument ${a}`);
  }
  if (!o.dir) usage('no REPORT_DIR');
  o.results = resolve(o.results || join(o.dir, 'results.json'));
  return o;
}

const LAUNCH_ARGS = [
  '--no-sandbox',                 // runs as root in containers
  '--disable-dev-shm-usage',
  '--use-angle=swiftshader',      // software WebGL with no GPU and no display
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--hide-scrollbars',
  '--mute-audio',
];

// A page that records console errors, page errors and any request that is not to a local file.
async function openPage(url, viewport = { width: 1000, height: 650 }) {
  const page = await browser.newPage();
  await page.setViewport(viewport);
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message.split('\n')[0]}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!/^(file|data|blob|about):/.test(u)) problems.push(`network request: ${u}`);
  });
  await page.goto(url, { waitUntil: 'load', timeout: 30000 });
  const ready = await page.evaluate(async () => {
    if (!window.exploreReport) return { ok: false, error: 'window.exploreReport is not defined' };
    const r = await window.exploreReport.ready;
    return { ok: !!r.ok, error: r.error || null };
  });
  return { page, problems, ready };
}

// Decode a data file of the report in node, with the page's own modules.
async function decodeFile(dir, file) {
  const { kind, payload } = parseDataFile(readFileSync(join(dir, file), 'utf8'), file);
  return { kind, obj: await decodePayload(payload, file) };
}

// The first visible .load-error's text, or null.
async function visibleError(page) {
  return page.evaluate(() => {
    for (const el of document.querySelectorAll('.load-error')) {
      const r = el.getBoundingClientRect();
      if (r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden') return el.textContent.trim();
    }
    return null;
  });
}

// A PNG of one section of the page (the viewer), whole even where it is taller than the viewport.
async function screenshot(page, file, selector) {
  const el = await page.$(selector);
  if (!el) await fail(`screenshot: no ${selector}`);
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.mouse.move(0, 0);                  // no hover tooltip in the picture
  await el.scrollIntoView();
  await new Promise((r) => setTimeout(r, 150));
  await el.screenshot({ path: file, type: 'png' });
  let kb = statSync(file).size / 1024;
  if (kb > 200) {
    // Too detailed: the viewport only (1000 × 650), from the section's top.
    await page.evaluate((sel) => window.scrollTo(0, document.querySelector(sel).getBoundingClientRect().top + window.scrollY), selector);
    await page.screenshot({ path: file, type: 'png' });
    kb = statSync(file).size / 1024;
  }
  if (kb > 200) await fail(`screenshot ${file} is ${kb.toFixed(0)} KB (limit 200 KB)`);
  pass(`screenshot ${file} (${kb.toFixed(0)} KB)`);
}

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const html = join(o.dir, 'report.html');
  if (!existsSync(html)) usage(`${html} does not exist`);
  let results;
  try {
    results = JSON.parse(readFileSync(o.results, 'utf8'));
  } catch (e) {
    return fail(`cannot read ${o.results}: ${e.message}`);
  }
  if (!existsSync(o.chromium)) return fail(`no browser at ${o.chromium} (apt-get install -y chromium, or --chromium PATH)`);
  browser = await puppeteer.launch({ executablePath: o.chromium, headless: true, args: LAUNCH_ARGS, timeout: 60000 });

  // 1. Load with no error.
  const { page, problems, ready } = await openPage(pathToFileURL(html).href);
  if (!ready.ok) return fail(`the page did not start: ${ready.error}`);
  if (problems.length) return fail(`${problems[0]} (on load)`);
  const err0 = await visibleError(page);
  if (err0) return fail(`the page shows an error on load: ${err0}`);
  pass('page loads with no console error, no page error, no network request');

  // 2. Results table.
  const names = Object.keys(results.policies || {});
  const cells = await page.evaluate(() => Array.from(document.querySelectorAll('#results-table tbody tr[data-policy]')).map((tr) => ({
    policy: tr.getAttribute('data-policy'),
    value: tr.querySelector('td.final') ? tr.querySelector('td.final').getAttribute('data-value') : null,
    text: tr.querySelector('td.final') ? tr.querySelector('td.final').textContent : null,
  })));
  if (cells.length !== names.length) return fail(`the table has ${cells.length} policy rows, results.json has ${names.length} policies`);
  for (const name of names) {
    const row = cells.find((c) => c.policy === name);
    if (!row) return fail(`the table has no row data-policy="${name}"`);
    const want = results.policies[name].final.mean;
    if (row.value === null || Number(row.value) !== want) return fail(`policy ${name}: the table's final mean is ${row.value}, results.json says ${want}`);
    if (row.text !== want.toFixed(3) && !(row.text === '0.000' && Math.abs(want) < 5e-4)) return fail(`policy ${name}: displayed "${row.text}", expected ${want.toFixed(3)}`);
  }
  pass(`results table: ${names.length} policies, final means equal to results.json at full precision`);

  // Sorting by the final column puts the best policy first.
  await page.click('#results-table th[data-key="final"]');
  const first = await page.$eval('#results-table tbody tr', (tr) => tr.getAttribute('data-policy'));
  const best = names.reduce((b, n) => (results.policies[n].final.mean > results.policies[b].final.mean ? n : b), names[0]);
  if (results.policies[first].final.mean !== results.policies[best].final.mean) return fail(`sorting by final reward put ${first} first, not ${best}`);
  pass(`table sorts by a header click (best first: ${first})`);

  const curves = await page.evaluate(() => document.querySelectorAll('#curves-body .uplot canvas').length);
  if (!curves) return fail('no curve chart');
  pass('curves chart drawn');

  // The summary as the page has it.
  const summary = await page.evaluate(() => JSON.parse(document.getElementById('explore-data').textContent));
  const episodes = summary.episodes || [];
  const dimsOf = (e) => (summary.worlds.find((w) => w.id === e.world) || {}).dims;
  const ep2 = episodes.find((e) => dimsOf(e) === 2);
  const ep3 = episodes.find((e) => dimsOf(e) === 3);
  if (!episodes.length) pass('no episodes in this report: viewer checks skipped');

  // 3. 2D episode: slider → path segments; a covered cell has the covered colour.
  if (ep2) {
    const opened = await page.evaluate((id) => window.exploreReport.openEpisode(id), ep2.id);
    if (!opened.ok) return fail(`episode ${ep2.id} (${ep2.file}) does not open: ${opened.error}`);
    const { obj: wobj } = await decodeFile(o.dir, summary.worlds.find((w) => w.id === ep2.world).file);
    const world = prepareWorld(wobj, 'world', ep2.world);
    const { obj: eobj } = await decodeFile(o.dir, ep2.file);
    const episode = prepareEpisode(eobj, world, ep2.file, { id: ep2.id });
    const K = episode.K;
    let k = Math.min(3, K);
    // A real input: focus the slider and use the keyboard.
    await page.focus('#step-slider');
    await page.keyboard.press('Home');
    for (let i = 0; i < k; i++) await page.keyboard.press('ArrowRight');
    const got = await page.evaluate(() => ({
      value: Number(document.getElementById('step-slider').value),
      segments: document.querySelectorAll('.panel[data-panel="0"] .path-segment').length,
    }));
    if (got.value !== k) return fail(`the slider is at ${got.value} after ${k} ArrowRight presses`);
    if (got.segments !== k) return fail(`at step ${k} there are ${got.segments} .path-segment elements, expected ${k}`);
    pass(`2D episode ${ep2.id}: slider to step ${k} (keyboard input) shows ${k} path segments`);

    // Also with an input event dispatched on the slider.
    const k2 = K;
    const seg2 = await page.evaluate((kk) => {
      const s = document.getElementById('step-slider');
      s.value = String(kk);
      s.dispatchEvent(new Event('input', { bubbles: true }));
      return document.querySelectorAll('.panel[data-panel="0"] .path-segment').length;
    }, k2);
    if (seg2 !== k2) return fail(`at step ${k2} (input event) there are ${seg2} .path-segment elements, expected ${k2}`);
    pass(`2D episode ${ep2.id}: input event to step ${k2} shows ${k2} path segments`);

    // A covered cell by step k (or by the last step when none is covered yet).
    let state = new EpisodeState(world, episode).at(k);
    if (!state.coveredCount && K > k) { k = K; state = new EpisodeState(world, episode).at(k); }
    if (!state.coveredCount) {
      pass(`2D episode ${ep2.id}: no covered cell at all: colour check skipped`);
    } else {
      await page.evaluate((kk) => window.exploreReport.setStep(kk), k);
      // The first covered cell, and one never measured if there is one.
      const i = state.covered.indexOf(1);
      const x = i % world.width, y = Math.floor(i / world.width);
      const hookPalette = await page.evaluate(() => window.exploreReport.palette.covered);
      if (JSON.stringify(hookPalette) !== JSON.stringify(PALETTE.covered)) return fail(`exploreReport.palette.covered = ${JSON.stringify(hookPalette)}, palette.js says ${JSON.stringify(PALETTE.covered)}`);
      const px = await page.evaluate((cx, cy) => {
        const p = window.exploreReport.cellPixel(cx, cy);
        const c = document.querySelector('.panel[data-panel="0"] canvas.base-canvas');
        const d = c.getContext('2d').getImageData(p.x, p.y, 1, 1).data;
        return { p, rgb: [d[0], d[1], d[2]], size: [c.width, c.height] };
      }, x, y);
      if (px.size[0] !== world.width || px.size[1] !== world.height) return fail(`the base canvas is ${px.size.join('×')} pixels, the world ${world.width}×${world.height} cells`);
      if (JSON.stringify(px.rgb) !== JSON.stringify(PALETTE.covered)) return fail(`cell (${x}, ${y}) is covered at step ${k} but its pixel (${px.p.x}, ${px.p.y}) is rgb(${px.rgb}), not rgb(${PALETTE.covered})`);
      pass(`2D episode ${ep2.id}: covered cell (${x}, ${y}) at step ${k} has the covered colour rgb(${px.rgb})`);
    }

    // Side by side with another policy of the same instance.
    const other = episodes.find((e) => e.instance === ep2.instance && e.id !== ep2.id);
    if (other) {
      const r = await page.evaluate((id) => window.exploreReport.compare(id), other.id);
      if (!r.ok) return fail(`compare with episode ${other.id} (${other.file}) fails: ${r.error}`);
      await page.evaluate((kk) => window.exploreReport.setStep(kk), Math.min(3, K));
      const n = await page.evaluate(() => document.querySelectorAll('.panel').length);
      if (n !== 2) return fail(`compare: ${n} panels shown, expected 2`);
      pass(`compare: episode ${other.id} (${other.policy}) side by side`);
    }
    if (o.shot2d) await screenshot(page, o.shot2d, '#episodes');
    if (other) await page.evaluate(() => window.exploreReport.compare(null));
  }

  // 4. 3D episode: the WebGL canvas is not empty.
  if (ep3) {
    const opened = await page.evaluate((id) => window.exploreReport.openEpisode(id), ep3.id);
    if (!opened.ok) return fail(`episode ${ep3.id} (${ep3.file}) does not open: ${opened.error}`);
    await page.evaluate(() => window.exploreReport.setStep(1e9));
    const stats = await page.evaluate((bg) => {
      const gl = document.querySelector('.panel[data-panel="0"] canvas.gl-canvas');
      if (!gl) return null;
      const c = document.createElement('canvas');
      c.width = gl.width; c.height = gl.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(gl, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let differ = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24) differ++;
      }
      return { differ, total: d.length / 4, w: c.width, h: c.height };
    }, PALETTE.background3d);
    if (!stats) return fail(`3D episode ${ep3.id}: no WebGL canvas`);
    if (stats.differ < stats.total * 0.005) return fail(`3D episode ${ep3.id}: the WebGL canvas is (nearly) empty: ${stats.differ} of ${stats.total} pixels differ from the background`);
    pass(`3D episode ${ep3.id}: WebGL canvas ${stats.w}×${stats.h} drawn (${(100 * stats.differ / stats.total).toFixed(1)}% of the pixels differ from the background)`);
    const other = episodes.find((e) => e.instance === ep3.instance && e.id !== ep3.id);
    if (other) {
      const r = await page.evaluate((id) => window.exploreReport.compare(id), other.id);
      if (!r.ok) return fail(`compare with episode ${other.id} (${other.file}) fails: ${r.error}`);
      pass(`3D compare: episode ${other.id} (${other.policy}) side by side`);
    }
    if (o.shot3d) await screenshot(page, o.shot3d, '#episodes');
    if (other) await page.evaluate(() => window.exploreReport.compare(null));
  }
  if (problems.length) return fail(problems[0]);
  await page.close();

  // 5. Corrupted copies: a visible .load-error naming the file, never a blank page.
  if (episodes.length) {
    const target = episodes[episodes.length - 1];
    const base = target.file.split('/').pop();
    const cases = [
      ['truncated', (t) => t.slice(0, Math.floor(t.length / 2))],
      ['payload byte doctored', (t) => {
        const m = /"([A-Za-z0-9+/=]{16,})"/.exec(t);             // the payload
        const at = m.index + 1 + Math.floor(m[1].length / 2);
        return t.slice(0, at) + (t[at] === 'A' ? 'B' : 'A') + t.slice(at + 1);
      }],
      ['missing', null],
      ['wrong id', (t) => t.replace(/^exploreLoad\("episode", \d+/, `exploreLoad("episode", ${target.id + 1000}`)],
    ];
    for (const [what, change] of cases) {
      const dir = mkdtempSync(join(tmpdir(), 'explore-e2e-'));
      temps.push(dir);
      cpSync(o.dir, dir, { recursive: true });
      const f = join(dir, target.file);
      if (change) writeFileSync(f, change(readFileSync(f, 'utf8')));
      else rmSync(f);
      const r = await openPage(pathToFileURL(join(dir, 'report.html')).href);
      if (!r.ready.ok) return fail(`${what} ${base}: the page did not start: ${r.ready.error}`);
      const res = await r.page.evaluate((id) => window.exploreReport.openEpisode(id), target.id);
      if (res.ok) return fail(`${what} ${base}: the episode opened without an error`);
      const msg = await visibleError(r.page);
      if (!msg) return fail(`${what} ${base}: no visible .load-error`);
      if (!msg.includes(base)) return fail(`${what} ${base}: the error does not name the file: "${msg}"`);
      const rows = await r.page.evaluate(() => document.querySelectorAll('#results-table tbody tr').length);
      if (!rows) return fail(`${what} ${base}: the page is blank around the error (no results table)`);
      const pageErrors = r.problems.filter((p) => p.startsWith('page error'));
      if (pageErrors.length) return fail(`${what} ${base}: ${pageErrors[0]}`);
      pass(`${what} ${base}: visible error "${msg}"`);
      await r.page.close();
    }
  }

  await browser.close();
  browser = null;
  cleanup();
  pass(`all checks passed in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}

main().catch((e) => fail(`unexpected: ${e && e.stack ? e.stack.split('\n').slice(0, 2).join(' ') : e}`));
