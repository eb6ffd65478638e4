// 3D episode viewer (three.js): measured-occupied belief voxels and covered voxels as two InstancedMeshes,
// the true occupied voxels as faint points, the visited views as frusta, the path as a line, a ground
// grid. Rendering is on demand (orbit changes, step changes), not a loop.

import {
  WebGLRenderer, Scene, PerspectiveCamera, InstancedMesh, BoxGeometry, MeshLambertMaterial,
  AmbientLight, DirectionalLight, BufferGeometry, BufferAttribute, LineSegments, Line,
  LineBasicMaterial, Points, PointsMaterial, GridHelper, Vector3, Color,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { h } from './dom.js';
import { EpisodeState, UNMEASURED, OCCUPIED_LEVEL } from './episode.js';
import { PALETTE, COVERED } from './palette.js';

const PAST_FRUSTUM = 0.2;
const rgb = (c) => new Color(c[0] / 255, c[1] / 255, c[2] / 255);

export function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch {
    return false;
  }
}

export class Viewer3D {
  constructor(container, world, episode, { showTruth = false } = {}) {
    this.world = world;
    this.episode = episode;
    this.state = new EpisodeState(world, episode);
    this.step = 0;
    const { width: W, height: H, depth: D, resolution: res, origin: o } = world;

    this.wrap = h('div', { class: 'gl-wrap' });
    container.appendChild(this.wrap);
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(rgb(PALETTE.background3d), 1);
    this.canvas = this.renderer.domElement;
    this.canvas.classList.add('gl-canvas');
    this.wrap.appendChild(this.canvas);

    const scene = (this.scene = new Scene());
    scene.add(new AmbientLight(0xffffff, 1.1));
    const sun = new DirectionalLight(0xffffff, 1.9);
    sun.position.set(-0.5, -0.8, 1.4);
    scene.add(sun);
    const fill = new DirectionalLight(0xffffff, 0.6);
    fill.position.set(0.8, 0.5, 0.3);
    scene.add(fill);

    // Voxel meshes. Capacity: an upper bound over all steps (cells in the deltas / covered lists).
    let beliefCap = 0, coveredCap = 0;
    for (const st of episode.states) {
      for (let j = 0; j < st.levels.length; j++) if (st.levels[j] > OCCUPIED_LEVEL) beliefCap++;
      coveredCap += st.covered.length;
    }
    beliefCap = Math.min(Math.max(beliefCap, 1), world.n);
    coveredCap = Math.min(Math.max(coveredCap, 1), world.n);
    const box = new BoxGeometry(res * 0.96, res * 0.96, res * 0.96);
    this.beliefMesh = this.instanced(box, new MeshLambertMaterial({ color: rgb(PALETTE.beliefVoxel) }), beliefCap);
    this.coveredMesh = this.instanced(box, new MeshLambertMaterial({ color: rgb(COVERED) }), coveredCap);

    // True occupied voxels as points.
    const occ = [];
    for (let i = 0; i < world.n; i++) if (world.cells[i] === 1) occ.push(i);
    const tp = new Float32Array(occ.length * 3);
    occ.forEach((i, q) => this.centre(i, tp, 3 * q));
    const tg = new BufferGeometry();
    tg.setAttribute('position', new BufferAttribute(tp, 3));
    this.truth = new Points(tg, new PointsMaterial({ color: rgb(PALETTE.truthPoint), size: Math.max(1.5, 3), sizeAttenuation: false, transparent: true, opacity: 0.35, depthWrite: false }));
    this.truth.visible = showTruth;
    this.truth.frustumCulled = false;
    scene.add(this.truth);

    // Frusta: 8 segments (16 vertices) per path entry. Earlier views are drawn short (a camera glyph,
    // PAST_FRUSTUM of the way to the far plane); the current one in full.
    const K = episode.K;
    const frustumSegments = (f, scale) => {
      const a = f[0];
      const c = f.slice(1).map((p) => [0, 1, 2].map((q) => a[q] + (p[q] - a[q]) * scale));
      const [tl, tr, br, bl] = c;
      return [a, tl, a, tr, a, br, a, bl, tl, tr, tr, br, br, bl, bl, tl];
    };
    const fp = new Float32Array((K + 1) * 48);
    this.fullFrusta = new Float32Array((K + 1) * 48);
    episode.frusta.forEach((f, j) => {
      frustumSegments(f, PAST_FRUSTUM).forEach((p, q) => fp.set(p, j * 48 + q * 3));
      frustumSegments(f, 1).forEach((p, q) => this.fullFrusta.set(p, j * 48 + q * 3));
    });
    const fg = new BufferGeometry();
    fg.setAttribute('position', new BufferAttribute(fp, 3));
    this.frusta = new LineSegments(fg, new LineBasicMaterial({ color: 0x5b6577 }));
    this.frusta.frustumCulled = false;
    scene.add(this.frusta);
    const cg = new BufferGeometry();
    cg.setAttribute('position', new BufferAttribute(new Float32Array(48), 3));
    this.current = new LineSegments(cg, new LineBasicMaterial({ color: rgb(PALETTE.sensor) }));
    this.current.frustumCulled = false;
    scene.add(this.current);

    // Path: the routes' points in order; routeEnd[j] = vertex count after j segments.
    const pts = [];
    this.routeEnd = [0];
    const start = episode.nodes[episode.path[0]];
    pts.push(start[0], start[1], start[2]);
    let count = 1;
    episode.routes.forEach((r) => {
      for (let q = 1; q < r.length; q++) { pts.push(r[q][0], r[q][1], r[q][2]); count++; }
      this.routeEnd.push(count);
    });
    const pg = new BufferGeometry();
    pg.setAttribute('position', new BufferAttribute(new Float32Array(pts), 3));
    this.pathLine = new Line(pg, new LineBasicMaterial({ color: rgb(PALETTE.path) }));
    this.pathLine.frustumCulled = false;
    scene.add(this.pathLine);
    const vp = new Float32Array((K + 1) * 3);
    episode.path.forEach((n, j) => vp.set(episode.nodes[n].slice(0, 3), 3 * j));
    const vg = new BufferGeometry();
    vg.setAttribute('position', new BufferAttribute(vp, 3));
    this.visited = new Points(vg, new PointsMaterial({ color: rgb(PALETTE.path), size: 7, sizeAttenuation: false }));
    this.visited.frustumCulled = false;
    scene.add(this.visited);

    // Ground grid in the x-y plane at the world's floor.
    const ext = new Vector3(W * res, H * res, D * res);
    const size = Math.max(ext.x, ext.y);
    const divisions = Math.min(Math.max(W, H), 40);
    const grid = new GridHelper(size, divisions, 0x9aa3b2, 0xd5d9e0);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(o[0] + ext.x / 2, o[1] + ext.y / 2, o[2]);
    scene.add(grid);

    // Camera, z up, fitted to what there is to see: the true occupied voxels and the visited views
    // (the world's extent when there are none).
    const lo = new Vector3(Infinity, Infinity, Infinity), hi = new Vector3(-Infinity, -Infinity, -Infinity);
    for (let q = 0; q < tp.length; q += 3) {
      lo.min(new Vector3(tp[q] - res / 2, tp[q + 1] - res / 2, tp[q + 2] - res / 2));
      hi.max(new Vector3(tp[q] + res / 2, tp[q + 1] + res / 2, tp[q + 2] + res / 2));
    }
    for (let q = 0; q < vp.length; q += 3) {
      lo.min(new Vector3(vp[q], vp[q + 1], vp[q + 2]));
      hi.max(new Vector3(vp[q], vp[q + 1], vp[q + 2]));
    }
    if (!(hi.x > lo.x)) { lo.set(o[0], o[1], o[2]); hi.set(o[0] + ext.x, o[1] + ext.y, o[2] + ext.z); }
    const centre = lo.clone().add(hi).multiplyScalar(0.5);
    const radius = Math.max(res * 4, hi.clone().sub(lo).length() / 2);
    const camera = (this.camera = new PerspectiveCamera(45, 1.5, radius / 200, Math.max(radius * 20, ext.length() * 4)));
    camera.up.set(0, 0, 1);
    const dir = new Vector3(-0.55, -1, 0.75).normalize();
    const dist = (radius / Math.tan((camera.fov * Math.PI) / 360)) * 0.92;
    camera.position.copy(centre).addScaledVector(dir, dist);
    camera.lookAt(centre);
    this.controls = new OrbitControls(camera, this.canvas);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    this.layout();
  }

  instanced(geometry, material, cap) {
    const mesh = new InstancedMesh(geometry, material, cap);
    const a = mesh.instanceMatrix.array;
    for (let q = 0; q < cap; q++) { a[16 * q] = 1; a[16 * q + 5] = 1; a[16 * q + 10] = 1; a[16 * q + 15] = 1; }
    mesh.count = 0;
    mesh.frustumCulled = false;
    this.scene.add(mesh);
    return mesh;
  }

  centre(i, out, at) {
    const { width: W, height: H, resolution: res, origin: o } = this.world;
    const x = i % W, y = Math.floor(i / W) % H, z = Math.floor(i / (W * H));
    out[at] = o[0] + (x + 0.5) * res;
    out[at + 1] = o[1] + (y + 0.5) * res;
    out[at + 2] = o[2] + (z + 0.5) * res;
  }

  layout() {
    const avail = Math.max(240, this.wrap.parentElement ? this.wrap.parentElement.clientWidth : 640);
    const w = Math.floor(avail);
    const hh = Math.floor(Math.min(Math.max(260, w * 0.66), window.innerHeight * 0.72));
    this.renderer.setSize(w, hh, true);
    this.camera.aspect = w / hh;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  setShowTruth(show) {
    this.truth.visible = show;
    this.render();
  }

  setStep(k) {
    const ep = this.episode;
    this.step = Math.max(0, Math.min(ep.K, k));
    const { levels, covered } = this.state.at(this.step);
    const bm = this.beliefMesh, cm = this.coveredMesh;
    const ba = bm.instanceMatrix.array, ca = cm.instanceMatrix.array;
    const bcap = bm.instanceMatrix.count, ccap = cm.instanceMatrix.count;
    let nb = 0, nc = 0;
    const tmp = new Float32Array(3);
    const n = this.world.n;
    for (let i = 0; i < n; i++) {
      if (covered[i]) {
        if (nc < ccap) { this.centre(i, tmp, 0); ca.set(tmp, 16 * nc + 12); nc++; }
      } else if (levels[i] !== UNMEASURED && levels[i] > OCCUPIED_LEVEL) {
        if (nb < bcap) { this.centre(i, tmp, 0); ba.set(tmp, 16 * nb + 12); nb++; }
      }
    }
    bm.count = nb; cm.count = nc;
    bm.instanceMatrix.needsUpdate = true;
    cm.instanceMatrix.needsUpdate = true;
    this.frusta.geometry.setDrawRange(0, this.step * 16);   // earlier views; the current one is highlighted
    const cur = this.current.geometry.getAttribute('position');
    cur.array.set(this.fullFrusta.subarray(this.step * 48, this.step * 48 + 48));
    cur.needsUpdate = true;
    this.pathLine.geometry.setDrawRange(0, this.routeEnd[this.step]);
    this.visited.geometry.setDrawRange(0, this.step + 1);
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }

  readout() {
    const st = this.episode.states[this.step];
    return { step: this.step, K: this.episode.K, reward: st.reward, cumulative: st.cumulative, cost: st.cost };
  }

  destroy() {
    this.controls.dispose();
    this.scene.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
    this.renderer.dispose();
    this.renderer.forceContextLoss?.();
    this.wrap.remove();
  }
}
