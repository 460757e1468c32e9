// Opens a viewer page in Debian's Chromium, headless, through playwright-core (shared by the
// browser test and the frame-time benchmark). Every request that is not file: or data: is refused
// and counted: the page must need no network.
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

// playwright-core is one of the viewer's packages (viewer/package-lock.json).
const require = createRequire(new URL('../../viewer/package.json', import.meta.url));
const { chromium } = require('playwright-core');

export async function openPage(htmlPath, { width = 1280, height = 800 } = {}) {
  const browser = await chromium.launch({
    executablePath: process.env.VOXPLAN_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--ignore-gpu-blocklist',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const page = await browser.newPage({ viewport: { width, height } });
  const problems = [];
  const external = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
    external.push(url);
    return route.abort();
  });
  const started = Date.now();
  await page.goto(pathToFileURL(htmlPath).href);
  await page.waitForFunction(() => window.voxplanViewer && (window.voxplanViewer.ready || window.voxplanViewer.error),
    null, { timeout: 120000 });
  const loadSeconds = (Date.now() - started) / 1000;
  return { browser, page, problems, external, loadSeconds };
}
