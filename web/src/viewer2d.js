// 2D episode viewer: a base canvas with one pixel per cell (the state after step k), and an SVG overlay
// with the path, the visited nodes, the sensor fan and the candidates of decisions[k].

import { h, s } from './dom.js';
import { EpisodeState, UNMEASURED, metricsAt, featuresAt } from './episode.js';
import { PALETTE, COVERED, beliefGrey, rampColor, css } from './palette.js';
import { fmtSig } from './format.js';

const GREYS = Array.from({ length: 21 }, (_, l) => beliefGrey(l));

export class Viewer2D {
  constructor(container, world, episode, { tooltip, showTruth = true } = {}) {
    this.world = world;
    this.episode = episode;
    this.tooltip = tooltip;
    this.showTruth = showTruth;
    this.state = new EpisodeState(world, episode);
    this.step = 0;
    const W = world.width, H = world.height;

    this.canvas = h('canvas', { class: 'base-canvas', width: W, height: H });
    this.ctx = this.canvas.getContext('2d', { willReadFrequently: true });
    this.image = this.ctx.createImageData(W, H);
    this.svg = s('svg', { class: 'overlay', viewBox: `0 0 ${W} ${H}`, preserveAspectRatio: 'none' });
    this.gFan = s('g', { class: 'fan-layer' });
    this.gRoutes = s('g', { class: 'route-layer' });
    this.gCand = s('g', { class: 'candidate-layer' });
    this.gNodes = s('g', { class: 'node-layer' });
    this.svg.append(this.gFan, this.gRoutes, this.gCand, this.gNodes);
    this.wrap = h('div', { class: 'map-wrap' }, this.canvas, this.svg);
    container.appendChild(this.wrap);

    // True world colours under the fog, once.
    this.fog = new Uint8Array(world.n * 3);
    const fogColor = [PALETTE.fogFree, PALETTE.fogOccupied, PALETTE.fogOutside];
    for (let i = 0; i < world.n; i++) this.fog.set(fogColor[world.cells[i]], 3 * i);

    this.svg.addEventListener('mouseover', (ev) => this.hover(ev));
    this.svg.addEventListener('mouseout', (ev) => {
      if (ev.target.classList && ev.target.classList.contains('candidate')) this.tooltip.hide();
    });
    this.layout();
  }

  // Metric position → overlay (cell) coordinates.
  u(x) { return (x - this.world.origin[0]) / this.world.resolution; }
  v(y) { return this.world.height - (y - this.world.origin[1]) / this.world.resolution; }

  // Size the map to the width available, keeping one aspect ratio for canvas and overlay.
  layout() {
    const W = this.world.width, H = this.world.height;
    const avail = Math.max(200, this.wrap.parentElement ? this.wrap.parentElement.clientWidth : 600);
    const maxH = Math.max(240, Math.min(window.innerHeight * 0.72, 760));
    let w = avail, hh = (avail * H) / W;
    if (hh > maxH) { hh = maxH; w = (maxH * W) / H; }
    w = Math.floor(w); hh = Math.floor(hh);
    this.wrap.style.width = `${w}px`;
    this.wrap.style.height = `${hh}px`;
    this.unitsPerPx = W / w;
    if (this.drawn) this.drawOverlay();
  }

  setShowTruth(show) {
    this.showTruth = show;
    this.drawBase();
  }

  setStep(k) {
    this.step = Math.max(0, Math.min(this.episode.K, k));
    this.state.at(this.step);
    this.drawBase();
    this.drawOverlay();
    this.drawn = true;
  }

  drawBase() {
    const { width: W, height: H } = this.world;
    const { levels, covered } = this.state;
    const data = this.image.data;
    const fog = this.fog, hidden = PALETTE.fogHidden, truth = this.showTruth;
    for (let y = 0; y < H; y++) {
      let p = (H - 1 - y) * W * 4;
      let i = y * W;
      for (let x = 0; x < W; x++, i++, p += 4) {
        let r, g, b;
        if (covered[i]) { r = COVERED[0]; g = COVERED[1]; b = COVERED[2]; }
        else if (levels[i] !== UNMEASURED) { const c = GREYS[levels[i]]; r = c[0]; g = c[1]; b = c[2]; }
        else if (truth) { r = fog[3 * i]; g = fog[3 * i + 1]; b = fog[3 * i + 2]; }
        else { r = hidden[0]; g = hidden[1]; b = hidden[2]; }
        data[p] = r; data[p + 1] = g; data[p + 2] = b; data[p + 3] = 255;
      }
    }
    this.ctx.putImageData(this.image, 0, 0);
  }

  px(n) { return n * this.unitsPerPx; }   // n CSS pixels in overlay units

  drawOverlay() {
    const ep = this.episode, k = this.step;
    const node = (j) => ep.nodes[j];

    // Path so far: one element per driven segment.
    const segs = [];
    for (let j = 0; j < k; j++) {
      const pts = ep.routes[j].map((p) => `${this.u(p[0]).toFixed(3)},${this.v(p[1]).toFixed(3)}`).join(' ');
      segs.push(s('polyline', { class: 'path-segment', points: pts, 'data-segment': j }));
    }
    this.gRoutes.replaceChildren(...segs);

    // Sensor fan of the current node.
    const cur = node(ep.path[k]);
    this.gFan.replaceChildren(this.fan(cur));

    // Candidates of decisions[k].
    const cands = [];
    const d = k < ep.decisions.length ? ep.decisions[k] : null;
    this.decision = d;
    if (d) {
      let lo = Infinity, hi = -Infinity;
      if (d.scores) for (const v of d.scores) { if (v < lo) lo = v; if (v > hi) hi = v; }
      const r = this.px(4.5);
      // Draw the best scores last (on top).
      const order = Array.from(d.feasible.keys());
      if (d.scores) order.sort((a, b) => d.scores[a] - d.scores[b]);
      for (const i of order) {
        const n = d.feasible[i];
        if (n === d.chosen) continue;
        const p = node(n);
        const color = d.scores ? css(rampColor(hi > lo ? (d.scores[i] - lo) / (hi - lo) : 1)) : css(PALETTE.noScore);
        cands.push(s('circle', { class: 'candidate', cx: this.u(p[0]), cy: this.v(p[1]), r, fill: color, 'data-node': n, 'data-index': i }));
      }
      const ci = d.feasible.indexOf(d.chosen);
      const p = node(d.chosen);
      const color = d.scores ? css(rampColor(1)) : css(PALETTE.noScore);
      cands.push(s('circle', { class: 'candidate chosen', cx: this.u(p[0]), cy: this.v(p[1]), r: this.px(7), fill: color, 'data-node': d.chosen, 'data-index': ci }));
    }
    this.gCand.replaceChildren(...cands);

    // Visited nodes, the current one last.
    const visited = [];
    for (let j = 0; j <= k; j++) {
      const p = node(ep.path[j]);
      visited.push(s('circle', {
        class: j === k ? 'visited current' : j === 0 ? 'visited start' : 'visited',
        cx: this.u(p[0]), cy: this.v(p[1]), r: this.px(j === k ? 5 : 3.5), 'data-node': ep.path[j],
      }));
    }
    this.gNodes.replaceChildren(...visited);
    if (this.tooltip) this.tooltip.hide();
  }

  fan(pose) {
    const sen = this.episode.sensor || {};
    const x = this.u(pose[0]), y = this.v(pose[1]), heading = pose[2] || 0;
    const range = (Number.isFinite(sen.range) ? sen.range : Number.isFinite(sen.max_range) ? sen.max_range : 10) / this.world.resolution;
    const fov = ((Number.isFinite(sen.fov_deg) ? sen.fov_deg : Number.isFinite(sen.hfov_deg) ? sen.hfov_deg : 90) * Math.PI) / 180;
    if (fov >= 2 * Math.PI - 1e-6) return s('circle', { class: 'sensor-fan', cx: x, cy: y, r: range });
    const a0 = heading - fov / 2, a1 = heading + fov / 2;
    const p0 = [x + range * Math.cos(a0), y - range * Math.sin(a0)];
    const p1 = [x + range * Math.cos(a1), y - range * Math.sin(a1)];
    const large = fov > Math.PI ? 1 : 0;
    const d = `M${x},${y} L${p0[0]},${p0[1]} A${range},${range} 0 ${large} 0 ${p1[0]},${p1[1]} Z`;
    return s('path', { class: 'sensor-fan', d });
  }

  hover(ev) {
    const t = ev.target;
    if (!t.classList || !t.classList.contains('candidate') || !this.decision) return;
    const ep = this.episode, d = this.decision, k = this.step;
    const n = Number(t.dataset.node), i = Number(t.dataset.index);
    const metrics = metricsAt(ep, k).get(n);
    const features = featuresAt(ep, k).get(n);
    const rows = [];
    rows.push(h('div', { class: 'tt-title' }, `node ${n}`, n === d.chosen ? h('span', { class: 'tt-chosen', text: 'chosen' }) : null));
    const scoreName = ep.scoreName || 'score';
    rows.push(kv(scoreName, d.scores ? fmtSig(d.scores[i]) : 'not scored'));
    const tbl = h('table', { class: 'tt-table' });
    tbl.appendChild(h('tr', {}, h('th', { colspan: 2, text: 'metrics (state ' + k + ')' })));
    ep.metricNames.forEach((name, q) => tbl.appendChild(h('tr', {}, h('td', { text: name }), h('td', { text: metrics ? fmtSig(metrics[q]) : '—' }))));
    rows.push(tbl);
    if (features) {
      const ft = h('table', { class: 'tt-table' });
      ft.appendChild(h('tr', {}, h('th', { colspan: 2, text: 'features' })));
      ep.featureNames.forEach((name, q) => ft.appendChild(h('tr', {}, h('td', { text: name }), h('td', { text: fmtSig(features[q]) }))));
      rows.push(ft);
    } else if (ep.featureNames.length) {
      rows.push(h('div', { class: 'tt-note', text: d.scores ? 'features recorded for the 16 best-scored candidates' : 'features recorded for the 16 nearest candidates' }));
    }
    this.tooltip.show(ev, rows);
  }

  readout() {
    const st = this.episode.states[this.step];
    return { step: this.step, K: this.episode.K, reward: st.reward, cumulative: st.cumulative, cost: st.cost };
  }

  cellPixel(x, y) { return { x, y: this.world.height - 1 - y }; }

  destroy() { this.wrap.remove(); }
}

function kv(k, v) {
  return h('div', { class: 'tt-kv' }, h('span', { class: 'tt-k', text: k }), h('span', { class: 'tt-v', text: v }));
}

