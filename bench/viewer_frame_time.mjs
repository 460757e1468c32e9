// The viewer's load time and frame time on a page (issue 12's figure: a 10^5-voxel page should load
// in under 5 s and draw at 30 frames per second or more in headless Chromium on this machine). It
// opens each page from file:// in Debian's Chromium (SwiftShader's software WebGL: no GPU here),
// shows the last step, and redraws every frame for a few seconds with the camera turning.
// Usage: node bench/viewer_frame_time.mjs PAGE.html [PAGE.html ...] [--seconds S]
// Prints one CSV row per page: page, bytes, voxels, robots, load_s, frames, mean_ms, p95_ms, fps.
import { statSync } from 'node:fs';
import { basename } from 'node:path';
import { openPage } from '../tests/viewer/browser.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--seconds');
const seconds = at >= 0 ? Number(args.splice(at, 2)[1]) : 5;
console.log('page,bytes,voxels,robots,load_s,frames,mean_ms,p95_ms,fps');
for (const page of args) {
  const { browser, page: tab, problems, loadSeconds } = await openPage(page);
  try {
    const info = await tab.evaluate(() => {
      const v = window.voxplanViewer;
      v.setStep(v.steps);
      return { voxels: v.plan.voxelCount, robots: v.plan.robots.length, ready: v.ready };
    });
    const f = await tab.evaluate((s) => window.voxplanViewer.measureFrames(s), seconds);
    if (!info.ready || problems.length) console.error(`${page}: ${problems.join('; ')}`);
    console.log([basename(page), statSync(page).size, info.voxels, info.robots, loadSeconds.toFixed(2), f.frames,
      f.mean_ms.toFixed(1), f.p95_ms.toFixed(1), f.fps.toFixed(1)].join(','));
  } finally {
    await browser.close();
  }
}
