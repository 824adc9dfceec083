// A screenshot of a viewer page in headless Chromium, as the README shows it:
//   node tools/viewer/screenshot.mjs PAGE.html OUT.png [SHARE_OF_THE_PLAN]
// SHARE_OF_THE_PLAN (default 0.5) is the time shown, as a share of the
// plan's duration. It needs the build's npm packages (KLEG_VIEWER_NODE_MODULES,
// default build/tools/viewer/npm/node_modules) and /usr/bin/chromium.
import { createRequire } from 'node:module';
import path from 'node:path';

const [page, out, share = '0.5'] = process.argv.slice(2);
if (!page || !out) {
  console.error('usage: node tools/viewer/screenshot.mjs PAGE.html OUT.png [SHARE_OF_THE_PLAN]');
  process.exit(2);
}
const modules = process.env.KLEG_VIEWER_NODE_MODULES || 'build/tools/viewer/npm/node_modules';
const { chromium } = createRequire(path.resolve(modules, 'index.js'))('playwright-core');
const browser = await chromium.launch({
  executablePath: process.env.KLEG_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader-webgl', '--enable-unsafe-swiftshader'],
});
try {
  const tab = await browser.newPage({ viewport: { width: 1200, height: 720 } });
  await tab.goto(`file://${path.resolve(page)}`);
  await tab.waitForFunction(() => window.klegViewer !== undefined);
  await tab.evaluate((s) => klegViewer.setTime(klegViewer.start + s * (klegViewer.end - klegViewer.start)), Number(share));
  await tab.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  await tab.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
}
