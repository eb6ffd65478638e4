import test from 'node:test';
import assert from 'node:assert/strict';
import { gzipSync } from 'node:zlib';
import { base64ToBytes, gunzip, decodePayload, parseDataFile, decodeDeltas, decodeRLE, DataError } from '../src/decode.js';
import { encodeDeltas, encodeRLE, encodePayload, dataFileText, fillTemplate } from './encode.mjs';

const FILE = 'report/episodes/000007.js';
// An error that is a DataError naming FILE and matching `re`.
const named = (re) => (e) => e instanceof DataError && e.message.startsWith(FILE + ':') && re.test(e.message);

test('base64 decodes every length like Buffer', () => {
  for (let n = 1; n < 70; n++) {
    const bytes = Buffer.from(Array.from({ length: n }, (_, i) => (i * 37 + n * 11) & 255));
    assert.deepEqual(Buffer.from(base64ToBytes(bytes.toString('base64'), FILE)), bytes);
  }
});

test('base64: truncated, bad characters, empty → errors naming the file', () => {
  const text = Buffer.from('hello world, hello explore').toString('base64');
  assert.throws(() => base64ToBytes(text.slice(0, text.length - 1), FILE), named(/multiple of 4/));
  assert.throws(() => base64ToBytes(text.slice(0, 5), FILE), named(/truncated/));
  assert.throws(() => base64ToBytes('ab$d' + text.slice(4), FILE), named(/bad character at offset 2/));
  assert.throws(() => base64ToBytes('', FILE), named(/empty/));
  assert.throws(() => base64ToBytes('ab=d', FILE), named(/bad character/));
  assert.throws(() => base64ToBytes(42, FILE), named(/not a string/));
});

test('payload round trip (gzip made by node zlib)', async () => {
  const obj = { format: 1, id: 7, text: 'héllo <wörld> ✓', list: [1, 2, 3], nested: { a: null, b: 0.125 } };
  assert.deepEqual(await decodePayload(encodePayload(obj), FILE), obj);
  const big = { format: 1, cells: Array.from({ length: 50000 }, (_, i) => i % 7) };
  assert.deepEqual(await decodePayload(encodePayload(big), FILE), big);
});

test('payload: not gzip, truncated gzip, doctored byte → errors naming the file', async () => {
  await assert.rejects(decodePayload(Buffer.from('{"format": 1, "id": 7} plain text').toString('base64'), FILE), named(/not gzip/));
  const gz = gzipSync(Buffer.from(JSON.stringify({ format: 1, id: 7, pad: 'x'.repeat(500) })));
  await assert.rejects(decodePayload(gz.subarray(0, gz.length - 9).toString('base64'), FILE), named(/does not decompress/));
  await assert.rejects(decodePayload(gz.subarray(0, 20).toString('base64'), FILE), named(/does not decompress/));
  const bad = Buffer.from(gz);
  bad[bad.length - 6] ^= 0x40;     // CRC32
  await assert.rejects(decodePayload(bad.toString('base64'), FILE), named(/does not decompress/));
  const mid = Buffer.from(gz);
  mid[Math.floor(mid.length / 2)] ^= 0x01;
  await assert.rejects(decodePayload(mid.toString('base64'), FILE), named(/does not decompress|not valid JSON|not UTF-8/));
  await assert.rejects(gunzip(new Uint8Array([1, 2, 3]), FILE), named(/not gzip/));
});

test('payload: not JSON, not an object, wrong format → errors naming the file', async () => {
  const b64 = (s) => gzipSync(Buffer.from(s)).toString('base64');
  await assert.rejects(decodePayload(b64('{"format": 1,'), FILE), named(/not valid JSON/));
  await assert.rejects(decodePayload(b64('[1, 2]'), FILE), named(/not a JSON object/));
  await assert.rejects(decodePayload(b64('{"format": 2}'), FILE), named(/unsupported format 2/));
  await assert.rejects(decodePayload(b64('{"id": 1}'), FILE), named(/unsupported format/));
  await assert.rejects(decodePayload(gzipSync(Buffer.from([0x7b, 0xff, 0xfe, 0x7d])).toString('base64'), FILE), named(/not UTF-8/));
});

test('data file text parses back', () => {
  const text = dataFileText('episode', 12, { format: 1, id: 12 });
  const d = parseDataFile(text, FILE);
  assert.equal(d.kind, 'episode');
  assert.equal(d.id, 12);
  assert.throws(() => parseDataFile(text.slice(0, 30), FILE), named(/not a report data file/));
  assert.throws(() => parseDataFile('exploreLoad("movie", 1, "AAAA");', FILE), named(/not a report data file/));
});

test('delta decoding', () => {
  assert.deepEqual(Array.from(decodeDeltas([3, 1, 4, 10], 100, FILE)), [3, 4, 8, 18]);
  assert.deepEqual(Array.from(decodeDeltas([], 100, FILE)), []);
  assert.deepEqual(Array.from(decodeDeltas([0], 1, FILE)), [0]);
  const idx = [0, 5, 6, 7, 200, 9999];
  assert.deepEqual(Array.from(decodeDeltas(encodeDeltas(idx), 10000, FILE)), idx);
});

test('delta decoding: non-ascending, out of range, negative, not integers → errors naming the file', () => {
  assert.throws(() => decodeDeltas([3, 0, 1], 100, FILE, 'cells'), named(/cells is not ascending \(difference 0 at position 1\)/));
  assert.throws(() => decodeDeltas([3, 2, -1], 100, FILE), named(/not ascending/));
  assert.throws(() => decodeDeltas([98, 1, 1], 100, FILE), named(/out of range \(index 100 at position 2, limit 100\)/));
  assert.throws(() => decodeDeltas([100], 100, FILE), named(/out of range/));
  assert.throws(() => decodeDeltas([-1, 2], 100, FILE), named(/negative/));
  assert.throws(() => decodeDeltas([1, 1.5], 100, FILE), named(/not an integer/));
  assert.throws(() => decodeDeltas([1, '2'], 100, FILE), named(/not an integer/));
  assert.throws(() => decodeDeltas(null, 100, FILE), named(/not an array/));
});

test('run-length decoding', () => {
  const cells = [0, 0, 0, 1, 1, 2, 0, 1, 1, 1, 1, 0];
  assert.deepEqual(encodeRLE(cells), [0, 3, 1, 2, 2, 1, 0, 1, 1, 4, 0, 1]);
  assert.deepEqual(Array.from(decodeRLE(encodeRLE(cells), cells.length, FILE)), cells);
  assert.deepEqual(Array.from(decodeRLE([0, 0, 1, 2], 2, FILE)), [1, 1]);   // empty runs are allowed
});

test('run-length decoding: runs that do not sum to the cell count, bad pairs → errors naming the file', () => {
  assert.throws(() => decodeRLE([0, 3, 1, 2], 6, FILE), named(/cover 5 cells, the world has 6/));
  assert.throws(() => decodeRLE([0, 3, 1, 4], 6, FILE), named(/more than the 6 cells/));
  assert.throws(() => decodeRLE([0, 3, 1], 4, FILE), named(/odd length/));
  assert.throws(() => decodeRLE([3, 4], 4, FILE), named(/bad state 3/));
  assert.throws(() => decodeRLE([0, -1, 1, 5], 4, FILE), named(/bad count -1/));
  assert.throws(() => decodeRLE([0, 2.5, 1, 1.5], 4, FILE), named(/bad count 2.5/));
});

test('template filling escapes < and keeps $ patterns', () => {
  const tpl = 'a\n<script id="explore-data" type="application/json">@EXPLORE_DATA@</script>\nb';
  const out = fillTemplate(tpl, { format: 1, title: '</script><b> $& $1' });
  assert.ok(!out.includes('</script><b>'));
  assert.ok(out.includes('\\u003c/script>\\u003cb> $& $1'));
  assert.throws(() => fillTemplate('no placeholder', {}), /not once/);
});
