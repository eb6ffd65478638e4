// Pure validation of decoded world / episode objects and reconstruction of the state after k steps
// (FORMAT.md). No DOM: usable from node.

import { DataError, decodeDeltas, decodeRLE } from './decode.js';

export const UNMEASURED = 255;   // level of a cell that was never measured (fog of war)
export const MAX_LEVEL = 20;     // belief level = round(20 p)
export const OCCUPIED_LEVEL = 10; // 3D: a measured voxel with level > 10 is drawn as occupied

const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
const isInt = (v) => Number.isInteger(v);

function need(cond, file, message) {
  if (!cond) throw new DataError(file, message);
}

function numberArray(v, len, file, what) {
  need(Array.isArray(v) && (len == null || v.length === len) && v.every(isNum), file,
    `${what} is not an array of ${len == null ? '' : len + ' '}numbers`);
  return v;
}

// A decoded world object → {id, dims, width, height, depth, n, resolution, origin, source, cells}.
export function prepareWorld(obj, file = 'world', expectId = null) {
  need(obj && typeof obj === 'object', file, 'world is not an object');
  need(obj.format === 1, file, `unsupported format ${JSON.stringify(obj.format)}`);
  need(isInt(obj.id), file, 'world has no integer "id"');
  if (expectId != null) need(obj.id === expectId, file, `holds world ${obj.id}, expected world ${expectId}`);
  need(obj.dims === 2 || obj.dims === 3, file, `bad dims ${JSON.stringify(obj.dims)} (2 or 3)`);
  for (const k of ['width', 'height', 'depth']) need(isInt(obj[k]) && obj[k] >= 1, file, `bad ${k} ${JSON.stringify(obj[k])}`);
  if (obj.dims === 2) need(obj.depth === 1, file, `a 2D world has depth 1, not ${obj.depth}`);
  need(isNum(obj.resolution) && obj.resolution > 0, file, `bad resolution ${JSON.stringify(obj.resolution)}`);
  const origin = obj.origin == null ? [0, 0, 0] : numberArray(obj.origin, 3, file, 'origin');
  const n = obj.width * obj.height * obj.depth;
  need(n <= 1 << 28, file, `world too large (${n} cells)`);
  const cells = decodeRLE(obj.cells, n, file, 'cells');
  let occupied = 0;
  for (let i = 0; i < n; i++) if (cells[i] === 1) occupied++;
  return {
    id: obj.id, dims: obj.dims, width: obj.width, height: obj.height, depth: obj.depth, n,
    resolution: obj.resolution, origin, source: typeof obj.source === 'string' ? obj.source : '',
    cells, occupied,
  };
}

// A decoded episode object (and its prepared world) → the episode with every delta list decoded and
// checked. `expect` = {id, world, instance, policy} from the summary (any may be null).
export function prepareEpisode(obj, world, file = 'episode', expect = {}) {
  need(obj && typeof obj === 'object', file, 'episode is not an object');
  need(obj.format === 1, file, `unsupported format ${JSON.stringify(obj.format)}`);
  need(isInt(obj.id), file, 'episode has no integer "id"');
  if (expect.id != null) need(obj.id === expect.id, file, `holds episode ${obj.id}, expected episode ${expect.id}`);
  need(isInt(obj.world), file, 'episode has no integer "world"');
  if (expect.world != null) need(obj.world === expect.world, file, `uses world ${obj.world}, the summary says world ${expect.world}`);
  need(obj.world === world.id, file, `uses world ${obj.world}, given world ${world.id}`);
  need(obj.dims === world.dims, file, `has dims ${obj.dims}, its world has dims ${world.dims}`);
  const dims = obj.dims;
  const n = world.n;

  // nodes
  need(Array.isArray(obj.nodes) && obj.nodes.length > 0, file, 'episode has no nodes');
  const poseLen = dims === 2 ? 3 : 6;
  obj.nodes.forEach((p, i) => numberArray(p, poseLen, file, `nodes[${i}]`));
  const nNodes = obj.nodes.length;

  // path, routes, frusta
  need(Array.isArray(obj.path) && obj.path.length >= 1, file, 'episode has no path');
  obj.path.forEach((v, i) => need(isInt(v) && v >= 0 && v < nNodes, file, `path[${i}] = ${JSON.stringify(v)} is not a node index`));
  const K = obj.path.length - 1;
  need(Array.isArray(obj.routes) && obj.routes.length === K, file, `routes has ${obj.routes?.length} entries, the path has ${K} actions`);
  obj.routes.forEach((r, j) => {
    need(Array.isArray(r) && r.length >= 2, file, `routes[${j}] has fewer than 2 points`);
    r.forEach((pt, q) => numberArray(pt, dims, file, `routes[${j}][${q}]`));
  });
  if (dims === 3) {
    need(Array.isArray(obj.frusta) && obj.frusta.length === K + 1, file, `frusta has ${obj.frusta?.length} entries, the path has ${K + 1}`);
    obj.frusta.forEach((f, j) => {
      need(Array.isArray(f) && f.length === 5, file, `frusta[${j}] is not 5 points`);
      f.forEach((pt, q) => numberArray(pt, 3, file, `frusta[${j}][${q}]`));
    });
  }

  const metricNames = Array.isArray(obj.metric_names) ? obj.metric_names.map(String) : [];
  const featureNames = Array.isArray(obj.feature_names) ? obj.feature_names.map(String) : [];
  const sensor = obj.sensor && typeof obj.sensor === 'object' ? obj.sensor : {};

  // states
  need(Array.isArray(obj.states) && obj.states.length === K + 1, file, `states has ${obj.states?.length} entries, expected ${K + 1} (path length)`);
  const states = obj.states.map((s, k) => {
    need(s && typeof s === 'object', file, `states[${k}] is not an object`);
    for (const f of ['reward', 'cumulative', 'cost']) need(isNum(s[f]), file, `states[${k}].${f} is not a number`);
    need(Array.isArray(s.belief) && s.belief.length === 2, file, `states[${k}].belief is not [cells, levels]`);
    const cells = decodeDeltas(s.belief[0], n, file, `states[${k}].belief cells`);
    const lv = s.belief[1];
    need(Array.isArray(lv) && lv.length === cells.length, file, `states[${k}].belief has ${cells.length} cells and ${lv?.length} levels`);
    const levels = new Uint8Array(lv.length);
    for (let j = 0; j < lv.length; j++) {
      const v = lv[j];
      need(isInt(v) && v >= 0 && v <= MAX_LEVEL, file, `states[${k}].belief level ${JSON.stringify(v)} is not in 0..20`);
      levels[j] = v;
    }
    const covered = decodeDeltas(s.covered ?? [], n, file, `states[${k}].covered`);
    return { reward: s.reward, cumulative: s.cumulative, cost: s.cost, cells, levels, covered };
  });

  // decisions
  need(Array.isArray(obj.decisions) && obj.decisions.length === K, file, `decisions has ${obj.decisions?.length} entries, the path has ${K} actions`);
  const nm = metricNames.length, nf = featureNames.length;
  const decisions = obj.decisions.map((d, k) => {
    need(d && typeof d === 'object', file, `decisions[${k}] is not an object`);
    const feasible = decodeDeltas(d.feasible, nNodes, file, `decisions[${k}].feasible`);
    let scores = null;
    if (d.scores != null) {
      scores = numberArray(d.scores, feasible.length, file, `decisions[${k}].scores`);
    }
    need(d.chosen === obj.path[k + 1], file, `decisions[${k}].chosen = ${d.chosen}, path[${k + 1}] = ${obj.path[k + 1]}`);
    need(feasible.includes(d.chosen), file, `decisions[${k}].chosen = ${d.chosen} is not feasible`);
    const table = (t, width, what) => {
      if (t == null) return { nodes: new Int32Array(0), values: [] };
      const nodes = decodeDeltas(t.nodes, nNodes, file, `decisions[${k}].${what} nodes`);
      const values = numberArray(t.values, nodes.length * width, file, `decisions[${k}].${what} values`);
      return { nodes, values };
    };
    return { feasible, scores, chosen: d.chosen, metrics: table(d.metrics, nm, 'metrics'), features: table(d.features, nf, 'features') };
  });

  return {
    id: obj.id, instance: obj.instance, world: obj.world, nodeSet: obj.node_set, policy: String(obj.policy ?? ''),
    seed: obj.seed, dims, budget: obj.budget ?? null, horizon: obj.horizon ?? null, sensor,
    nodes: obj.nodes, path: obj.path, routes: obj.routes, frusta: obj.frusta ?? null,
    metricNames, featureNames, scoreName: obj.score_name ?? null, states, decisions, K,
  };
}

// The state after k actions: per-cell belief levels (255 = never measured) and covered flags.
// Stepping forward applies the next deltas; stepping back recomputes from the prior.
export class EpisodeState {
  constructor(world, episode) {
    this.world = world;
    this.episode = episode;
    this.levels = new Uint8Array(world.n).fill(UNMEASURED);
    this.covered = new Uint8Array(world.n);
    this.step = -1;
    this.coveredCount = 0;
  }

  reset() {
    this.levels.fill(UNMEASURED);
    this.covered.fill(0);
    this.step = -1;
    this.coveredCount = 0;
  }

  // Advance or rewind to step k (clamped to 0..K). Returns this.
  at(k) {
    const K = this.episode.K;
    k = Math.max(0, Math.min(K, Math.floor(k)));
    if (k < this.step) this.reset();
    const { levels, covered } = this;
    while (this.step < k) {
      const s = this.episode.states[++this.step];
      const c = s.cells, l = s.levels;
      for (let j = 0; j < c.length; j++) levels[c[j]] = l[j];
      const cov = s.covered;
      for (let j = 0; j < cov.length; j++) {
        if (!covered[cov[j]]) { covered[cov[j]] = 1; this.coveredCount++; }
      }
    }
    return this;
  }
}

// The six metrics known at decision k for every node that has them: Map node → array of values.
// decisions[j].metrics lists only the nodes whose values changed since decisions[j-1]; the others keep
// their last values.
export function metricsAt(episode, k) {
  const m = new Map();
  const nm = episode.metricNames.length;
  for (let j = 0; j <= k && j < episode.decisions.length; j++) {
    const { nodes, values } = episode.decisions[j].metrics;
    for (let i = 0; i < nodes.length; i++) m.set(nodes[i], values.slice(i * nm, (i + 1) * nm));
  }
  return m;
}

// The features recorded at decision k: Map node → array of values.
export function featuresAt(episode, k) {
  const m = new Map();
  const d = episode.decisions[k];
  if (!d) return m;
  const nf = episode.featureNames.length;
  const { nodes, values } = d.features;
  for (let i = 0; i < nodes.length; i++) m.set(nodes[i], values.slice(i * nf, (i + 1) * nf));
  return m;
}

// Cell index of (x, y, z).
export const cellIndex = (world, x, y, z = 0) => x + world.width * (y + world.height * z);
