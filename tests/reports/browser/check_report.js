#!/usr/bin/env node
// Opens a dvp report or a dvp sweep folder (its page links to use-case pages too) in
// Debian's Chromium (/usr/bin/chromium, headless; never a downloaded browser) through
// playwright-core, from file://, and checks:
//   - no console errors or page errors, no failed requests, on index.html and one
//     use-case page;
//   - every <img> loaded (naturalWidth > 0);
//   - the <video> metadata loads, its duration matches data-duration, and a frame decodes;
//   - no script runs (no dialog opens; the test scenario is titled <script>alert(1)</script>);
//   - on a use-case page with a step scrubber: moving the slider seeks every
//     video to that step (currentTime), changes the pixels of the video on screen and the
//     step table; the arrow keys step; with a non-cooperative run beside it, the outcome
//     table has both columns and the second video loads and follows the slider;
//   - a screenshot of each page is saved (and of a use-case page's first screen, its
//     video frame after scrubbing).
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
  // Every id once on the page (inline SVGs bring their own: glyphs, clips).
  const twice = await page.evaluate(() => {
    const seen = new Set(), out = [];
    for (const e of document.querySelectorAll('[id]')) { if (seen.has(e.id)) out.push(e.id); seen.add(e.id); }
    return out;
  });
  if (twice.length > 0) fail(`${name}: ids used more than once: ${twice.slice(0, 5).join(', ')}`);
  if (video) {
    // The first screen shows the video and its slider, before any scrolling.
    const fold = await page.evaluate(() => ['#video', '#scrub'].map((sel) => {
      const e = document.querySelector(sel);
      if (!e) return `${sel} missing`;
      const r = e.getBoundingClientRect();
      return r.top >= 0 && r.bottom <= window.innerHeight ? '' : `${sel} spans ${Math.round(r.top)}..${Math.round(r.bottom)} px`;
    }).filter((s) => s));
    if (fold.length > 0) fail(`${name}: not on the first screen at ${page.viewportSize().width}x${page.viewportSize().height}: ${fold.join('; ')}`);
    if (await page.$('#scrub')) await checkScrubber(page, name, shot);
    else fail(`${name}: a use-case page without a step scrubber`);
  }
  await page.screenshot({ path: shot, fullPage: true });
  console.log(`${name}: screenshot ${shot}`);
  const links = await page.evaluate(() => Array.from(document.querySelectorAll('a[href$=".html"]')).map((a) => a.getAttribute('href')));
  await page.close();
  return { links, hasVideo: !!video };
}

async function checkScrubber(page, name, shot) {
  const state = () => page.evaluate(() => ({
    step: parseInt(document.getElementById('scrub').value, 10),
    max: parseInt(document.getElementById('scrub').max, 10),
    fps: parseFloat(document.getElementById('scrub').dataset.fps),
    label: document.getElementById('scrub-label').textContent,
    table: document.querySelector('#step-table tbody').textContent,
    rows: document.querySelectorAll('#step-table tbody tr').length,
    times: Array.from(document.querySelectorAll('video.scrub')).map((v) => v.currentTime),
  }));
  // Every video has its metadata and a frame before the slider moves.
  await page.evaluate(() => Promise.all(Array.from(document.querySelectorAll('video.scrub')).map((v) =>
    new Promise((resolve) => {
      if (v.readyState >= 2) return resolve();
      v.addEventListener('loadeddata', resolve, { once: true });
      setTimeout(resolve, 10000);
    }))));
  const seekTo = (k) => page.evaluate((step) => Promise.all(Array.from(document.querySelectorAll('video.scrub')).map((v) =>
    new Promise((resolve) => {
      v.addEventListener('seeked', () => resolve(true), { once: true });
      setTimeout(() => resolve(false), 10000);
      const s = document.getElementById('scrub');
      if (v === document.querySelector('video.scrub')) { s.value = String(step); s.dispatchEvent(new Event('input')); }
    }))), k);
  const before = await state();
  const pixels0 = await page.locator('#video').screenshot();
  if (before.rows === 0) fail(`${name}: the step table is empty at step 0`);
  const target = Math.floor(before.max * 0.6);
  const seeked = await seekTo(target);
  if (!seeked.every((x) => x)) fail(`${name}: not every video seeked after moving the slider (${seeked})`);
  await page.waitForTimeout(300);
  const after = await state();
  const pixels1 = await page.locator('#video').screenshot();
  if (after.step !== target) fail(`${name}: slider at ${after.step}, expected ${target}`);
  for (const t of after.times) {
    if (!(Math.abs(t - (target + 0.5) / after.fps) < 1e-3)) fail(`${name}: a video is at ${t} s, expected step ${target}`);
  }
  if (after.table === before.table) fail(`${name}: the step table did not change with the slider`);
  if (after.label === before.label) fail(`${name}: the step label did not change with the slider`);
  if (Buffer.compare(pixels0, pixels1) === 0) fail(`${name}: the video shows the same pixels at step 0 and step ${target}`);
  await page.locator('#scrub').focus();
  await page.keyboard.press('ArrowLeft');
  const left = await state();
  if (left.step !== target - 1) fail(`${name}: ArrowLeft moved the slider to ${left.step}, expected ${target - 1}`);
  if (left.table === after.table) fail(`${name}: the step table did not change with ArrowLeft`);
  await page.locator('#scrub').focus();
  await page.keyboard.press('ArrowRight');
  if ((await state()).step !== target) fail(`${name}: ArrowRight did not step back to ${target}`);
  const side = await page.evaluate(async () => {
    const v = document.getElementById('video-nc');
    if (v && v.readyState < 2) {  // still seeking after the arrow keys
      await new Promise((resolve) => { v.addEventListener('seeked', resolve, { once: true }); setTimeout(resolve, 10000); });
    }
    return { nc: !!v, ncReady: v ? v.readyState : -1,
             heads: Array.from(document.querySelectorAll('#outcome thead th')).map((th) => th.textContent) };
  });
  if (side.nc) {
    if (side.heads.length !== 3) fail(`${name}: the outcome table has ${side.heads.length} columns, expected 3`);
    if (side.ncReady < 2) fail(`${name}: the non-cooperative video has no frame (readyState ${side.ncReady})`);
  }
  await page.locator('#video').screenshot({ path: shot.replace(/\.png$/, '-frame.png') });
  // What a reader sees first (the picture of docs/reports.md): the scrubber and its table.
  await page.evaluate(() => Array.from(document.querySelectorAll('h2')).find((h) => h.textContent === 'Step by step').scrollIntoView());
  await page.screenshot({ path: shot.replace(/\.png$/, '-top.png') });
  console.log(`${name}: scrubber step 0 -> ${target} (${after.label}), ${after.rows} table rows, ` +
              `${after.times.length} videos seeked${side.nc ? ', non-cooperative run beside it' : ''}`);
}

(async () => {
  const index = path.resolve(reportDir, 'index.html');
  if (!fs.existsSync(index)) { console.error(`no ${index}`); process.exit(1); }
  fs.mkdirSync(shotDir, { recursive: true });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'dvp-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1440, height: 900 },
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
