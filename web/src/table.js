// The results table: one row per policy, sortable by any column, with the paired difference against a
// reference policy chosen in a select box.

import { h } from './dom.js';
import { fmt, fmtSigned, fmtCI } from './format.js';

// What each policy is comes from results.json (`about.kind`, written from the policy registry), so no
// policy name is typed here: a heuristic added to the registry shows as one without a change to the page.
const KIND_LABEL = { yardstick: 'oracle (belief)' };

// What results.json says a policy is (its `about`: kind, a learned model's algorithm and labels, a
// heuristic's λ), in one line for the policy cell's title; empty for results written before it.
export function policyAbout(about) {
  if (!about || typeof about !== 'object') return '';
  if (about.kind === 'heuristic') return `heuristic, λ = ${about.lambda}`;
  if (about.kind === 'learned') {
    if (!about.label_source) return about.algorithm || 'learned';
    const actions = about.actions_per_state === 'all' ? 'every action' : `${about.actions_per_state} actions`;
    return `${about.algorithm}: labels from ${about.label_source} roll-outs, ${about.label}, ${actions} per state, ` +
      `${about.regressor}${about.objective ? ` (${about.objective})` : ''}`;
  }
  const posterior = about.posterior ? `, posterior ${about.posterior}, K = ${about.pool_size}` : '';
  if (about.planner) return `${about.kind}${posterior}, planner exponents [${about.planner.exponents}], local search ${about.planner.local_search}`;
  return about.what ? `${about.kind}: ${about.what}` : about.kind || '';
}

// The hallucinating oracle's posterior measure (results.json `posterior`), first and last decision.
export function posteriorNote(posterior) {
  if (!posterior || !Array.isArray(posterior.log_loss) || posterior.log_loss.length === 0) return '';
  const first = posterior.log_loss[0], last = posterior.log_loss[posterior.log_loss.length - 1];
  return `; posterior log loss on the unobserved cells ${first.toFixed(3)} at the first decision, ` +
    `${last.toFixed(3)} at the last (nats per cell)`;
}

export function policyKind(name, about) {
  if (!about || typeof about !== 'object' || !about.kind) return name.startsWith('explore:') ? 'learned' : '';
  if (about.kind === 'learned' && about.algorithm && about.label_source) return about.algorithm;
  return KIND_LABEL[about.kind] || about.kind;
}

// Policies in config order where the config lists them, then any others in results order.
export function policyOrder(results) {
  const names = Object.keys(results.policies || {});
  const cfg = results.config && Array.isArray(results.config.policies) ? results.config.policies.filter((p) => names.includes(p)) : [];
  return [...cfg, ...names.filter((n) => !cfg.includes(n))];
}

// The heuristic (about.kind, as results.json records it) of highest mean, else the first policy.
export function defaultReference(results, order) {
  const P = results.policies || {};
  let best = null;
  for (const n of order) {
    const m = P[n] && P[n].about && P[n].about.kind === 'heuristic' && P[n].final && P[n].final.mean;
    if (Number.isFinite(m) && (best === null || m > P[best].final.mean)) best = n;
  }
  return best ?? order[0] ?? null;
}

const num = (v) => (Number.isFinite(v) ? v : null);

export function renderTable(container, results) {
  const P = results.policies || {};
  const order = policyOrder(results);
  if (!order.length) {
    container.appendChild(h('p', { class: 'muted', text: 'results.json lists no policies.' }));
    return;
  }
  const gaps = results.gap_shares || {};
  const hasGaps = order.some((n) => gaps[n]);
  let ref = defaultReference(results, order);
  let sortKey = 'order', sortDir = 1;

  const select = h('select', { id: 'reference-select', 'aria-label': 'reference policy' },
    order.map((n) => h('option', { value: n, text: n, selected: n === ref })));
  select.addEventListener('change', () => { ref = select.value; draw(); });
  const controls = h('div', { class: 'table-controls' },
    h('label', { for: 'reference-select', text: 'Paired difference against ' }), select,
    h('span', { class: 'muted hint', text: 'Click a column header to sort.' }));

  const bestFinal = Math.max(...order.map((n) => num(P[n]?.final?.mean) ?? -Infinity));
  const cols = [
    { key: 'order', label: '#', title: 'order in the configuration', cls: 'num narrow' },
    { key: 'policy', label: 'Policy', cls: 'policy' },
    { key: 'final', label: 'Final reward', title: 'mean final reward (fraction of the coverable objects seen)', cls: 'num' },
    { key: 'ci', label: '95% CI', title: '95% confidence interval of the mean final reward, over instances (Student t)', cls: 'num ci', sortable: false },
    { key: 'n', label: 'n', title: 'instances', cls: 'num narrow' },
    { key: 'path', label: 'Path (m)', title: 'mean path length (metres)', cls: 'num' },
    { key: 'diff', label: 'Δ vs reference', title: 'paired difference policy − reference over the same instances, with its 95% CI', cls: 'num' },
  ];
  if (hasGaps) {
    cols.push({ key: 'gapOracle', label: 'Gap share: oracle', title: 'learned policies: share of the gap between the best heuristic and the clairvoyant oracle that is closed, with its 95% CI', cls: 'num' });
    cols.push({ key: 'gapHallu', label: 'halluc. oracle', title: 'learned policies: share of the gap between the best heuristic and the hallucinating oracle that is closed, with its 95% CI', cls: 'num' });
  }

  const table = h('table', { class: 'results-table', id: 'results-table' });
  const thead = h('thead');
  const headRow = h('tr');
  const ths = cols.map((c) => {
    const th = h('th', { class: c.cls + (c.sortable === false ? '' : ' sortable'), title: c.title, scope: 'col', 'data-key': c.key }, c.label);
    if (c.sortable !== false) {
      th.tabIndex = 0;
      const go = () => {
        if (sortKey === c.key) sortDir = -sortDir;
        else { sortKey = c.key; sortDir = c.key === 'policy' || c.key === 'order' ? 1 : -1; }
        draw();
      };
      th.addEventListener('click', go);
      th.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); go(); } });
    }
    headRow.appendChild(th);
    return th;
  });
  thead.appendChild(headRow);
  const tbody = h('tbody');
  table.append(thead, tbody);
  container.append(controls, h('div', { class: 'table-scroll' }, table));

  function gapCell(g) {
    if (!g) return { text: '—', value: null };
    if (g.defined === false) return { text: 'n/a', value: null, title: `not defined: ${g.why || 'no gap to divide by'}` };
    // A null bound is unbounded (resamples without a gap); results.json says so in ci95_note.
    const ci = Array.isArray(g.ci95) && g.ci95.length === 2
      ? `[${g.ci95[0] == null ? '−∞' : fmt(g.ci95[0], 2)}, ${g.ci95[1] == null ? '∞' : fmt(g.ci95[1], 2)}]` : fmtCI(g.ci95, 2);
    return { text: fmt(g.share, 2), ci, value: num(g.share), title: g.ci95_note };
  }

  function rowData(n, i) {
    const p = P[n] || {};
    const pr = ref && n !== ref ? p.paired && p.paired[ref] : null;
    const g = gaps[n];
    return {
      name: n, order: i + 1, final: num(p.final?.mean), ci: p.final?.ci95, n: p.final?.n, path: num(p.mean_path_length),
      diff: pr ? num(pr.mean) : null, diffci: pr ? pr.ci95 : null, pr, isRef: n === ref,
      gapOracle: gapCell(g?.vs_oracle), gapHallu: gapCell(g?.vs_hallucinating_oracle), gap: g,
    };
  }

  function draw() {
    const rows = order.map(rowData);
    const key = (r) => {
      switch (sortKey) {
        case 'policy': return r.name;
        case 'gapOracle': return r.gapOracle.value;
        case 'gapHallu': return r.gapHallu.value;
        default: return r[sortKey];
      }
    };
    rows.sort((a, b) => {
      const ka = key(a), kb = key(b);
      if (ka == null && kb == null) return a.order - b.order;
      if (ka == null) return 1;
      if (kb == null) return -1;
      if (typeof ka === 'string') return sortDir * ka.localeCompare(kb) || a.order - b.order;
      return sortDir * (ka - kb) || a.order - b.order;
    });
    ths.forEach((th) => {
      const k = th.dataset.key;
      th.setAttribute('aria-sort', k === sortKey ? (sortDir > 0 ? 'ascending' : 'descending') : 'none');
    });
    tbody.replaceChildren(...rows.map((r) => {
      const tr = h('tr', { 'data-policy': r.name, class: r.isRef ? 'is-ref' : '' });
      const about = (P[r.name] || {}).about;
      const kind = policyKind(r.name, about);
      tr.appendChild(h('td', { class: 'num narrow muted', text: r.order }));
      const what = policyAbout(about) + posteriorNote((P[r.name] || {}).posterior);
      tr.appendChild(h('td', { class: 'policy', title: what ? `${r.name}: ${what}` : r.name },
        h('span', { class: 'policy-name', text: r.name }),
        kind ? h('span', { class: `badge badge-${about && about.kind === 'learned' ? 'learned' : kind.split(' ')[0]}`, text: kind }) : null,
        r.isRef ? h('span', { class: 'badge badge-ref', text: 'reference' }) : null));
      const fin = h('td', { class: 'num final' + (r.final === bestFinal ? ' best' : ''), text: fmt(r.final) });
      if (r.final != null) fin.dataset.value = String(r.final);
      tr.appendChild(fin);
      tr.appendChild(h('td', { class: 'num ci', text: fmtCI(r.ci) }));
      tr.appendChild(h('td', { class: 'num narrow muted', text: r.n ?? '—' }));
      tr.appendChild(h('td', { class: 'num', text: fmt(r.path, 1) }));
      let sig = '';
      if (r.diffci && r.diffci.length === 2) sig = r.diffci[0] > 0 ? ' better' : r.diffci[1] < 0 ? ' worse' : '';
      const unit = r.pr && r.pr.unit ? `CI clustered by ${r.pr.unit}${r.pr.units ? ` (${r.pr.units} units)` : ''}` : null;
      tr.appendChild(h('td', { class: 'num diff' + sig, title: unit },
        h('span', { class: 'v', text: r.isRef ? '—' : fmtSigned(r.diff) }),
        r.isRef || !r.diffci ? null : h('span', { class: 'sub-ci', text: fmtCI(r.diffci, 3, true) })));
      if (hasGaps) {
        const bh = r.gap && r.gap.best_heuristic ? `best heuristic: ${r.gap.best_heuristic}` : null;
        for (const g of [r.gapOracle, r.gapHallu]) {
          tr.appendChild(h('td', { class: 'num gap', title: g.title || bh },
            h('span', { class: 'v', text: g.text }), g.ci ? h('span', { class: 'sub-ci', text: g.ci }) : null));
        }
      }
      return tr;
    }));
  }
  draw();
}
