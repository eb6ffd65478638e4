// The episode viewer: episode select, "compare with" select, step slider, play/pause, one or two panels
// (2D or 3D) driven by the same slider.

import { h, showError } from './dom.js';
import { fmt } from './format.js';
import { PALETTE, COVERED, RAMP_STOPS, beliefGrey, css } from './palette.js';
import { Viewer2D } from './viewer2d.js';
import { Viewer3D, webglAvailable } from './viewer3d.js';

const episodeLabel = (e) => `instance ${e.instance} · ${e.policy} · ${fmt(e.final)}`;

class Tooltip {
  constructor() {
    this.el = h('div', { class: 'tooltip', role: 'tooltip', hidden: true });
    document.body.appendChild(this.el);
  }
  show(ev, content) {
    this.el.replaceChildren(...content);
    this.el.hidden = false;
    const pad = 14, r = this.el.getBoundingClientRect();
    let x = ev.clientX + pad, y = ev.clientY + pad;
    if (x + r.width > window.innerWidth - 4) x = ev.clientX - r.width - pad;
    if (y + r.height > window.innerHeight - 4) y = Math.max(4, window.innerHeight - r.height - 4);
    this.el.style.left = `${x + window.scrollX}px`;
    this.el.style.top = `${y + window.scrollY}px`;
  }
  hide() { this.el.hidden = true; }
}

// One panel: a header, the map (2D or 3D) and a readout.
class Panel {
  constructor(parent, index, store, tooltip) {
    this.store = store;
    this.tooltip = tooltip;
    this.el = h('div', { class: 'panel', 'data-panel': index });
    this.head = h('div', { class: 'panel-head' });
    this.body = h('div', { class: 'panel-body' });
    this.readoutEl = h('div', { class: 'readout' });
    this.el.append(this.head, this.body, this.readoutEl);
    parent.appendChild(this.el);
    this.viewer = null;
    this.meta = null;
    this.error = null;
  }

  async open(meta, { showTruth2d, showTruth3d }) {
    this.close();
    this.meta = meta;
    this.el.dataset.episode = meta.id;
    this.head.replaceChildren(
      h('span', { class: 'panel-policy', text: meta.policy }),
      h('span', { class: 'panel-meta', text: `episode ${meta.id} · instance ${meta.instance} · final ${fmt(meta.final)}` }));
    this.body.replaceChildren(h('div', { class: 'loading', text: `Loading ${meta.file} …` }));
    const token = (this.token = {});
    try {
      const { world, episode } = await this.store.episode(meta.id);
      if (token !== this.token) return { ok: false, stale: true };
      this.body.replaceChildren();
      if (episode.dims === 3) {
        if (!webglAvailable()) throw new Error(`${meta.file}: WebGL is not available in this browser, the 3D viewer cannot be shown`);
        this.viewer = new Viewer3D(this.body, world, episode, { showTruth: showTruth3d });
      } else {
        this.viewer = new Viewer2D(this.body, world, episode, { tooltip: this.tooltip, showTruth: showTruth2d });
      }
      this.world = world;
      this.episode = episode;
      this.head.appendChild(h('span', { class: 'panel-meta', text: `world ${world.id}${world.source ? ` (${world.source})` : ''} · ${world.width}×${world.height}${world.dims === 3 ? '×' + world.depth : ''} cells` }));
      return { ok: true };
    } catch (e) {
      if (token !== this.token) return { ok: false, stale: true };
      this.viewer = null;
      this.error = e && e.message ? e.message : String(e);
      showError(this.body, this.error.startsWith(meta.file) ? this.error : `${meta.file}: ${this.error}`);
      this.readoutEl.replaceChildren();
      return { ok: false, error: this.error };
    }
  }

  get K() { return this.viewer ? this.episode.K : 0; }

  setStep(k) {
    if (!this.viewer) return;
    this.viewer.setStep(Math.min(k, this.episode.K));
    const r = this.viewer.readout();
    const budget = this.episode.budget;
    const item = (label, value) => h('span', { class: 'ro-item' }, h('span', { class: 'ro-label', text: label }), h('span', { class: 'ro-value', text: value }));
    this.readoutEl.replaceChildren(
      item('step', `${r.step} / ${r.K}${k > r.K ? ' (ended)' : ''}`),
      item('reward', fmt(r.reward, 4)),
      item('cumulative', fmt(r.cumulative, 4)),
      item('cost', `${fmt(r.cost, 1)}${Number.isFinite(budget) ? ` / ${fmt(budget, 1)}` : ''} m`));
  }

  layout() { if (this.viewer) this.viewer.layout(); }
  setShowTruth(v2, v3) {
    if (!this.viewer) return;
    this.viewer.setShowTruth(this.episode.dims === 3 ? v3 : v2);
  }

  close() {
    this.token = null;
    if (this.viewer) this.viewer.destroy();
    this.viewer = null;
    this.error = null;
    this.meta = null;
    this.readoutEl.replaceChildren();
  }

  remove() { this.close(); this.el.remove(); }
}

function swatch(rgbOrCss, label, cls = '') {
  const bg = typeof rgbOrCss === 'string' ? rgbOrCss : css(rgbOrCss);
  return h('span', { class: 'legend-item' }, h('span', { class: `swatch ${cls}`, style: { background: bg } }), label);
}

function legend2d() {
  const grad = `linear-gradient(90deg, ${[0, 5, 10, 15, 20].map((l) => css(beliefGrey(l))).join(', ')})`;
  const ramp = `linear-gradient(90deg, ${RAMP_STOPS.map((c) => css(c)).join(', ')})`;
  return h('div', { class: 'map-legend', 'data-dims': '2' },
    swatch(COVERED, 'object seen (covered)'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch wide', style: { background: grad } }), 'belief: free → occupied'),
    swatch(PALETTE.fogFree, 'unknown free'),
    swatch(PALETTE.fogOccupied, 'unknown object'),
    swatch(PALETTE.fogOutside, 'outside the world'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch line', style: { background: css(PALETTE.path) } }), 'path'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch dot visited-dot' }), 'visited'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch dot current-dot' }), 'robot'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch fan' }), 'sensor'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch wide', style: { background: ramp } }), 'candidates: low → high score'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch dot chosen-dot' }), 'chosen'));
}

function legend3d() {
  return h('div', { class: 'map-legend', 'data-dims': '3' },
    swatch(COVERED, 'object voxel seen (covered)'),
    swatch(PALETTE.beliefVoxel, 'measured occupied (level > 10)'),
    swatch(PALETTE.truthPoint, 'true occupied (points)'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch line', style: { background: css(PALETTE.path) } }), 'path'),
    h('span', { class: 'legend-item' }, h('span', { class: 'swatch line', style: { background: css(PALETTE.sensor) } }), 'current view'),
    h('span', { class: 'legend-item muted', text: 'drag to orbit · scroll to zoom · right-drag to pan' }));
}

export class EpisodeViewer {
  constructor(section, summary, store) {
    this.summary = summary;
    this.store = store;
    this.episodes = summary.episodes || [];
    this.byId = new Map(this.episodes.map((e) => [e.id, e]));
    this.tooltip = new Tooltip();
    this.step = 0;
    this.showTruth2d = true;
    this.showTruth3d = false;
    this.playing = null;

    this.episodeSelect = h('select', { id: 'episode-select', 'aria-label': 'episode' });
    const byInstance = new Map();
    for (const e of this.episodes) {
      if (!byInstance.has(e.instance)) byInstance.set(e.instance, []);
      byInstance.get(e.instance).push(e);
    }
    for (const [inst, list] of byInstance) {
      const g = h('optgroup', { label: `instance ${inst}` });
      for (const e of list) g.appendChild(h('option', { value: e.id, text: episodeLabel(e) }));
      this.episodeSelect.appendChild(g);
    }
    this.compareSelect = h('select', { id: 'compare-select', 'aria-label': 'compare with' });
    this.truthBox = h('input', { type: 'checkbox', id: 'truth-toggle', checked: true });
    this.truthLabel = h('label', { for: 'truth-toggle', class: 'check' }, this.truthBox, h('span', { text: 'show the truth under the fog' }));
    this.slider = h('input', { type: 'range', id: 'step-slider', min: 0, max: 0, value: 0, step: 1, 'aria-label': 'step' });
    this.playButton = h('button', { type: 'button', id: 'play-button', class: 'play', 'aria-label': 'play' }, '▶');
    this.stepLabel = h('span', { class: 'step-label', id: 'step-label', text: 'step 0' });

    const row1 = h('div', { class: 'controls' },
      h('label', { class: 'field' }, h('span', { text: 'Episode' }), this.episodeSelect),
      h('label', { class: 'field' }, h('span', { text: 'Compare with' }), this.compareSelect),
      this.truthLabel);
    const row2 = h('div', { class: 'controls stepper' }, this.playButton, this.slider, this.stepLabel);
    this.panels = h('div', { class: 'panels' });
    this.legendBox = h('div', { class: 'legend-box' });
    section.append(row1, row2, this.panels, this.legendBox);
    this.main = new Panel(this.panels, 0, store, this.tooltip);
    this.second = null;

    this.episodeSelect.addEventListener('change', () => this.openEpisode(Number(this.episodeSelect.value)));
    this.compareSelect.addEventListener('change', () => {
      const v = this.compareSelect.value;
      this.compare(v === '' ? null : Number(v));
    });
    this.slider.addEventListener('input', () => { this.stop(); this.setStep(Number(this.slider.value)); });
    this.truthBox.addEventListener('change', () => {
      if (this.dims() === 3) this.showTruth3d = this.truthBox.checked; else this.showTruth2d = this.truthBox.checked;
      for (const p of this.allPanels()) p.setShowTruth(this.showTruth2d, this.showTruth3d);
    });
    this.playButton.addEventListener('click', () => (this.playing ? this.stop() : this.play()));
    let resizeTimer = 0;
    window.addEventListener('resize', () => {
      clearTimeout(resizeTimer);
      resizeTimer = setTimeout(() => { for (const p of this.allPanels()) p.layout(); this.setStep(this.step); }, 120);
    });
  }

  allPanels() { return this.second ? [this.main, this.second] : [this.main]; }
  dims() { return this.main.episode ? this.main.episode.dims : 2; }

  maxStep() { return Math.max(0, ...this.allPanels().map((p) => p.K)); }

  syncControls() {
    const K = this.maxStep();
    this.slider.max = String(K);
    if (this.step > K) this.step = K;
    this.slider.value = String(this.step);
    this.stepLabel.textContent = `step ${this.step} / ${K}`;
    const dims = this.dims();
    this.truthLabel.lastChild.textContent = dims === 3 ? 'show the true occupied voxels' : 'show the truth under the fog';
    this.truthBox.checked = dims === 3 ? this.showTruth3d : this.showTruth2d;
    this.legendBox.replaceChildren(this.main.viewer ? (dims === 3 ? legend3d() : legend2d()) : '');
    this.panels.classList.toggle('two', !!this.second);
  }

  fillCompare(meta) {
    const others = this.episodes.filter((e) => e.instance === meta.instance && e.id !== meta.id);
    this.compareSelect.replaceChildren(
      h('option', { value: '', text: others.length ? '— none —' : '— no other episode of this instance —' }),
      ...others.map((e) => h('option', { value: e.id, text: `${e.policy} · ${fmt(e.final)}` })));
    this.compareSelect.disabled = others.length === 0;
  }

  async openEpisode(id) {
    const meta = this.byId.get(id);
    if (!meta) return { ok: false, error: `no episode ${id} in the summary` };
    this.stop();
    this.episodeSelect.value = String(id);
    if (this.second && (!this.second.meta || this.second.meta.instance !== meta.instance || this.second.meta.id === id)) {
      this.second.remove();
      this.second = null;
    }
    this.fillCompare(meta);
    if (this.second) this.compareSelect.value = String(this.second.meta.id);
    const r = await this.main.open(meta, this);
    if (r.stale) return r;
    this.syncControls();
    this.setStep(this.step);
    return r;
  }

  async compare(id) {
    this.stop();
    if (id == null) {
      if (this.second) { this.second.remove(); this.second = null; }
      this.compareSelect.value = '';
      for (const p of this.allPanels()) p.layout();
      this.syncControls();
      this.setStep(this.step);
      return { ok: true };
    }
    const meta = this.byId.get(id);
    if (!meta) return { ok: false, error: `no episode ${id} in the summary` };
    this.compareSelect.value = String(id);
    if (!this.second) this.second = new Panel(this.panels, 1, this.store, this.tooltip);
    this.panels.classList.add('two');
    this.main.layout();
    const r = await this.second.open(meta, this);
    if (r.stale) return r;
    this.syncControls();
    for (const p of this.allPanels()) p.layout();
    this.setStep(this.step);
    return r;
  }

  setStep(k) {
    const K = this.maxStep();
    this.step = Math.max(0, Math.min(K, Math.floor(Number(k) || 0)));
    this.slider.value = String(this.step);
    this.stepLabel.textContent = `step ${this.step} / ${K}`;
    for (const p of this.allPanels()) p.setStep(this.step);
  }

  play() {
    if (this.step >= this.maxStep()) this.setStep(0);
    this.playButton.textContent = '❚❚';
    this.playButton.setAttribute('aria-label', 'pause');
    this.playing = setInterval(() => {
      if (this.step >= this.maxStep()) { this.stop(); return; }
      this.setStep(this.step + 1);
    }, 700);
  }

  stop() {
    if (!this.playing) return;
    clearInterval(this.playing);
    this.playing = null;
    this.playButton.textContent = '▶';
    this.playButton.setAttribute('aria-label', 'play');
  }

  cellPixel(x, y) {
    const w = this.main.world;
    if (!w) return null;
    return { x, y: w.height - 1 - y };
  }
}
