// A picture of a build, made by the viewer itself: opens a page written by `voxplan plan --html`
// (or `voxplan view`) in headless Chromium, shows a step, and saves the viewer's own PNG export
// (its "Save PNG" button: the 3D view only) and, with --page, a screenshot of the whole page.
// Usage: node scripts/viewer_picture.mjs PAGE.html OUT.png [--at FRACTION] [--colour node|team|step|level]
//        [--page PAGE_SHOT.png] [--size WxH]
import { writeFileSync } from 'node:fs';
import { openPage } from '../tests/viewer/browser.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 ? args.splice(at, 2)[1] : fallback;
};
const at = Number(option('--at', '0.5'));
const colour = option('--colour', '');
const pageShot = option('--page', '');
const [width, height] = option('--size', '1280x800').split('x').map(Number);
const [html, out] = args;
const { browser, page, problems } = await openPage(html, { width, height });
try {
  const step = await page.evaluate(([fraction, by]) => {
    const v = window.voxplanViewer;
    if (by) {
      document.getElementById('colour-by').value = by;
      document.getElementById('colour-by').dispatchEvent(new Event('change'));
    }
    return v.setStep(Math.round(v.steps * fraction));
  }, [at, colour]);
  const png = await page.evaluate(() => window.voxplanViewer.pngDataURL());
  writeFileSync(out, Buffer.from(png.split(',')[1], 'base64'));
  if (pageShot) await page.screenshot({ path: pageShot });
  if (problems.length) throw new Error(problems.join('; '));
  console.log(`${out}: step ${step}`);
} finally {
  await browser.close();
}
