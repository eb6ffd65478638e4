// Loading of report/worlds/*.js and report/episodes/*.js from file:// (no fetch): each file is a classic
// script that calls window.exploreLoad(kind, id, payload). Each file is loaded at most once; the
// promise (decoded object, or a DataError naming the file) is cached.

import { DataError, decodePayload } from './decode.js';

export const LOAD_TIMEOUT_MS = 10000;

const cache = new Map();        // file → Promise<object>
const pending = new Map();      // file → {kind, id, script, called, resolve, reject, timer}

function finish(entry, error, value) {
  if (entry.done) return;
  entry.done = true;
  clearTimeout(entry.timer);
  pending.delete(entry.file);
  if (error) entry.reject(error); else entry.resolve(value);
}

function entryFor(kind, id) {
  const script = typeof document !== 'undefined' ? document.currentScript : null;
  if (script && script.dataset && script.dataset.exploreFile) return pending.get(script.dataset.exploreFile) || null;
  // No currentScript (should not happen for classic scripts): match by kind and id.
  for (const e of pending.values()) if (e.kind === kind && e.id === id && !e.called) return e;
  return null;
}

function exploreLoad(kind, id, payload) {
  const entry = entryFor(kind, id);
  if (!entry) return;           // a file nobody asked for (or called twice): ignore
  if (entry.called) return;
  entry.called = true;
  if (kind !== entry.kind || id !== entry.id) {
    finish(entry, new DataError(entry.file, `calls exploreLoad(${JSON.stringify(kind)}, ${JSON.stringify(id)}), expected ${entry.kind} ${entry.id}`));
    return;
  }
  decodePayload(payload, entry.file).then(
    (obj) => {
      if (obj.id !== entry.id) finish(entry, new DataError(entry.file, `payload holds ${entry.kind} ${obj.id}, expected ${entry.id}`));
      else finish(entry, null, obj);
    },
    (err) => finish(entry, err instanceof DataError ? err : new DataError(entry.file, String(err && err.message || err))),
  );
}

export function installGlobal() {
  window.exploreLoad = exploreLoad;
}

// Load `file` (relative to report.html), which must call exploreLoad(kind, id, ...). → Promise<object>.
export function loadData(file, kind, id) {
  if (cache.has(file)) return cache.get(file);
  const p = new Promise((resolve, reject) => {
    if (typeof file !== 'string' || !file) {
      reject(new DataError(String(file), `no file named for ${kind} ${id}`));
      return;
    }
    const entry = { file, kind, id, called: false, done: false, resolve, reject, timer: 0 };
    pending.set(file, entry);
    const script = document.createElement('script');
    script.dataset.exploreFile = file;
    script.async = true;
    script.onerror = () => finish(entry, new DataError(file, 'could not be loaded (missing file?)'));
    script.onload = () => {
      // The script ran. If it never called exploreLoad it was truncated or is not a data file.
      if (!entry.called) finish(entry, new DataError(file, 'did not call exploreLoad (truncated or not a report data file)'));
    };
    entry.timer = setTimeout(() => finish(entry, new DataError(file, `no data after ${LOAD_TIMEOUT_MS / 1000} s (the file never called exploreLoad)`)), LOAD_TIMEOUT_MS);
    entry.script = script;
    script.src = file;
    document.head.appendChild(script);
  });
  cache.set(file, p);
  return p;
}

// Errors raised by a data file's own code (a syntax error in a truncated file) must not surface as
// uncaught page errors: swallow window errors that come from our data scripts.
export function muteDataScriptErrors() {
  window.addEventListener('error', (ev) => {
    const src = ev.filename || '';
    const fromData = /\/report\/(worlds|episodes)\/[^/]*\.js$/.test(src) ||
      (src === '' && pending.size > 0 && ev.message === 'Script error.');
    if (fromData) ev.preventDefault();
  });
}
