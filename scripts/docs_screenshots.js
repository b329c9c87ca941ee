// Draws the docs' screenshots of a report in headless Chromium at 1440x900, the window
// the browser tests check pages in: docs/report-index.png (the index) and
// docs/report-use-case.png (Fig. 4's page, its first screen). Run by
// scripts/docs_screenshots.sh, which makes the report first.
const path = require('path');
const { chromium } = require(path.join(__dirname, '../tests/reports/browser/node_modules/playwright-core'));

(async () => {
  const [report, docs] = process.argv.slice(2);
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true });
  const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  for (const [file, shot] of [['index.html', 'report-index.png'], ['fig4_five_mevs.html', 'report-use-case.png']]) {
    await page.goto('file://' + path.resolve(report, file));
    await page.waitForLoadState('load');
    // The first frame of every video, so the picture does not depend on when it was taken.
    await page.evaluate(() => Promise.all(Array.from(document.querySelectorAll('video')).map((v) =>
      new Promise((done) => { if (v.readyState >= 2) done(); else v.addEventListener('loadeddata', done, { once: true }); setTimeout(done, 5000); }))));
    await page.screenshot({ path: path.join(docs, shot) });
  }
  await browser.close();
})().catch((e) => { console.error(`docs_screenshots: ${e.message}`); process.exit(1); });
