// Encoders for FORMAT.md (the inverse of src/decode.js), for the unit tests and the fixture.

import { gzipSync } from 'node:zlib';

// Ascending indices → delta code (first value, then differences).
export function encodeDeltas(indices) {
  const out = [];
  let prev = null;
  for (const v of indices) {
    out.push(prev === null ? v : v - prev);
    prev = v;
  }
  return out;
}

// Cell states → run-length code [state, count, ...].
export function encodeRLE(cells) {
  const out = [];
  let i = 0;
  while (i < cells.length) {
    let j = i;
    while (j < cells.length && cells[j] === cells[i]) j++;
    out.push(cells[i], j - i);
    i = j;
  }
  return out;
}

// Object → payload text: base64 of the gzip of the JSON.
export function encodePayload(obj) {
  return gzipSync(Buffer.from(JSON.stringify(obj), 'utf8')).toString('base64');
}

// The text of a data file.
export function dataFileText(kind, id, obj) {
  return `exploreLoad(${JSON.stringify(kind)}, ${id}, ${JSON.stringify(encodePayload(obj))});\n`;
}

// Round to `digits` significant digits (FORMAT.md: 6 for rewards, costs and coordinates; 4 for scores).
export const sig = (v, digits = 6) => (v === 0 || !Number.isFinite(v) ? v : Number(v.toPrecision(digits)));

// Fill the report template with a summary: every "<" in the JSON becomes \u003c.
export const PLACEHOLDER = '@EXPLORE_DATA@';
export function fillTemplate(template, summary) {
  const n = template.split(PLACEHOLDER).length - 1;
  if (n !== 1) throw new Error(`the template holds the placeholder ${n} times, not once`);
  const json = JSON.stringify(summary).replace(/</g, '\\u003c');
  return template.replace(PLACEHOLDER, () => json);
}
