// Pure decoding of the report's data files (FORMAT.md). No DOM: usable from node 20 and the browser.
//
// Every error thrown here is a DataError whose message names the file it came from, so the page can
// show it as is.

export const FORMAT_VERSION = 1;

export class DataError extends Error {
  constructor(file, message) {
    super(`${file}: ${message}`);
    this.name = 'DataError';
    this.file = file;
  }
}

// ---------------------------------------------------------------------------------------------------
// base64 (standard alphabet, padding required) → bytes. Strict: a truncated or doctored text is an
// error here rather than garbage further on.

const B64 = new Int16Array(128).fill(-1);
{
  const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
  for (let i = 0; i < alphabet.length; i++) B64[alphabet.charCodeAt(i)] = i;
}

export function base64ToBytes(text, file = 'payload') {
  if (typeof text !== 'string') throw new DataError(file, 'payload is not a string');
  const n = text.length;
  if (n === 0) throw new DataError(file, 'payload is empty');
  if (n % 4 !== 0) throw new DataError(file, `payload is not valid base64 (length ${n} is not a multiple of 4: truncated?)`);
  let pad = 0;
  if (text.charCodeAt(n - 1) === 61) pad = text.charCodeAt(n - 2) === 61 ? 2 : 1;
  const out = new Uint8Array((n / 4) * 3 - pad);
  let o = 0;
  for (let i = 0; i < n; i += 4) {
    const last = i + 4 === n;
    const c0 = text.charCodeAt(i), c1 = text.charCodeAt(i + 1), c2 = text.charCodeAt(i + 2), c3 = text.charCodeAt(i + 3);
    const a = c0 < 128 ? B64[c0] : -1;
    const b = c1 < 128 ? B64[c1] : -1;
    const c = last && pad === 2 ? 0 : c2 < 128 ? B64[c2] : -1;
    const d = last && pad >= 1 ? 0 : c3 < 128 ? B64[c3] : -1;
    if ((a | b | c | d) < 0) {
      let bad = i;
      for (const [k, ch] of [[0, c0], [1, c1], [2, c2], [3, c3]]) {
        if (!(ch < 128 && B64[ch] >= 0)) { bad = i + k; break; }
      }
      throw new DataError(file, `payload is not valid base64 (bad character at offset ${bad})`);
    }
    const v = (a << 18) | (b << 12) | (c << 6) | d;
    out[o++] = (v >> 16) & 255;
    if (!(last && pad === 2)) out[o++] = (v >> 8) & 255;
    if (!(last && pad >= 1)) out[o++] = v & 255;
  }
  return out;
}

// gzip (RFC 1952) → bytes, with the platform's DecompressionStream (browser, node >= 18).
export async function gunzip(bytes, file = 'payload') {
  if (!(bytes instanceof Uint8Array)) throw new DataError(file, 'payload is not bytes');
  if (bytes.length < 18 || bytes[0] !== 0x1f || bytes[1] !== 0x8b || bytes[2] !== 8) {
    throw new DataError(file, 'payload is not gzip data');
  }
  if (typeof DecompressionStream !== 'function') {
    throw new DataError(file, 'this browser has no DecompressionStream: use a recent Chrome, Firefox or Safari');
  }
  try {
    // Read the chunks ourselves: Response.arrayBuffer() would hide the decompressor's message.
    const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip')).getReader();
    const chunks = [];
    let size = 0;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      size += value.length;
    }
    const out = new Uint8Array(size);
    let at = 0;
    for (const c of chunks) { out.set(c, at); at += c.length; }
    return out;
  } catch (e) {
    throw new DataError(file, `payload does not decompress (corrupt or truncated gzip: ${e && e.message ? e.message : e})`);
  }
}

// payload text → JSON object with "format": 1.
export async function decodePayload(text, file = 'payload') {
  const raw = await gunzip(base64ToBytes(text, file), file);
  let json;
  try {
    json = new TextDecoder('utf-8', { fatal: true }).decode(raw);
  } catch {
    throw new DataError(file, 'payload is not UTF-8 text');
  }
  let value;
  try {
    value = JSON.parse(json);
  } catch (e) {
    throw new DataError(file, `payload is not valid JSON (${e.message})`);
  }
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new DataError(file, 'payload is not a JSON object');
  }
  if (value.format !== FORMAT_VERSION) {
    throw new DataError(file, `unsupported format ${JSON.stringify(value.format)} (this page reads format ${FORMAT_VERSION})`);
  }
  return value;
}

// The text of a data file, `exploreLoad("episode", 12, "H4sI...");` → {kind, id, payload}. For tools
// (node tests); the page itself runs the file as a script.
export function parseDataFile(text, file = 'data file') {
  const m = /^\s*exploreLoad\(\s*"(world|episode)"\s*,\s*(\d+)\s*,\s*"([A-Za-z0-9+/=]*)"\s*\)\s*;?\s*$/.exec(text);
  if (!m) throw new DataError(file, 'not a report data file (expected one exploreLoad("kind", id, "payload") statement)');
  return { kind: m[1], id: Number(m[2]), payload: m[3] };
}

// ---------------------------------------------------------------------------------------------------
// Delta-coded ascending index lists: first value, then differences >= 1. Every index must be < limit.

export function decodeDeltas(list, limit, file = 'data', what = 'list') {
  if (!Array.isArray(list)) throw new DataError(file, `${what} is not an array`);
  const out = new Int32Array(list.length);
  let v = -1;
  for (let i = 0; i < list.length; i++) {
    const d = list[i];
    if (!Number.isInteger(d)) throw new DataError(file, `${what}[${i}] is not an integer`);
    if (i === 0) {
      if (d < 0) throw new DataError(file, `${what} starts at a negative index (${d})`);
      v = d;
    } else {
      if (d < 1) throw new DataError(file, `${what} is not ascending (difference ${d} at position ${i})`);
      v += d;
    }
    if (v >= limit) throw new DataError(file, `${what} runs out of range (index ${v} at position ${i}, limit ${limit})`);
    out[i] = v;
  }
  return out;
}

// Run-length code [state, count, state, count, ...] → Uint8Array of n cells (states 0, 1, 2).
export function decodeRLE(runs, n, file = 'world', what = 'cells') {
  if (!Array.isArray(runs)) throw new DataError(file, `${what} is not an array`);
  if (runs.length % 2 !== 0) throw new DataError(file, `${what} has an odd length (${runs.length}): runs come in (state, count) pairs`);
  if (!Number.isInteger(n) || n < 0) throw new DataError(file, `bad cell count ${n}`);
  const out = new Uint8Array(n);
  let at = 0;
  for (let i = 0; i < runs.length; i += 2) {
    const state = runs[i], count = runs[i + 1];
    if (state !== 0 && state !== 1 && state !== 2) throw new DataError(file, `${what}: bad state ${JSON.stringify(state)} in run ${i / 2}`);
    if (!Number.isInteger(count) || count < 0) throw new DataError(file, `${what}: bad count ${JSON.stringify(count)} in run ${i / 2}`);
    if (at + count > n) throw new DataError(file, `${what}: the runs cover more than the ${n} cells of the world`);
    if (state !== 0) out.fill(state, at, at + count);
    at += count;
  }
  if (at !== n) throw new DataError(file, `${what}: the runs cover ${at} cells, the world has ${n}`);
  return out;
}
