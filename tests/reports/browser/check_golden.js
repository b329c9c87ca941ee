#!/usr/bin/env node
// Opens a golden.html of `dvp golden check -o DIR` with a failing case (golden_fixture.py
// writes one) in Debian's Chromium (headless, playwright-core) at 1440x900 and checks:
//   - no console or page errors, every <img> loaded;
//   - each failure's baseline | actual | diff sit in one row inside the window's width;
//   - its comparison lays the actual over the baseline: the swipe slider clips the actual
//     at the slider's position (0 %: all actual, 100 %: all baseline, so the pixels on
//     screen differ) and onion skin sets its opacity instead;
//   - a screenshot is saved.
// Usage: node check_golden.js GOLDEN_DIR SCREENSHOT_DIR
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');
const { chromium } = require('playwright-core');

const [dir, shotDir] = process.argv.slice(2);
if (!dir || !shotDir) {
  console.error('usage: node check_golden.js GOLDEN_DIR SCREENSHOT_DIR');
  process.exit(2);
}
const failures = [];
const fail = (msg) => { failures.push(msg); console.error('FAIL ' + msg); };

(async () => {
  fs.mkdirSync(shotDir, { recursive: true });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'dvp-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1440, height: 900 },
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  try {
    const page = await context.newPage();
    page.on('console', (m) => { if (m.type() === 'error') fail(`console error: ${m.text()}`); });
    page.on('pageerror', (e) => fail(`page error: ${e.message}`));
    await page.goto(pathToFileURL(path.resolve(dir, 'golden.html')).href, { waitUntil: 'load' });
    const images = await page.evaluate(() => Array.from(document.images).map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 })));
    for (const i of images) if (!i.ok) fail(`image not loaded: ${i.src}`);
    const rows = await page.evaluate(() => Array.from(document.querySelectorAll('div.golden')).map((g) =>
      Array.from(g.querySelectorAll('figure')).map((f) => { const r = f.getBoundingClientRect(); return { top: Math.round(r.top), right: r.right }; })));
    if (rows.length === 0) fail('no failure with baseline | actual | diff');
    for (const figs of rows) {
      if (figs.length !== 3) fail(`a failure shows ${figs.length} images, expected 3`);
      if (new Set(figs.map((f) => f.top)).size !== 1) fail(`baseline | actual | diff are not in one row (tops ${figs.map((f) => f.top).join(', ')})`);
      const right = Math.max(...figs.map((f) => f.right));
      if (right > 1440) fail(`baseline | actual | diff reach ${Math.round(right)} px, past the 1440 px window`);
    }
    const compare = page.locator('div.compare').first();
    if (await compare.count() === 0) {
      fail('no swipe / onion-skin comparison');
    } else {
      await compare.scrollIntoViewIfNeeded();
      const stack = compare.locator('.stack');
      const set = (v) => compare.locator('input[type=range]').evaluate((s, value) => { s.value = String(value); s.dispatchEvent(new Event('input')); }, v);
      const over = () => compare.locator('img.over').evaluate((i) => ({ clip: getComputedStyle(i).clipPath, opacity: getComputedStyle(i).opacity }));
      await set(0);
      const allActual = await stack.screenshot();
      await set(100);
      const allBaseline = await stack.screenshot();
      if (Buffer.compare(allActual, allBaseline) === 0) fail('the swipe slider at 0 % and 100 % shows the same pixels');
      await set(40);
      const swipe = await over();
      if (!/inset\(0(px)? 0(px)? 0(px)? 40%\)/.test(swipe.clip) || swipe.opacity !== '1') fail(`swipe at 40 %: clip ${swipe.clip}, opacity ${swipe.opacity}`);
      await compare.locator('select').selectOption('onion');
      await set(30);
      const onion = await over();
      if (onion.clip !== 'none' || Math.abs(parseFloat(onion.opacity) - 0.3) > 1e-6) fail(`onion skin at 30 %: clip ${onion.clip}, opacity ${onion.opacity}`);
    }
    await page.screenshot({ path: path.join(shotDir, 'golden.png'), fullPage: true });
    console.log(`golden.html: ${images.length} images, ${rows.length} failures in one row each`);
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  if (failures.length > 0) {
    console.error(`${failures.length} browser check(s) failed`);
    process.exit(1);
  }
  console.log('browser checks passed');
})().catch((e) => { console.error('FAIL ' + (e && e.stack || e)); process.exit(1); });
