import test from 'node:test';
import assert from 'node:assert/strict';
import { DataError } from '../src/decode.js';
import { prepareWorld, prepareEpisode, EpisodeState, metricsAt, featuresAt, UNMEASURED } from '../src/episode.js';
import { encodeRLE, encodeDeltas } from './encode.mjs';

const WF = 'report/worlds/0000.js', EF = 'report/episodes/000004.js';
const named = (file, re) => (e) => e instanceof DataError && e.message.startsWith(file + ':') && re.test(e.message);
const clone = (o) => JSON.parse(JSON.stringify(o));

// 4×3 world: row y = 0 free; y = 1: free, object, object, free; y = 2: free, free, outside, outside.
const CELLS = [0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 2, 2];
const WORLD = { format: 1, id: 0, dims: 2, width: 4, height: 3, depth: 1, resolution: 1.0, origin: [0, 0, 0], source: 'hand made', cells: encodeRLE(CELLS) };

const EPISODE = {
  format: 1, id: 4, instance: 0, world: 0, node_set: 0, policy: 'average_entropy', seed: '1', dims: 2,
  budget: 10, horizon: 2, sensor: { kind: 'laser', fov_deg: 90, range: 3, rays: 8 },
  nodes: [[0.5, 0.5, 0], [3.5, 0.5, 3.14159], [0.5, 2.5, -1.5708]],
  path: [0, 1, 2],
  routes: [[[0.5, 0.5], [3.5, 0.5]], [[3.5, 0.5], [2, 1.5], [0.5, 2.5]]],
  metric_names: ['m1', 'm2', 'm3', 'm4', 'm5', 'm6'],
  feature_names: ['f1', 'f2'],
  score_name: 'utility',
  states: [
    { reward: 0, cumulative: 0, cost: 0, belief: [encodeDeltas([0, 1, 5]), [2, 2, 15]], covered: encodeDeltas([5]) },
    { reward: 0.5, cumulative: 0.5, cost: 3, belief: [encodeDeltas([2, 3, 5, 6]), [3, 2, 18, 14]], covered: encodeDeltas([6]) },
    { reward: 0, cumulative: 0.5, cost: 6.6, belief: [encodeDeltas([0, 4, 8]), [1, 4, 5]], covered: [] },
  ],
  decisions: [
    { feasible: encodeDeltas([1, 2]), scores: [0.9, 0.3], chosen: 1,
      metrics: { nodes: encodeDeltas([1, 2]), values: [1, 2, 3, 4, 5, 6, 11, 12, 13, 14, 15, 16] },
      features: { nodes: encodeDeltas([1]), values: [0.1, 0.2] } },
    { feasible: encodeDeltas([2]), scores: null, chosen: 2,
      metrics: { nodes: [], values: [] },
      features: { nodes: encodeDeltas([2]), values: [0.7, 0.8] } },
  ],
};

const levelsOf = (st) => Array.from(st.levels, (v) => (v === UNMEASURED ? '.' : v));

test('world: prepared from its run-length code', () => {
  const w = prepareWorld(clone(WORLD), WF, 0);
  assert.equal(w.n, 12);
  assert.deepEqual(Array.from(w.cells), CELLS);
  assert.equal(w.occupied, 2);
});

test('world: wrong id, bad dims or depth, bad runs → errors naming the file', () => {
  assert.throws(() => prepareWorld(clone(WORLD), WF, 3), named(WF, /holds world 0, expected world 3/));
  assert.throws(() => prepareWorld({ ...clone(WORLD), depth: 2 }, WF, 0), named(WF, /depth 1/));
  assert.throws(() => prepareWorld({ ...clone(WORLD), dims: 4 }, WF, 0), named(WF, /bad dims/));
  assert.throws(() => prepareWorld({ ...clone(WORLD), cells: [0, 11] }, WF, 0), named(WF, /cover 11 cells, the world has 12/));
  assert.throws(() => prepareWorld({ ...clone(WORLD), format: 2 }, WF, 0), named(WF, /unsupported format/));
});

test('state reconstruction on a hand-made episode', () => {
  const w = prepareWorld(clone(WORLD), WF, 0);
  const ep = prepareEpisode(clone(EPISODE), w, EF, { id: 4, world: 0 });
  assert.equal(ep.K, 2);
  const st = new EpisodeState(w, ep);
  st.at(0);
  assert.deepEqual(levelsOf(st), [2, 2, '.', '.', '.', 15, '.', '.', '.', '.', '.', '.']);
  assert.deepEqual(Array.from(st.covered), [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]);
  st.at(1);
  assert.deepEqual(levelsOf(st), [2, 2, 3, 2, '.', 18, 14, '.', '.', '.', '.', '.']);
  assert.deepEqual(Array.from(st.covered), [0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0]);
  assert.equal(st.coveredCount, 2);
  st.at(2);
  assert.deepEqual(levelsOf(st), [1, 2, 3, 2, 4, 18, 14, '.', 5, '.', '.', '.']);
  // Back to step 0 (recomputed from the prior) equals a fresh state at step 0; beyond K clamps to K.
  st.at(0);
  assert.deepEqual(levelsOf(st), levelsOf(new EpisodeState(w, ep).at(0)));
  assert.equal(st.coveredCount, 1);
  assert.equal(st.at(99).step, 2);
  assert.equal(st.at(-5).step, 0);
});

test('metrics carry over between decisions; features are per decision', () => {
  const w = prepareWorld(clone(WORLD), WF, 0);
  const ep = prepareEpisode(clone(EPISODE), w, EF, { id: 4 });
  assert.deepEqual(metricsAt(ep, 0).get(2), [11, 12, 13, 14, 15, 16]);
  assert.deepEqual(metricsAt(ep, 1).get(2), [11, 12, 13, 14, 15, 16]);    // unchanged: kept from decision 0
  assert.deepEqual(featuresAt(ep, 0).get(1), [0.1, 0.2]);
  assert.equal(featuresAt(ep, 0).get(2), undefined);
  assert.deepEqual(featuresAt(ep, 1).get(2), [0.7, 0.8]);
  const e2 = clone(EPISODE);
  e2.decisions[1].metrics = { nodes: encodeDeltas([2]), values: [21, 22, 23, 24, 25, 26] };
  assert.deepEqual(metricsAt(prepareEpisode(e2, w, EF), 1).get(2), [21, 22, 23, 24, 25, 26]);
});

test('episode: bad deltas and inconsistent fields → errors naming the file', () => {
  const w = prepareWorld(clone(WORLD), WF, 0);
  const bad = (f, re) => {
    const e = clone(EPISODE);
    f(e);
    assert.throws(() => prepareEpisode(e, w, EF, { id: 4, world: 0 }), named(EF, re));
  };
  bad((e) => { e.states[1].belief[0] = [2, 1, 2, 7]; }, /states\[1\]\.belief cells runs out of range \(index 12/);
  bad((e) => { e.states[1].belief[0] = [2, 1, 0, 1]; }, /states\[1\]\.belief cells is not ascending/);
  bad((e) => { e.states[0].belief[1] = [2, 2, 21]; }, /level 21 is not in 0\.\.20/);
  bad((e) => { e.states[0].belief[1] = [2, 2]; }, /has 3 cells and 2 levels/);
  bad((e) => { e.states[2].covered = [12]; }, /states\[2\]\.covered runs out of range/);
  bad((e) => { e.states.pop(); }, /states has 2 entries, expected 3/);
  bad((e) => { e.decisions[0].chosen = 2; }, /chosen = 2, path\[1\] = 1/);
  bad((e) => { e.decisions[0].feasible = [2]; e.decisions[0].scores = [0.3]; }, /chosen = 1 is not feasible/);
  bad((e) => { e.decisions[0].feasible = [1, 5]; }, /feasible runs out of range/);
  bad((e) => { e.decisions[0].scores = [1]; }, /scores is not an array of 2 numbers/);
  bad((e) => { e.decisions[0].metrics.values.pop(); }, /metrics values is not an array of 12 numbers/);
  bad((e) => { e.decisions[0].features.values.push(1); }, /features values is not an array of 2 numbers/);
  bad((e) => { e.routes.pop(); }, /routes has 1 entries, the path has 2 actions/);
  bad((e) => { e.path[2] = 9; }, /path\[2\] = 9 is not a node index/);
  bad((e) => { e.id = 5; }, /holds episode 5, expected episode 4/);
  bad((e) => { e.world = 1; }, /uses world 1/);
  bad((e) => { e.dims = 3; }, /has dims 3/);
});
