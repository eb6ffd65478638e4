import test from 'node:test';
import assert from 'node:assert/strict';
import { defaultReference, policyAbout, policyKind, posteriorNote } from '../src/table.js';

test('a learned policy is named by the algorithm its model file records', () => {
  const about = { kind: 'learned', algorithm: 'ExpLOre-API', label_source: 'learner', label: 'advantage',
    actions_per_state: 8, regressor: 'xgboost_boosted', objective: 'pairwise' };
  assert.equal(policyKind('explore:models/real2d.bin', about), 'ExpLOre-API');
  assert.equal(policyAbout(about),
    'ExpLOre-API: labels from learner roll-outs, advantage, 8 actions per state, xgboost_boosted (pairwise)');
  // A results.json from before model format 5, or without `about`: the name decides, as before.
  assert.equal(policyKind('explore:old.bin', { kind: 'learned', algorithm: 'unrecorded' }), 'learned');
  assert.equal(policyKind('explore:old.bin'), 'learned');
  assert.equal(policyAbout(undefined), '');
});

test('heuristics show their λ, clairvoyant policies their planner', () => {
  assert.equal(policyAbout({ kind: 'heuristic', lambda: 0.03 }), 'heuristic, λ = 0.03');
  assert.equal(policyAbout({ kind: 'clairvoyant', planner: { exponents: [1, 0], local_search: 'best' } }),
    'clairvoyant, planner exponents [1,0], local search best');
  assert.equal(policyAbout({ kind: 'yardstick', posterior: 'composite', pool_size: 16,
    planner: { exponents: [1, 0], local_search: 'best' } }),
    'yardstick, posterior composite, K = 16, planner exponents [1,0], local search best');
  assert.equal(policyAbout({ kind: 'baseline', what: 'a feasible node uniformly at random' }),
    'baseline: a feasible node uniformly at random');
  assert.equal(policyKind('average_entropy', { kind: 'heuristic', lambda: 0.1 }), 'heuristic');
});

test('the hallucinating oracle\'s posterior measure is summarised from results.json', () => {
  assert.equal(posteriorNote(undefined), '');
  assert.equal(posteriorNote({ log_loss: [0.2, 0.25, 0.3] }),
    '; posterior log loss on the unobserved cells 0.200 at the first decision, 0.300 at the last (nats per cell)');
});

test('kinds and the default reference come from results.json, not from typed names', () => {
  assert.equal(policyKind('some_new_heuristic', { kind: 'heuristic', lambda: 0.3 }), 'heuristic');
  assert.equal(policyKind('hallucinating_oracle', { kind: 'yardstick' }), 'oracle (belief)');
  assert.equal(policyKind('frontier_cost', { kind: 'baseline' }), 'baseline');
  assert.equal(policyKind('average_entropy'), '', 'no about: no kind to show');
  const results = { policies: {
    random: { about: { kind: 'baseline' }, final: { mean: 0.9 } },
    some_new_heuristic: { about: { kind: 'heuristic' }, final: { mean: 0.4 } },
    average_entropy: { about: { kind: 'heuristic' }, final: { mean: 0.3 } },
  } };
  assert.equal(defaultReference(results, ['random', 'average_entropy', 'some_new_heuristic']), 'some_new_heuristic');
  assert.equal(defaultReference({ policies: { a: { final: { mean: 1 } } } }, ['a']), 'a');
});
