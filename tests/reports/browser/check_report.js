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
//     table has both columns and the second video loads and follows the slider, and
//     the two side-by-side videos have one frame size and show at one size;
//   - every plot's cursor sits at the slider's step; over a plot, the step under the
//     pointer and each series' value there show; a click moves the slider to that step;
//   - the acceptance criteria table holds as many rows (and passes) as the outcome
//     table's count says;
//   - every table.sortable sorts by a numeric column on a click on its header (numbers
//     by value), the other way on a second click, and its filter box keeps only the
//     rows holding its text;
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
    // The outcome starts on the first screen too, beside the state at the step.
    const beside = await page.evaluate(() => {
      const o = document.querySelector('#outcome'), t = document.querySelector('#step-table');
      if (!o || !t) return 'the outcome or the step table is missing';
      const a = o.getBoundingClientRect(), b = t.getBoundingClientRect();
      if (a.top >= window.innerHeight - 60) return `the outcome starts at ${Math.round(a.top)} px, below the first screen`;
      if (a.left < b.right || Math.abs(a.top - b.top) > 5) return `the outcome (${Math.round(a.left)},${Math.round(a.top)}) is not beside the step table (right ${Math.round(b.right)}, top ${Math.round(b.top)})`;
      return '';
    });
    if (beside) fail(`${name}: ${beside}`);
    if (await page.$('#scrub')) await checkScrubber(page, name, shot);
    else fail(`${name}: a use-case page without a step scrubber`);
  }
  // The acceptance criteria: the outcome table's count matches the criteria's rows.
  const criteria = await page.evaluate(() => {
    const row = Array.from(document.querySelectorAll('#outcome th')).find((th) => th.textContent === 'acceptance criteria');
    if (!row) return null;
    const m = /(\d+) of (\d+) pass/.exec(row.nextElementSibling.textContent);
    const rows = Array.from(document.querySelectorAll('#criteria tbody tr'));
    return { passed: m ? +m[1] : -1, total: m ? +m[2] : -1, rows: rows.length,
             passes: rows.filter((r) => r.cells[0].textContent === 'pass').length };
  });
  if (criteria) {
    if (criteria.rows !== criteria.total || criteria.passes !== criteria.passed) {
      fail(`${name}: outcome says ${criteria.passed} of ${criteria.total} criteria pass, the criteria table has ${criteria.passes} of ${criteria.rows}`);
    }
    console.log(`${name}: ${criteria.passed} of ${criteria.total} acceptance criteria pass`);
  }
  // After the first-screen checks: clicking headers scrolls the page.
  await checkSortable(page, name);
  await page.screenshot({ path: shot, fullPage: true });
  console.log(`${name}: screenshot ${shot}`);
  const links = await page.evaluate(() => Array.from(document.querySelectorAll('a[href$=".html"]')).map((a) => a.getAttribute('href')));
  await page.close();
  return { links, hasVideo: !!video };
}

// Each sortable table with two rows or more: a click on the header of its column with the
// most distinct numbers sorts by value, a second the other way; its filter box filters.
async function checkSortable(page, name) {
  const tables = await page.evaluate(() => Array.from(document.querySelectorAll('table.sortable')).map((t, i) => {
    t.dataset.check = String(i);
    return i;
  }));
  let sorted = 0;
  for (const i of tables) {
    const table = `table.sortable[data-check="${i}"]`;
    const pick = await page.evaluate((sel) => {
      const t = document.querySelector(sel);
      const head = Array.from(t.rows).find((r) => r.cells.length && Array.from(r.cells).every((c) => c.tagName === 'TH'));
      if (!head) return { error: 'no header row' };
      const rows = Array.from(t.rows).filter((r) => r.rowIndex > head.rowIndex && r.parentNode !== t.tHead);
      if (rows.length < 2) return { skip: true };
      let best = -1, bestCount = 1;
      for (let c = 0; c < head.cells.length; ++c) {
        const vals = rows.map((r) => (r.cells[c] ? r.cells[c].textContent.trim() : ''));
        if (!vals.every((v) => /^-?\d/.test(v))) continue;
        const distinct = new Set(vals.map((v) => parseFloat(v))).size;
        if (distinct > bestCount) { best = c; bestCount = distinct; }
      }
      return { col: best, rows: rows.length, first: rows[0].cells[0].textContent.trim() };
    }, table);
    if (pick.error) { fail(`${name}: ${table}: ${pick.error}`); continue; }
    if (pick.skip) continue;
    const column = () => page.evaluate(({ sel, col }) => {
      const t = document.querySelector(sel);
      const head = Array.from(t.rows).find((r) => Array.from(r.cells).every((c) => c.tagName === 'TH'));
      return Array.from(t.rows).filter((r) => r.rowIndex > head.rowIndex && r.parentNode !== t.tHead && !r.hidden)
        .map((r) => parseFloat(r.cells[col].textContent.trim()));
    }, { sel: table, col: pick.col });
    const header = page.locator(`${table} th`).nth(pick.col);
    if (pick.col >= 0) {
      await header.click();
      const up = await column();
      if (!up.every((v, k) => k === 0 || up[k - 1] <= v)) fail(`${name}: ${table}: not in ascending numeric order after a click: ${up.join(' ')}`);
      await header.click();
      const down = await column();
      if (!down.every((v, k) => k === 0 || down[k - 1] >= v)) fail(`${name}: ${table}: not in descending numeric order after a second click: ${down.join(' ')}`);
      ++sorted;
    }
    const filter = await page.evaluate(({ sel, text }) => {
      const t = document.querySelector(sel);
      const box = t.previousElementSibling;
      if (!box || !box.classList.contains('filter')) return { error: 'no filter box before the table' };
      box.value = text;
      box.dispatchEvent(new Event('input'));
      const shown = Array.from(t.querySelectorAll('tr')).filter((r) => !r.hidden && r.cells[0].tagName === 'TD');
      const wrong = shown.filter((r) => r.textContent.toLowerCase().indexOf(text.toLowerCase()) < 0).length;
      box.value = '';
      box.dispatchEvent(new Event('input'));
      const all = Array.from(t.querySelectorAll('tr')).filter((r) => !r.hidden && r.cells[0].tagName === 'TD').length;
      return { shown: shown.length, wrong, all };
    }, { sel: table, text: pick.first });
    if (filter.error) fail(`${name}: ${table}: ${filter.error}`);
    else if (filter.shown === 0 || filter.wrong > 0 || filter.all !== pick.rows) {
      fail(`${name}: ${table}: filtering by "${pick.first}" showed ${filter.shown} rows (${filter.wrong} without it), ${filter.all} of ${pick.rows} after clearing`);
    }
  }
  console.log(`${name}: ${tables.length} sortable tables, ${sorted} sorted by a numeric column`);
}

// Every plot's cursor at the slider's step k (its time t): left edge of the cursor at
// data-left + (t - x0) / (x1 - x0) * data-width percent of the plot's picture.
async function plotCursors(page, k) {
  return page.evaluate((step) => {
    const data = JSON.parse(document.getElementById('step-data').textContent);
    const t = data.steps[step][0];
    return Array.from(document.querySelectorAll('figure.plot[data-x0]')).map((f) => {
      const img = f.querySelector('img').getBoundingClientRect();
      const c = f.querySelector('.cursor').getBoundingClientRect();
      const d = f.dataset;
      const want = img.left + (parseFloat(d.left) + (t - parseFloat(d.x0)) / (parseFloat(d.x1) - parseFloat(d.x0)) * parseFloat(d.width)) / 100 * img.width;
      return { got: c.left, want, height: c.height, src: f.querySelector('img').getAttribute('src') };
    });
  }, k);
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
  if (side.nc) {
    // Side by side: one frame size, shown at one size, so the two compare by eye.
    const sizes = await page.evaluate(() => ['video-dvp', 'video-nc'].map((id) => {
      const v = document.getElementById(id), r = v.getBoundingClientRect();
      return { frame: `${v.videoWidth}x${v.videoHeight}`, shown: `${Math.round(r.width)}x${Math.round(r.height)}`, top: Math.round(r.top) };
    }));
    if (sizes[0].frame !== sizes[1].frame) fail(`${name}: side-by-side videos have frames ${sizes[0].frame} and ${sizes[1].frame}`);
    if (sizes[0].shown !== sizes[1].shown || sizes[0].top !== sizes[1].top) {
      fail(`${name}: side-by-side videos show at ${sizes[0].shown} (top ${sizes[0].top}) and ${sizes[1].shown} (top ${sizes[1].top})`);
    }
  }
  // The plots' cursors follow the slider; a click on a plot moves the slider.
  const cursors = await plotCursors(page, target);
  if (cursors.length === 0) fail(`${name}: no plot with a cursor`);
  for (const c of cursors) {
    if (!(Math.abs(c.got - c.want) < 1.5 && c.height > 10)) fail(`${name}: ${c.src}: cursor at x ${c.got.toFixed(1)} px (height ${c.height}), expected ${c.want.toFixed(1)} px for step ${target}`);
  }
  if (cursors.length > 0) {
    const plot = page.locator('figure.plot[data-x0]').first();
    await plot.scrollIntoViewIfNeeded();
    const aim = await plot.evaluate((f) => {
      const r = f.getBoundingClientRect(), d = f.dataset;
      // A quarter of the way along the data window.
      const pct = parseFloat(d.left) + 0.25 * parseFloat(d.width);
      const t = parseFloat(d.x0) + 0.25 * (parseFloat(d.x1) - parseFloat(d.x0));
      const data = JSON.parse(document.getElementById('step-data').textContent);
      let best = 0;
      data.steps.forEach((s, i) => { if (Math.abs(s[0] - t) < Math.abs(data.steps[best][0] - t)) best = i; });
      return { x: pct / 100 * r.width, y: r.height / 2, step: best };
    });
    await plot.hover({ position: { x: aim.x, y: aim.y } });
    const hover = await plot.evaluate((f) => ({ text: f.querySelector('.hover').textContent, series: JSON.parse(f.dataset.values).length }));
    const lines = hover.text.split('\n');
    if (!lines[0].endsWith(`step ${aim.step}`) || lines.length !== 1 + hover.series || hover.series === 0) {
      fail(`${name}: hovering a plot at step ${aim.step} shows "${hover.text}" (${hover.series} series)`);
    }
    await plot.click({ position: { x: aim.x, y: aim.y } });
    const clicked = await state();
    if (clicked.step !== aim.step) fail(`${name}: a click on a plot moved the slider to ${clicked.step}, expected ${aim.step}`);
    const moved = await plotCursors(page, aim.step);
    for (const c of moved) {
      if (!(Math.abs(c.got - c.want) < 1.5)) fail(`${name}: ${c.src}: cursor not at step ${aim.step} after a click on a plot`);
    }
    await seekTo(target);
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
