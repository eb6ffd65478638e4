// Cumulative reward curves (uPlot): one line per policy with its 95% CI as a translucent band. Hover to
// read the values in the legend; click a policy in the legend to hide or show it (with its band).

import uPlot from 'uplot';
import { h } from './dom.js';
import { fmt } from './format.js';
import { SERIES_COLORS } from './palette.js';

function alpha(hex, a) {
  const v = parseInt(hex.slice(1), 16);
  return `rgba(${(v >> 16) & 255},${(v >> 8) & 255},${v & 255},${a})`;
}

export function renderCurves(container, results, order) {
  const P = results.policies || {};
  const names = order.filter((n) => Array.isArray(P[n]?.per_step) && P[n].per_step.length);
  if (!names.length) {
    container.appendChild(h('p', { class: 'muted', text: 'No per-step rewards in results.json.' }));
    return null;
  }
  const T = Math.max(...names.map((n) => P[n].per_step.length));
  const xs = Array.from({ length: T + 1 }, (_, i) => i);
  const data = [xs];
  const series = [{ label: 'step', value: (u, v) => (v == null ? '—' : String(v)) }];
  const bands = [];
  const meanIdx = new Map();
  names.forEach((n, i) => {
    const p = P[n];
    const color = SERIES_COLORS[i % SERIES_COLORS.length];
    const col = (f) => xs.map((x) => (x === 0 ? 0 : x - 1 < p.per_step.length ? f(x - 1) : null));
    const mean = col((j) => p.per_step[j]);
    const ci = Array.isArray(p.per_step_ci95) ? p.per_step_ci95 : [];
    const lo = col((j) => (ci[j] ? ci[j][0] : p.per_step[j]));
    const hi = col((j) => (ci[j] ? ci[j][1] : p.per_step[j]));
    const dashed = n.includes('oracle') || n === 'greedy';
    const m = data.length;
    data.push(mean, hi, lo);
    meanIdx.set(m, [m + 1, m + 2]);
    series.push({ label: n, stroke: color, width: 2, dash: dashed ? [6, 4] : undefined, value: (u, v) => fmt(v), points: { show: false } });
    series.push({ label: `${n} (CI high)`, class: 'ci-series', stroke: 'transparent', width: 0, points: { show: false }, value: (u, v) => fmt(v) });
    series.push({ label: `${n} (CI low)`, class: 'ci-series', stroke: 'transparent', width: 0, points: { show: false }, value: (u, v) => fmt(v) });
    bands.push({ series: [m + 1, m + 2], fill: alpha(color, 0.12) });
  });

  const box = h('div', { class: 'curves-chart' });
  container.appendChild(box);
  const width = () => Math.max(320, container.clientWidth);
  const opts = {
    width: width(),
    height: 380,
    series,
    bands,
    scales: { x: { time: false }, y: { range: (u, min, max) => [0, Math.max(0.05, max * 1.05)] } },
    axes: [
      { label: 'step', stroke: '#4a5160', grid: { stroke: '#eceef2' }, ticks: { stroke: '#d5d9e0' }, incrs: [1, 2, 5, 10, 20, 50, 100] },
      { label: 'cumulative reward (bands: 95% CI over instances)', stroke: '#4a5160', grid: { stroke: '#eceef2' }, ticks: { stroke: '#d5d9e0' }, values: (u, v) => v.map((x) => x.toFixed(2)), size: 56 },
    ],
    cursor: { points: { size: 7 } },
    legend: { live: true },
    hooks: {
      setSeries: [
        (u, i, o) => {
          // Hiding a policy hides its CI band too.
          if (i != null && o && o.show != null && meanIdx.has(i)) {
            for (const j of meanIdx.get(i)) u.setSeries(j, { show: o.show }, false);
          }
        },
      ],
    },
  };
  const plot = new uPlot(opts, data, box);
  const onResize = () => plot.setSize({ width: width(), height: 380 });
  window.addEventListener('resize', onResize);
  return plot;
}
