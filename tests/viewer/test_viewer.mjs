// The viewer in a real browser (issue 12): writes a page with `voxplan plan --html` for a real plan,
// opens it from file:// in headless Chromium and checks, through window.voxplanViewer, that at steps
// 0, T/2 and T the voxels shown are those the plan JSON places by then, that every robot stands
// where the plan JSON says at one step, that nothing went to the network and nothing was logged as
// an error; saves a screenshot and the viewer's own PNG export.
// Usage: node test_viewer.mjs VOXPLAN_BINARY SCENARIO OUT_DIR
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync, mkdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { openPage } from './browser.mjs';

const [binary, scenario, outDir] = process.argv.slice(2);
mkdirSync(outDir, { recursive: true });
const html = join(outDir, 'viewer_test.html');
const planPath = join(outDir, 'viewer_test.plan.json');
let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
};

const cli = spawnSync(binary, ['plan', scenario, '--teams', '4', '--no-baseline', '--quiet', '--plan', planPath, '--html', html],
  { encoding: 'utf8' });
check(cli.status === 0, `voxplan plan --html exits 0 (${cli.status}; ${cli.stderr.trim()})`);
if (cli.status !== 0) process.exit(1);
console.log(`page: ${(statSync(html).size / 1e6).toFixed(2)} MB, plan JSON ${(statSync(planPath).size / 1e6).toFixed(2)} MB`);

// What the plan says, read from the plan JSON, not from the page.
const plan = JSON.parse(readFileSync(planPath, 'utf8'));
const placedBy = (t) => plan.events.filter((e) => e.type === 'place' && e.t <= t).length;
const cellsAt = (robot, t) => {
  const pose = robot.poses[Math.min(t, robot.poses.length - 1)];
  if (robot.kind !== 'soll-e') return pose.cell;
  return pose.feet.map((f) => f.cell.map((c, i) => c + f.normal[i]));
};

const { browser, page, problems, external, loadSeconds } = await openPage(html);
try {
  const state = await page.evaluate(() => ({ ready: window.voxplanViewer.ready, steps: window.voxplanViewer.steps,
    error: window.voxplanViewer.error }));
  check(state.ready === true, `the page is ready (${state.error ?? 'no error'}) after ${loadSeconds.toFixed(2)} s`);
  check(state.steps === plan.makespan, `steps ${state.steps} = the plan's makespan ${plan.makespan}`);
  const T = plan.makespan;
  for (const t of [0, Math.floor(T / 2), T]) {
    const shown = await page.evaluate((t) => { window.voxplanViewer.setStep(t); return window.voxplanViewer.placedCount(); }, t);
    check(shown === placedBy(t), `step ${t}: ${shown} voxels shown, the plan places ${placedBy(t)}`);
  }
  const t = Math.floor(T / 3);
  const cells = await page.evaluate((t) => { window.voxplanViewer.setStep(t); return window.voxplanViewer.robotCells(); }, t);
  const expected = plan.robots.map((r) => cellsAt(r, t));
  const wrong = expected.filter((e, i) => JSON.stringify(e) !== JSON.stringify(cells[i])).length;
  check(cells.length === plan.robots.length && wrong === 0,
    `step ${t}: all ${plan.robots.length} robots stand where the plan says (${wrong} differ)`);
  // Other steps too, where robots carry voxels and feet move.
  let moved = 0;
  for (const s of [1, 7, Math.floor(T / 5), Math.floor((2 * T) / 3), T]) {
    const got = await page.evaluate((s) => { window.voxplanViewer.setStep(s); return window.voxplanViewer.robotCells(); }, s);
    moved += plan.robots.filter((r, i) => JSON.stringify(cellsAt(r, s)) !== JSON.stringify(got[i])).length;
  }
  check(moved === 0, `robots at five more steps: ${moved} differ`);

  await page.evaluate((t) => window.voxplanViewer.setStep(t), Math.floor(T * 0.6));
  await page.screenshot({ path: join(outDir, 'viewer_test.png') });
  const png = await page.evaluate(() => window.voxplanViewer.pngDataURL());
  const bytes = Buffer.from(png.split(',')[1], 'base64');
  writeFileSync(join(outDir, 'viewer_test_export.png'), bytes);
  check(bytes.subarray(1, 4).toString() === 'PNG' && bytes.length > 20000, `PNG export: ${bytes.length} bytes`);
  check(external.length === 0, `no request left the page (${external.join(', ') || 'none'})`);
  check(problems.length === 0, `no console errors (${problems.join('; ') || 'none'})`);
} finally {
  await browser.close();
}
console.log(failures === 0 ? 'viewer: all checks passed' : `viewer: ${failures} checks failed`);
process.exit(failures === 0 ? 0 : 1);
