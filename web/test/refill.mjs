// Rewrites REPORT_DIR/report.html with the current template (dist/report.template.html or --template
// FILE), keeping the summary inlined in it: try page changes on a real run without re-running it.
//
//   node test/refill.mjs REPORT_DIR [--template FILE] [--out FILE]

import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { fillTemplate } from './encode.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const argv = process.argv.slice(2);
let dir = null, template = join(here, '..', 'dist', 'report.template.html'), out = null;
for (let i = 0; i < argv.length; i++) {
  if (argv[i] === '--template') template = argv[++i];
  else if (argv[i] === '--out') out = argv[++i];
  else if (!dir) dir = argv[i];
  else { console.error(`refill.mjs: unexpected argument ${argv[i]}`); process.exit(2); }
}
if (!dir) { console.error('usage: node test/refill.mjs REPORT_DIR [--template FILE] [--out FILE]'); process.exit(2); }
const page = join(resolve(dir), 'report.html');
const html = readFileSync(page, 'utf8');
const m = /<script id="explore-data" type="application\/json">([\s\S]*?)<\/script>/.exec(html);
if (!m) { console.error(`refill.mjs: ${page} has no script#explore-data`); process.exit(1); }
const summary = JSON.parse(m[1]);
writeFileSync(out ? resolve(out) : page, fillTemplate(readFileSync(template, 'utf8'), summary));
console.log(`refilled ${out || page} from ${template}`);
