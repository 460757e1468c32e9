// Builds the viewer page: bundles src/main.js (three.js and all) with esbuild into one script and
// inlines it into index.html, giving one HTML file that needs no server and no network. The CLI
// (voxplan plan --html, voxplan view) fills in the plan view. Usage: node build.mjs --out FILE
import { build } from 'esbuild';
import { readFile, writeFile, mkdir } from 'node:fs/promises';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const at = process.argv.indexOf('--out');
const out = resolve(at > 0 ? process.argv[at + 1] : resolve(here, 'dist', 'index.html'));

const bundle = await build({
  entryPoints: [resolve(here, 'src', 'main.js')],
  bundle: true,
  format: 'iife',
  minify: true,
  target: ['es2020'],
  write: false,
  legalComments: 'eof',
  logLevel: 'warning',
});
// Inside an inline <script>, "</script" would end the element: escape it (only strings, regular
// expressions and comments can hold it, and "<\/" means "</" in each).
const script = bundle.outputFiles[0].text.replace(/<\/script/gi, '<\\/script');
const page = await readFile(resolve(here, 'index.html'), 'utf8');
const marker = '/*VOXPLAN_VIEWER_SCRIPT*/';
if (!page.includes(marker)) throw new Error('index.html has no ' + marker);
if (script.includes('/*VOXPLAN_PLAN_VIEW*/')) throw new Error('the script holds the plan view marker');
await mkdir(dirname(out), { recursive: true });
await writeFile(out, page.replace(marker, () => script));
console.log(`viewer: wrote ${out} (${(script.length / 1024).toFixed(0)} KiB of script)`);
