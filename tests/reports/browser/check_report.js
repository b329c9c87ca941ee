#!/usr/bin/env node
// Opens a dvp report or a dvp sweep folder (its page links to use-case pages too) in
// Debian's Chromium (/usr/bin/chromium, headless; never a downloaded browser) through
// playwright-core, from file://, and checks:
//   - no console errors or page errors, no failed requests, on index.html and one
//     use-case page;
//   - every <img> loaded (naturalWidth > 0);
//   - the <video> metadata loads, its duration matches data-duration, and a frame decodes;
//   - no script runs (no dialog opens; the test scenario is titled <script>alert(1)</script>);
//   - a screenshot of each page is saved.
// Usage: node check_report.js REPORT_DIR SCREENSHOT_DIR
// Exit 0 when every check passes, 1 otherwise (one line per failure on stderr).
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');
const { chromium } = require('playwright-core');

const [reportDir, shotDir] = process.argv.slice(2);
if (!reportDir || !shotDir) {
  console.error('usage: node check_report.js REPORT_DIR SCREENSHOT_DIR');
  process.exit(2);
}

const failures = [];
const fail = (msg) => { failures.push(msg); console.error('FAIL ' + msg); };

async function checkPage(context, file, shot) {
  const page = await context.newPage();
  const name = path.basename(file);
  page.on('console', (m) => { if (m.type() === 'error') fail(`${name}: console error: ${m.text()}`); });
  page.on('pageerror', (e) => fail(`${name}: page error: ${e.message}`));
  // A dialog means scenario text ran as a script (the test scenario's title is one).
  page.on('dialog', async (d) => { fail(`${name}: a script opened a ${d.type()} dialog: ${d.message()}`); await d.dismiss(); });
  page.on('requestfailed', (r) => {
    const why = r.failure() ? r.failure().errorText : '?';
    // Chromium cancels a media request it no longer needs (after the metadata, or when
    // the page closes): not a loading failure.
    if (r.resourceType() === 'media' && why === 'net::ERR_ABORTED') return;
    fail(`${name}: request failed: ${r.url()} (${why})`);
  });
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load' });
  const images = await page.evaluate(() =>
    Array.from(document.images).map((img) => ({ src: img.getAttribute('src'), w: img.naturalWidth, done: img.complete })));
  for (const img of images) {
    if (!(img.done && img.w > 0)) fail(`${name}: image not loaded: ${img.src}`);
  }
  console.log(`${name}: ${images.length} images loaded`);
  const video = await page.evaluate(async () => {
    const v = document.querySelector('video');
    if (!v) return null;
    const expected = parseFloat(v.dataset.duration);
    const meta = await new Promise((resolve) => {
      if (v.readyState >= 1) return resolve('ok');
      v.addEventListener('loadedmetadata', () => resolve('ok'), { once: true });
      v.addEventListener('error', () => resolve('error ' + (v.error ? v.error.code : '?')), { once: true });
      setTimeout(() => resolve('timeout'), 10000);
    });
    if (meta !== 'ok') return { meta };
    // Decode a frame: seek to the middle and wait for the frame to be presentable.
    const seeked = await new Promise((resolve) => {
      v.addEventListener('seeked', () => resolve(true), { once: true });
      setTimeout(() => resolve(false), 10000);
      v.currentTime = v.duration / 2;
    });
    return { meta, expected, duration: v.duration, width: v.videoWidth, height: v.videoHeight, seeked,
             readyState: v.readyState, src: v.currentSrc };
  });
  if (video) {
    if (video.meta !== 'ok') {
      fail(`${name}: video metadata did not load (${video.meta})`);
    } else {
      if (!(Math.abs(video.duration - video.expected) < 0.05)) {
        fail(`${name}: video duration ${video.duration} s, expected ${video.expected} s`);
      }
      if (!(video.width > 0 && video.height > 0)) fail(`${name}: video has no size`);
      if (!video.seeked || video.readyState < 2) fail(`${name}: no frame decoded after seeking (readyState ${video.readyState})`);
      console.log(`${name}: video ${path.basename(video.src)} ${video.width}x${video.height}, ${video.duration} s`);
    }
  }
  await page.screenshot({ path: shot, fullPage: true });
  console.log(`${name}: screenshot ${shot}`);
  const links = await page.evaluate(() => Array.from(document.querySelectorAll('a[href$=".html"]')).map((a) => a.getAttribute('href')));
  await page.close();
  return { links, hasVideo: !!video };
}

(async () => {
  const index = path.resolve(reportDir, 'index.html');
  if (!fs.existsSync(index)) { console.error(`no ${index}`); process.exit(1); }
  fs.mkdirSync(shotDir, { recursive: true });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'dvp-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1400, height: 900 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  try {
    const { links } = await checkPage(context, index, path.join(shotDir, 'index.png'));
    const pages = links.filter((l) => l !== 'index.html');
    if (pages.length === 0) {
      fail('index.html links to no use-case page');
    } else {
      const { hasVideo } = await checkPage(context, path.resolve(reportDir, pages[0]), path.join(shotDir, 'use-case.png'));
      if (!hasVideo) fail(`${pages[0]}: no <video>`);
    }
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
