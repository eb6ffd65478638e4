// Writes a synthetic but valid report folder (FORMAT.md) for developing and testing the page without
// the C++ side:
//
//   node test/fixture.mjs DIR [--3d] [--template FILE]
//
// DIR/report.html (the built template filled with a summary), DIR/report/worlds/*.js,
// DIR/report/episodes/*.js and DIR/results.json. 2D: a 60×40 world with blocks, two instances, three
// policies on instance 0. --3d: a 20×20×10 voxel world with two policies on one instance.

import { mkdirSync, readFileSync, writeFileSync, statSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encodeDeltas, encodeRLE, dataFileText, sig, fillTemplate } from './encode.mjs';

const here = dirname(fileURLToPath(import.meta.url));

// ---------------------------------------------------------------------------------------------------
// Deterministic random numbers.
function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const HEURISTICS = ['average_entropy', 'occlusion_aware', 'unobserved_voxel', 'rear_side_voxel', 'rear_side_entropy', 'proximity_count'];
const METRICS = HEURISTICS;
const FEATURES = ['ig_average_entropy', 'ig_occlusion_aware', 'ig_unobserved_voxel', 'ig_rear_side_voxel', 'ig_rear_side_entropy', 'ig_proximity_count', 'travel_cost', 'remaining_budget'];
const LEARNED = 'explore:model.bin';

// ---------------------------------------------------------------------------------------------------
// Worlds.

function world2d() {
  const W = 60, H = 40, r = rng(7);
  const cells = new Uint8Array(W * H);
  // Outside the map: a notch in the lower-right corner.
  for (let y = 0; y < 6; y++) for (let x = W - 10; x < W; x++) cells[x + W * y] = 2;
  // Blocks.
  for (let b = 0; b < 20; b++) {
    const w = 2 + Math.floor(r() * 5), hh = 2 + Math.floor(r() * 5);
    const x0 = 2 + Math.floor(r() * (W - w - 4)), y0 = 2 + Math.floor(r() * (H - hh - 4));
    for (let y = y0; y < y0 + hh; y++) for (let x = x0; x < x0 + w; x++) if (cells[x + W * y] === 0) cells[x + W * y] = 1;
  }
  return { id: 0, dims: 2, width: W, height: H, depth: 1, resolution: 1.0, origin: [0, 0, 0], source: 'fixture blocks seed 7', cells };
}

function world3d() {
  const W = 20, H = 20, D = 10, r = rng(11);
  const cells = new Uint8Array(W * H * D);
  const at = (x, y, z) => x + W * (y + H * z);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) cells[at(x, y, 0)] = 2;   // below the floor
  // A desk: top plate and legs, plus a few boxes on it and on the floor.
  for (let y = 6; y < 14; y++) for (let x = 4; x < 16; x++) cells[at(x, y, 4)] = 1;
  for (const [x, y] of [[4, 6], [15, 6], [4, 13], [15, 13]]) for (let z = 1; z < 4; z++) cells[at(x, y, z)] = 1;
  for (let b = 0; b < 5; b++) {
    const w = 2 + Math.floor(r() * 3), d = 2 + Math.floor(r() * 3), hh = 1 + Math.floor(r() * 3);
    const onDesk = b < 3;
    const x0 = onDesk ? 5 + Math.floor(r() * (10 - w)) : 1 + Math.floor(r() * (W - w - 2));
    const y0 = onDesk ? 7 + Math.floor(r() * (6 - d)) : (r() < 0.5 ? 1 : H - d - 1);
    const z0 = onDesk ? 5 : 1;
    for (let z = z0; z < Math.min(D, z0 + hh); z++) for (let y = y0; y < y0 + d; y++) for (let x = x0; x < x0 + w; x++) cells[at(x, y, z)] = 1;
  }
  return { id: 0, dims: 3, width: W, height: H, depth: D, resolution: 0.25, origin: [-2.5, -2.5, -0.25], source: 'fixture office desk seed 11', cells };
}

function worldObject(w) {
  return { format: 1, id: w.id, dims: w.dims, width: w.width, height: w.height, depth: w.depth, resolution: w.resolution, origin: w.origin, source: w.source, cells: encodeRLE(Array.from(w.cells)) };
}

// ---------------------------------------------------------------------------------------------------
// Sensing: cast rays through the grid, update a log-odds belief, record hits.

const logit = (p) => Math.log(p / (1 - p));
const HIT = logit(0.7), MISS = logit(0.4), LMIN = logit(0.12), LMAX = logit(0.97);

function cellOf(w, p) {
  const f = [0, 1, 2].map((a) => Math.floor((p[a] - w.origin[a]) / w.resolution));
  if (f[0] < 0 || f[1] < 0 || f[0] >= w.width || f[1] >= w.height) return -1;
  if (w.dims === 2) return f[0] + w.width * f[1];
  if (f[2] < 0 || f[2] >= w.depth) return -1;
  return f[0] + w.width * (f[1] + w.height * f[2]);
}

// March one ray; returns the cells passed (free) and the cell hit (or -1).
function march(w, from, dir, range) {
  const step = w.resolution / 4;
  const passed = [];
  let last = -1;
  for (let t = 0; t <= range; t += step) {
    const p = [from[0] + dir[0] * t, from[1] + dir[1] * t, (from[2] ?? 0) + (dir[2] ?? 0) * t];
    const c = cellOf(w, p);
    if (c < 0) break;
    if (c === last) continue;
    last = c;
    const s = w.cells[c];
    if (s === 1) return { passed, hit: c };
    if (s === 2) return { passed, hit: -1 };
    passed.push(c);
  }
  return { passed, hit: -1 };
}

function rays2d(sensor, pose) {
  const fov = (sensor.fov_deg * Math.PI) / 180, out = [];
  for (let i = 0; i < sensor.rays; i++) {
    const a = pose[2] - fov / 2 + (fov * (i + 0.5)) / sensor.rays;
    out.push([Math.cos(a), Math.sin(a), 0]);
  }
  return out;
}

// 3D camera frame: heading about z (from +x), pitch up from the horizontal, roll ignored.
function cameraBasis(pose) {
  const [, , , hd, pt] = pose;
  const f = [Math.cos(pt) * Math.cos(hd), Math.cos(pt) * Math.sin(hd), Math.sin(pt)];
  const right = [Math.sin(hd), -Math.cos(hd), 0];
  const up = [right[1] * f[2] - right[2] * f[1], right[2] * f[0] - right[0] * f[2], right[0] * f[1] - right[1] * f[0]];
  return { f, right, up };
}

function rays3d(sensor, pose, nx = 14, ny = 10) {
  const { f, right, up } = cameraBasis(pose);
  const th = Math.tan((sensor.hfov_deg * Math.PI) / 360), tv = Math.tan((sensor.vfov_deg * Math.PI) / 360);
  const out = [];
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
    const a = ((i + 0.5) / nx * 2 - 1) * th, b = ((j + 0.5) / ny * 2 - 1) * tv;
    const d = [0, 1, 2].map((q) => f[q] + a * right[q] + b * up[q]);
    const n = Math.hypot(...d);
    out.push(d.map((v) => v / n));
  }
  return out;
}

function frustum(sensor, pose) {
  const { f, right, up } = cameraBasis(pose);
  const th = Math.tan((sensor.hfov_deg * Math.PI) / 360), tv = Math.tan((sensor.vfov_deg * Math.PI) / 360);
  const R = sensor.max_range;
  const corner = (a, b) => [0, 1, 2].map((q) => sig(pose[q] + R * (f[q] + a * th * right[q] + b * tv * up[q])));
  return [pose.slice(0, 3).map((v) => sig(v)), corner(-1, 1), corner(1, 1), corner(1, -1), corner(-1, -1)];
}

function scan(w, sensor, pose, logodds, seen, noise) {
  const range = w.dims === 2 ? sensor.range : sensor.max_range;
  const dirs = w.dims === 2 ? rays2d(sensor, pose) : rays3d(sensor, pose);
  const touched = new Set(), hits = [];
  for (const d of dirs) {
    const { passed, hit } = march(w, pose, d, range);
    for (const c of passed) { logodds[c] = Math.max(LMIN, (Number.isNaN(logodds[c]) ? 0 : logodds[c]) + MISS); touched.add(c); }
    // Now and then a spurious return: a free cell that looks occupied (not an object, never covered).
    if (passed.length > 3 && noise() < 0.04) {
      const c = passed[passed.length - 1];
      logodds[c] = Math.min(LMAX, logodds[c] + 3 * HIT);
    }
    if (hit >= 0) {
      logodds[hit] = Math.min(LMAX, (Number.isNaN(logodds[hit]) ? 0 : logodds[hit]) + HIT);
      touched.add(hit);
      if (!seen[hit]) { seen[hit] = 1; hits.push(hit); }
    }
  }
  return { touched, hits };
}

// Unknown cells a scan from `pose` would pass (the information-gain stand-in), on the current belief.
function gain(w, sensor, pose, logodds) {
  const range = w.dims === 2 ? sensor.range : sensor.max_range;
  const dirs = w.dims === 2 ? rays2d(sensor, pose).filter((_, i) => i % 4 === 0) : rays3d(sensor, pose, 5, 4);
  let unknown = 0, uncertain = 0, rear = 0, near = 0;
  for (const d of dirs) {
    const { passed, hit } = march(w, pose, d, range);
    let seenOcc = false;
    for (const c of [...passed, ...(hit >= 0 ? [hit] : [])]) {
      const l = logodds[c];
      if (Number.isNaN(l)) { unknown++; if (seenOcc) rear++; }
      else { const p = 1 / (1 + Math.exp(-l)); uncertain += 1 - Math.abs(2 * p - 1); if (p > 0.6) seenOcc = true; }
    }
    near += passed.length < 4 ? 1 : 0;
  }
  return [unknown * 0.5 + uncertain, unknown, unknown * 0.9, rear, rear * 0.7 + uncertain * 0.1, near];
}

// ---------------------------------------------------------------------------------------------------
// Episodes.

function nodeSet(w, count, seed) {
  const r = rng(seed), nodes = [];
  const ext = [w.width, w.height, w.depth].map((n) => n * w.resolution);
  const centre = [0, 1, 2].map((a) => w.origin[a] + ext[a] / 2);
  while (nodes.length < count) {
    if (w.dims === 2) {
      const p = [w.origin[0] + r() * ext[0], w.origin[1] + r() * ext[1]];
      const c = cellOf(w, [p[0], p[1], 0]);
      if (c < 0 || w.cells[c] !== 0) continue;
      nodes.push([sig(p[0]), sig(p[1]), sig(r() * 2 * Math.PI - Math.PI)]);
    } else {
      // A ring around the desk, looking at it from above.
      const a = r() * 2 * Math.PI, rad = 1.6 + r() * 0.7, z = 0.9 + r() * 0.9;
      const p = [centre[0] + rad * Math.cos(a), centre[1] + rad * Math.sin(a), z];
      const c = cellOf(w, p);
      if (c < 0 || w.cells[c] !== 0) continue;
      const hd = Math.atan2(centre[1] - p[1], centre[0] - p[0]) + (r() - 0.5) * 0.4;
      const pitch = -Math.atan2(z - 0.9, rad) - 0.15;
      nodes.push([sig(p[0]), sig(p[1]), sig(p[2]), sig(hd), sig(pitch), 0]);
    }
  }
  return nodes;
}

function coverable(w) {
  // Object cells with a free neighbour (what a sensor can see at all).
  let n = 0;
  const { width: W, height: H, depth: D } = w;
  for (let z = 0; z < D; z++) for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
    const i = x + W * (y + H * z);
    if (w.cells[i] !== 1) continue;
    const nb = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]].filter((d) => w.dims === 3 || d[2] === 0);
    if (nb.some(([dx, dy, dz]) => {
      const a = x + dx, b = y + dy, c = z + dz;
      return a >= 0 && b >= 0 && c >= 0 && a < W && b < H && c < D && w.cells[a + W * (b + H * c)] === 0;
    })) n++;
  }
  return n;
}

function simulate(w, { id, instance, nodeSetId, nodes, policy, start, horizon, budget, sensor, seed }) {
  const r = rng(seed);
  const logodds = new Float64Array(w.cells.length).fill(NaN);
  const level = new Int16Array(w.cells.length).fill(-1);
  const seen = new Uint8Array(w.cells.length);
  const total = coverable(w);
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], w.dims === 3 ? a[2] - b[2] : 0);
  const states = [], decisions = [], path = [start], routes = [], frusta = [];
  let cost = 0, cumulative = 0;
  const lastMetrics = new Map();

  const record = (touched, hits) => {
    const changed = [...touched].filter((c) => {
      const l = Math.round(20 / (1 + Math.exp(-logodds[c])));
      if (l === level[c]) return false;
      level[c] = l;
      return true;
    }).sort((a, b) => a - b);
    // The start scan (state 0) has reward 0 and cumulative 0: the curves start at 0 (FORMAT.md).
    const reward = states.length ? hits.length / total : 0;
    cumulative += reward;
    states.push({
      reward: sig(reward), cumulative: sig(cumulative), cost: sig(cost),
      belief: [encodeDeltas(changed), changed.map((c) => level[c])],
      covered: encodeDeltas(hits.sort((a, b) => a - b)),
    });
  };

  // Start scan.
  {
    const { touched, hits } = scan(w, sensor, nodes[start], logodds, seen, r);
    record(touched, hits);
  }
  if (w.dims === 3) frusta.push(frustum(sensor, nodes[start]));

  for (let k = 0; k < horizon; k++) {
    const here = nodes[path[path.length - 1]];
    const feasible = [];
    for (let n = 0; n < nodes.length; n++) {
      if (path.includes(n)) continue;
      if (budget != null && cost + dist(here, nodes[n]) > budget) continue;
      feasible.push(n);
    }
    if (!feasible.length) break;
    const metrics = feasible.map((n) => gain(w, sensor, nodes[n], logodds).map((v) => sig(v, 4)));
    let scores = null, chosenIdx;
    if (policy === 'random') {
      chosenIdx = Math.floor(r() * feasible.length);
    } else {
      const raw = feasible.map((n, i) => (policy === LEARNED
        ? 0.3 * metrics[i][0] + 2 * metrics[i][3] + metrics[i][5] - 0.4 * dist(here, nodes[n]) / w.resolution + r() * 2
        : metrics[i][0]));
      chosenIdx = raw.reduce((b, v, i) => (v > raw[b] ? i : b), 0);
      scores = raw.map((v) => sig(v, 4));
    }
    const chosen = feasible[chosenIdx];
    // Metrics: only the nodes whose values changed since the last decision.
    const mNodes = [], mValues = [];
    feasible.forEach((n, i) => {
      const prev = lastMetrics.get(n);
      if (!prev || prev.some((v, q) => v !== metrics[i][q])) {
        mNodes.push(n); mValues.push(...metrics[i]);
        lastMetrics.set(n, metrics[i]);
      }
    });
    // Features: the 16 best-scored (or nearest) and the chosen one.
    const rank = feasible.map((n, i) => i);
    if (scores) rank.sort((a, b) => scores[b] - scores[a]);
    else rank.sort((a, b) => dist(here, nodes[feasible[a]]) - dist(here, nodes[feasible[b]]));
    const fset = new Set(rank.slice(0, 16));
    fset.add(chosenIdx);
    const fIdx = [...fset].sort((a, b) => feasible[a] - feasible[b]);
    const fValues = [];
    for (const i of fIdx) {
      const n = feasible[i];
      fValues.push(...metrics[i].map((v) => sig(v / 10, 4)), sig(dist(here, nodes[n]), 4), sig(budget == null ? 0 : budget - cost, 4));
    }
    decisions.push({
      feasible: encodeDeltas(feasible), scores, chosen,
      metrics: { nodes: encodeDeltas(mNodes), values: mValues },
      features: { nodes: encodeDeltas(fIdx.map((i) => feasible[i])), values: fValues },
    });
    // Drive (straight line) and scan.
    const to = nodes[chosen];
    routes.push(w.dims === 2 ? [[here[0], here[1]], [to[0], to[1]]] : [here.slice(0, 3), to.slice(0, 3)]);
    cost += dist(here, to);
    path.push(chosen);
    const { touched, hits } = scan(w, sensor, to, logodds, seen, r);
    record(touched, hits);
    if (w.dims === 3) frusta.push(frustum(sensor, to));
  }

  const ep = {
    format: 1, id, instance, world: w.id, node_set: nodeSetId, policy, seed: String(1234567890123 + seed),
    dims: w.dims, budget, horizon, sensor, nodes, path, routes,
    metric_names: METRICS, feature_names: FEATURES, score_name: policy === 'random' ? null : policy === LEARNED ? 'predicted_reward' : 'utility',
    states, decisions,
  };
  if (w.dims === 3) ep.frusta = frusta;
  return ep;
}

// ---------------------------------------------------------------------------------------------------
// results.json look-alike.

// What explore writes as each policy's `about` (its kind from the registry); the page reads kinds from here.
function aboutFor(name) {
  if (HEURISTICS.includes(name)) return { kind: 'heuristic', lambda: 0.1, metric: name };
  if (name === 'random') return { kind: 'baseline', what: 'a feasible node uniformly at random' };
  if (name === 'hallucinating_oracle') return { kind: 'yardstick', posterior: 'composite', pool_size: 64 };
  if (name === LEARNED) return { kind: 'learned', algorithm: 'ExpLOre' };
  return { kind: 'clairvoyant' };
}

function results(policies, T, instances, dims) {
  const r = rng(99);
  const base = {
    average_entropy: 0.52, occlusion_aware: 0.55, unobserved_voxel: 0.49, rear_side_voxel: 0.58, rear_side_entropy: 0.56,
    proximity_count: 0.44, random: 0.35, greedy: 0.63, hallucinating_oracle: 0.66, oracle: 0.74, [LEARNED]: 0.61,
  };
  const P = {};
  for (const name of policies) {
    const fin = base[name] ?? 0.5;
    const per = Array.from({ length: T }, (_, i) => fin * (1 - Math.pow(1 - (i + 1) / T, 1.6)));
    const half = 0.02 + r() * 0.03;
    const perInst = Array.from({ length: instances }, () => fin + (r() - 0.5) * 0.1);
    P[name] = {
      about: aboutFor(name),
      final: { mean: per[T - 1] + 1e-9 * r(), ci95: [per[T - 1] - half, per[T - 1] + half], n: instances },
      final_per_instance: perInst,
      mean_path_length: (dims === 2 ? 180 : 9) * (0.7 + r() * 0.6),
      per_step: per,
      per_step_ci95: per.map((v, i) => [v - half * (i + 1) / T, v + half * (i + 1) / T]),
      paired: {},
    };
  }
  for (const a of policies) for (const b of policies) {
    if (a === b) continue;
    const d = P[a].final.mean - P[b].final.mean, hw = 0.015 + 0.02 * r();
    P[a].paired[b] = { mean: d, ci95: [d - hw, d + hw], unit: 'world', units: 2 };
  }
  const best = HEURISTICS.filter((h) => P[h]).reduce((b, h) => (!b || P[h].final.mean > P[b].final.mean ? h : b), null);
  const gap = (o) => {
    const share = (P[LEARNED].final.mean - P[best].final.mean) / (P[o].final.mean - P[best].final.mean);
    return { share, ci95: [share - 0.2, share + 0.25], defined: true, unit: 'world', units: 2 };
  };
  return {
    version: '0.1.0',
    split: 'dev',
    instances,
    threads: 2,
    wall_seconds: 3.217,
    coverable_fraction: { mean: 0.95, ci95: [0.94, 0.96] },
    policies: Object.fromEntries(Object.keys(P).sort().map((k) => [k, P[k]])),
    gap_shares: P[LEARNED] ? { [LEARNED]: { best_heuristic: best, vs_oracle: gap('oracle'), vs_hallucinating_oracle: gap('hallucinating_oracle') } } : {},
    config: { policies, budget: dims === 2 ? 400 : 30, horizon: T, seed: 1, split: 'dev', nodes: dims === 2 ? 60 : 40, world: { generator: dims === 2 ? 'fixture_blocks' : 'fixture_desk' } },
  };
}

// ---------------------------------------------------------------------------------------------------

function main() {
  const argv = process.argv.slice(2);
  let dir = null, three = false, template = join(here, '..', 'dist', 'report.template.html');
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--3d') three = true;
    else if (argv[i] === '--template') template = argv[++i];
    else if (!dir && !argv[i].startsWith('--')) dir = argv[i];
    else { console.error(`fixture.mjs: unknown argument ${argv[i]}`); process.exit(2); }
  }
  if (!dir) { console.error('usage: node test/fixture.mjs DIR [--3d] [--template FILE]'); process.exit(2); }
  dir = resolve(dir);
  let tpl;
  try { tpl = readFileSync(template, 'utf8'); } catch { console.error(`fixture.mjs: cannot read ${template} (run npm run build first)`); process.exit(2); }

  const w = three ? world3d() : world2d();
  const horizon = three ? 5 : 6;
  const budget = three ? 30 : 400;
  const sensor = three
    ? { kind: 'camera', hfov_deg: 62.4, vfov_deg: 49.1, min_range: 0.5, max_range: 2.5 }
    : { kind: 'laser', fov_deg: 90, range: 18, rays: 64 };
  const sets = three ? [nodeSet(w, 40, 5)] : [nodeSet(w, 60, 3), nodeSet(w, 60, 4)];
  const runs = three
    ? [{ instance: 0, set: 0, policy: 'average_entropy' }, { instance: 0, set: 0, policy: LEARNED }]
    : [{ instance: 0, set: 0, policy: 'average_entropy' }, { instance: 0, set: 0, policy: LEARNED }, { instance: 0, set: 0, policy: 'random' },
       { instance: 1, set: 1, policy: 'average_entropy' }];

  mkdirSync(join(dir, 'report', 'worlds'), { recursive: true });
  mkdirSync(join(dir, 'report', 'episodes'), { recursive: true });
  const worldFile = `report/worlds/${String(w.id).padStart(4, '0')}.js`;
  writeFileSync(join(dir, worldFile), dataFileText('world', w.id, worldObject(w)));
  const episodes = runs.map((run, id) => {
    const nodes = sets[run.set];
    // Start at the node nearest the world's centre.
    const c = [0, 1].map((a) => w.origin[a] + ([w.width, w.height][a] * w.resolution) / 2);
    const start = nodes.reduce((b, p, i) => (Math.hypot(p[0] - c[0], p[1] - c[1]) < Math.hypot(nodes[b][0] - c[0], nodes[b][1] - c[1]) ? i : b), 0);
    const ep = simulate(w, { id, instance: run.instance, nodeSetId: run.set, nodes, policy: run.policy, start, horizon, budget, sensor, seed: 100 + id });
    const file = `report/episodes/${String(id).padStart(6, '0')}.js`;
    writeFileSync(join(dir, file), dataFileText('episode', id, ep));
    return { id, instance: run.instance, world: w.id, node_set: run.set, policy: run.policy, final: ep.states[ep.states.length - 1].cumulative, file, bytes: statSync(join(dir, file)).size };
  });

  const policies = [...HEURISTICS, 'random', 'greedy', 'hallucinating_oracle', 'oracle', LEARNED];
  const res = results(policies, horizon, three ? 1 : 2, w.dims);
  writeFileSync(join(dir, 'results.json'), JSON.stringify(res, null, 2) + '\n');
  const summary = {
    format: 1,
    title: `explore eval: fixture (${three ? '3D' : '2D'}, dev split) <synthetic>`,
    generated_by: 'explore web/test/fixture.mjs',
    results: res,
    worlds: [{ id: w.id, file: worldFile, bytes: statSync(join(dir, worldFile)).size, dims: w.dims }],
    episodes,
  };
  writeFileSync(join(dir, 'report.html'), fillTemplate(tpl, summary));
  console.log(`wrote ${dir}/report.html, ${worldFile} and ${episodes.length} episodes (${three ? '3D' : '2D'}), results.json`);
}

main();
