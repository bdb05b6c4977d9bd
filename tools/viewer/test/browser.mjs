// The browser test of report.html: opens the page from file:// in headless Chromium (no
// server, no network), waits for the 3D views, checks that every view drew the cloth (pixel
// statistics), that turning one view turns all of them, and that the checkerboard toggle
// repaints the cloth; saves a screenshot.
// Usage: node test/browser.mjs REPORT.html [SCREENSHOT.png]
import { chromium } from 'playwright-core';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [page_, shot] = process.argv.slice(2);
if (!page_) {
  console.error('usage: node test/browser.mjs REPORT.html [SCREENSHOT.png]');
  process.exit(2);
}
const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const browser = await chromium.launch({
  executablePath,
  args: [
    '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic',
  ],
});
let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
};
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(pathToFileURL(resolve(page_)).href);
  await page.waitForFunction(() => window.coerceViewer && 'ready' in window.coerceViewer, null, { timeout: 60000 });
  const ready = await page.evaluate(() => window.coerceViewer.ready === true || window.coerceViewer.error);
  check(ready === true, `the viewer started (${ready})`);
  if (ready !== true) throw new Error('viewer did not start');

  // per view: the fraction of pixels not background, and a small fingerprint of the image
  const stats = () =>
    page.evaluate(() =>
      window.coerceViewer.views
        .filter((v) => v.cell.style.display !== 'none')
        .map((v) => {
          const c = document.createElement('canvas');
          c.width = v.canvas.width;
          c.height = v.canvas.height;
          const g = c.getContext('2d');
          g.drawImage(v.canvas, 0, 0);
          const d = g.getImageData(0, 0, c.width, c.height).data;
          let drawn = 0, colored = 0;
          const grid = new Array(64).fill(0);
          for (let y = 0; y < c.height; y++)
            for (let x = 0; x < c.width; x++) {
              const k = 4 * (y * c.width + x);
              const r = d[k], gg = d[k + 1], b = d[k + 2];
              if (r < 250 || gg < 250 || b < 250) drawn++;
              if (Math.max(r, gg, b) - Math.min(r, gg, b) > 24) colored++;
              grid[Math.floor((8 * y) / c.height) * 8 + Math.floor((8 * x) / c.width)] += r + gg + b;
            }
          const n = c.width * c.height;
          return { label: v.label, drawn: drawn / n, colored: colored / n, grid: grid.map((s) => s / (n / 64) / 765) };
        }),
    );
  const diff = (a, b) => a.grid.reduce((s, v, i) => s + Math.abs(v - b.grid[i]), 0) / a.grid.length;
  const camera = () => page.evaluate(() => window.coerceViewer.camera.position.toArray());

  const n = (await stats()).length;
  check(n >= 3, `${n} views on the page`);

  // the cloth alone: every view covers part of its canvas
  await page.evaluate(() => window.coerceViewer.setBody(false));
  const alone = await stats();
  for (const s of alone) check(s.drawn > 0.02 && s.drawn < 0.9, `"${s.label}" drew the cloth (${(100 * s.drawn).toFixed(1)} % of its pixels)`);

  // the checkerboard repaints the cloth: many strongly coloured (blue) pixels, a changed image
  await page.evaluate(() => window.coerceViewer.setChecker(true));
  const checker = await stats();
  for (let k = 0; k < n; k++)
    check(checker[k].colored > 0.01 && diff(checker[k], alone[k]) > 0.002, `"${checker[k].label}" shows the checkerboard (${(100 * checker[k].colored).toFixed(1)} % coloured pixels)`);
  await page.evaluate(() => window.coerceViewer.setChecker(false));

  // with the body
  await page.evaluate(() => window.coerceViewer.setBody(true));
  const before = await stats();
  for (let k = 0; k < n; k++) check(before[k].drawn > alone[k].drawn, `"${before[k].label}" drew the body too (${(100 * before[k].drawn).toFixed(1)} %)`);
  if (shot) {
    await page.locator('#coerce-viewer').screenshot({ path: shot });
    console.log(`screenshot ${shot}`);
  }

  // turn one view: the camera moves and every view changes; then turn another view back
  for (const k of [0, n - 1]) {
    const c0 = await camera();
    const s0 = await stats();
    const canvas = page.locator('#coerce-viewer canvas').nth(k);
    await canvas.scrollIntoViewIfNeeded();
    const box = await canvas.boundingBox();
    const x = box.x + box.width / 2, y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(x + 12 * i, y + 2 * i);
    await page.mouse.up();
    const c1 = await camera();
    const moved = Math.hypot(c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]);
    check(moved > 0.05, `dragging view ${k} moved the shared camera by ${moved.toFixed(3)} m`);
    const s1 = await stats();
    for (let j = 0; j < n; j++) check(diff(s1[j], s0[j]) > 0.002, `dragging view ${k} turned view ${j} ("${s1[j].label}", image change ${diff(s1[j], s0[j]).toFixed(4)})`);
  }
  // another test sample: every view shows other cloth
  const nSamples = await page.evaluate(() => document.querySelectorAll('#coerce-sample option').length);
  if (nSamples > 1) {
    const s0 = await stats();
    await page.selectOption('#coerce-sample', '1');
    const s1 = await stats();
    for (let j = 0; j < n; j++) check(diff(s1[j], s0[j]) > 0.002, `test sample 1 replaced view ${j} ("${s1[j].label}")`);
  }
  const foreign = requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:') && !u.startsWith('blob:'));
  check(foreign.length === 0, `no network requests (${foreign.length}${foreign.length ? ': ' + foreign.slice(0, 3).join(', ') : ''})`);
  check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.slice(0, 3).join(' | ') : ''}`);
} catch (e) {
  console.log(`FAIL ${e.message}`);
  failures++;
} finally {
  await browser.close();
}
if (failures > 0) {
  console.error(`${failures} checks failed`);
  process.exit(1);
}
console.log('browser test passed');
