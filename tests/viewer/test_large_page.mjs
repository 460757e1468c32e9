// The viewer on a 10^5-voxel page with 300 robots (issue 12's second check): writes a real plan
// with the CLI — 300 SOLL-Es delivering around a prebuilt 100 x 100 x 10 block — and its page with
// `voxplan view`, opens it in headless Chromium, and reports the page's size, its load time and
// its frame time while redrawing. It checks that the page loads without errors and shows every
// voxel and robot; the times are reported, not asserted (docs/viewer.md has the figures).
// Usage: node test_large_page.mjs VOXPLAN_BINARY OUT_DIR
import { spawnSync } from 'node:child_process';
import { mkdirSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { openPage } from './browser.mjs';

const [binary, outDir] = process.argv.slice(2);
mkdirSync(outDir, { recursive: true });
const scenario = join(outDir, 'block_100x100x10.json');
const voxels = [];
for (let z = 1; z <= 10; ++z) for (let y = 0; y < 100; ++y) for (let x = 0; x < 100; ++x) voxels.push([x, y, z]);
writeFileSync(scenario, JSON.stringify({ name: 'block_100x100x10', voxels }));
const plan = join(outDir, 'block_100x100x10.deliveries.plan.json');
const html = join(outDir, 'block_100x100x10.html');
const run = (args) => {
  const r = spawnSync(binary, args, { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`voxplan ${args.join(' ')}: ${r.stderr}`);
  return r.stdout;
};
let started = Date.now();
run(['deliveries', scenario, '--robots', '300', '--tasks', '1', '--plan', plan]);
const planSeconds = (Date.now() - started) / 1000;
started = Date.now();
run(['view', scenario, plan, '-o', html]);
const viewSeconds = (Date.now() - started) / 1000;

const { browser, page, problems, loadSeconds } = await openPage(html);
let failures = 0;
try {
  const state = await page.evaluate(() => {
    const v = window.voxplanViewer;
    v.setStep(Math.floor(v.steps / 2));
    return { ready: v.ready, placed: v.placedCount(), robots: v.robotCells().length, timings: v.loadTimings };
  });
  const frames = await page.evaluate(() => window.voxplanViewer.measureFrames(4));
  console.log(`plan ${planSeconds.toFixed(1)} s, page ${viewSeconds.toFixed(1)} s, ${(statSync(html).size / 1e6).toFixed(1)} MB`);
  console.log(`load ${loadSeconds.toFixed(2)} s (${JSON.stringify(state.timings)} ms); frames ${frames.frames} in 4 s: ` +
    `mean ${frames.mean_ms.toFixed(1)} ms, p95 ${frames.p95_ms.toFixed(1)} ms, ${frames.fps.toFixed(1)} fps`);
  const ok = state.ready && state.placed === 100000 && state.robots === 300 && problems.length === 0;
  if (!ok) {
    failures += 1;
    console.log(`FAIL: ${JSON.stringify(state)} ${problems.join('; ')}`);
  }
} finally {
  await browser.close();
}
process.exit(failures ? 1 : 0);
