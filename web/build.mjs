// Builds dist/report.template.html: src/report.html with the bundled, minified script (src/main.js,
// IIFE) and styles (src/style.css + uPlot's CSS) inlined. The only thing left to fill is the one line
//   <script id="explore-data" type="application/json">@EXPLORE_DATA@</script>
// which the C++ side replaces with the summary JSON (FORMAT.md).
//
//   node build.mjs [--outdir DIR]      (default: dist/ next to this file)

import { build } from 'esbuild';
import { readFile, writeFile, mkdir } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
export const PLACEHOLDER = '@EXPLORE_DATA@';
export const PLACEHOLDER_LINE = `<script id="explore-data" type="application/json">${PLACEHOLDER}</script>`;

function fail(msg) {
  console.error(`build.mjs: error: ${msg}`);
  process.exit(1);
}

function args(argv) {
  let outdir = join(here, 'dist');
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--outdir') {
      if (!argv[i + 1]) fail('--outdir needs a folder');
      outdir = resolve(argv[++i]);
    } else if (argv[i].startsWith('--outdir=')) {
      outdir = resolve(argv[i].slice('--outdir='.length));
    } else {
      fail(`unknown argument ${argv[i]} (usage: node build.mjs [--outdir DIR])`);
    }
  }
  return { outdir };
}

const count = (text, s) => text.split(s).length - 1;

async function main() {
  const { outdir } = args(process.argv.slice(2));
  const common = { bundle: true, minify: true, write: false, logLevel: 'warning', legalComments: 'none', charset: 'utf8' };
  const js = await build({
    ...common,
    entryPoints: [join(here, 'src/main.js')],
    format: 'iife',
    target: ['chrome100', 'firefox100', 'safari15.4'],
  });
  const css = await build({
    ...common,
    stdin: {
      contents: '@import "uplot/dist/uPlot.min.css";\n@import "./style.css";\n',
      resolveDir: join(here, 'src'),
      loader: 'css',
    },
    loader: { '.css': 'css' },
  });
  let script = js.outputFiles[0].text.trim();
  const style = css.outputFiles[0].text.trim();

  // Inlined code must not close its element early, and must not hold the placeholder.
  script = script.replace(/<\/(script)/gi, '<\\/$1');
  if (script.includes('<!--')) fail('the script contains "<!--", which would change how the HTML parser reads it');
  if (/<\/style/i.test(style)) fail('the CSS contains "</style"');
  if (script.includes(PLACEHOLDER) || style.includes(PLACEHOLDER)) fail(`the bundle contains the placeholder ${PLACEHOLDER}`);
  if (/https?:\/\/(?!www\.w3\.org\/)/.test(style)) fail('the CSS refers to an external URL');

  const skeleton = await readFile(join(here, 'src/report.html'), 'utf8');
  for (const marker of ['/*@STYLE@*/', '/*@SCRIPT@*/']) {
    if (count(skeleton, marker) !== 1) fail(`src/report.html must contain ${marker} exactly once`);
  }
  if (count(skeleton, PLACEHOLDER_LINE) !== 1) fail('src/report.html must contain the placeholder line exactly once');
  const html = skeleton
    .replace('/*@STYLE@*/', () => style)
    .replace('/*@SCRIPT@*/', () => script);

  if (count(html, PLACEHOLDER) !== 1) fail(`the template contains ${PLACEHOLDER} ${count(html, PLACEHOLDER)} times, not once`);
  if (count(html, PLACEHOLDER_LINE) !== 1) fail('the template does not contain the placeholder line exactly once');
  if (html.split('\n').filter((l) => l.includes(PLACEHOLDER)).some((l) => l.trim() !== PLACEHOLDER_LINE)) {
    fail('the placeholder is not alone on its line');
  }
  if (/<(script|link|img|iframe)[^>]+(src|href)\s*=\s*["']?(https?:)?\/\//i.test(html)) fail('the template refers to an external URL');

  await mkdir(outdir, { recursive: true });
  const out = join(outdir, 'report.template.html');
  await writeFile(out, html);
  const kb = (n) => (n / 1024).toFixed(1);
  console.log(`wrote ${out} (${kb(Buffer.byteLength(html))} KB: script ${kb(Buffer.byteLength(script))} KB, style ${kb(Buffer.byteLength(style))} KB)`);
}

main().catch((e) => fail(e && e.message ? e.message : String(e)));
