// Lazily loaded, cached, prepared worlds and episodes. A world or episode file is loaded only when an
// episode that needs it is first opened.

import { DataError } from './decode.js';
import { prepareWorld, prepareEpisode } from './episode.js';
import { loadData } from './loader.js';

export class Store {
  constructor(summary) {
    this.worldMeta = new Map((summary.worlds || []).map((w) => [w.id, w]));
    this.episodeMeta = new Map((summary.episodes || []).map((e) => [e.id, e]));
    this.worlds = new Map();     // id → Promise<prepared world>
    this.episodes = new Map();   // id → Promise<{world, episode}>
  }

  world(id) {
    if (!this.worlds.has(id)) {
      const meta = this.worldMeta.get(id);
      const p = meta
        ? loadData(meta.file, 'world', id).then((obj) => prepareWorld(obj, meta.file, id))
        : Promise.reject(new DataError('report.html', `world ${id} is not listed in the summary`));
      this.worlds.set(id, p);
    }
    return this.worlds.get(id);
  }

  episode(id) {
    if (!this.episodes.has(id)) {
      const meta = this.episodeMeta.get(id);
      let p;
      if (!meta) {
        p = Promise.reject(new DataError('report.html', `episode ${id} is not listed in the summary`));
      } else {
        // Load the world and the episode files in parallel.
        const wp = this.world(meta.world);
        const ep = loadData(meta.file, 'episode', id);
        p = Promise.all([wp, ep]).then(([world, obj]) => ({
          meta, world,
          episode: prepareEpisode(obj, world, meta.file, { id, world: meta.world }),
        }));
      }
      this.episodes.set(id, p);
    }
    return this.episodes.get(id);
  }
}
