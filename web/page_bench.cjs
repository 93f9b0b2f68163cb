// The page's frame time in headless Chromium (SwiftShader's WebGL2): a bundled scene, moving, with
// the panel closed; the intervals between the browser's animation frames, in which phong draws
// one frame each. Then the time from opening to the first frame drawn, the served page's beside
// phong.html's from file://, in turns. Usage: node web/page_bench.cjs [SCENE] [SECONDS] [TURNS],
// with PHONG_WEB_DIR as for page_test.cjs.
const { join, resolve } = require('node:path');
const { launchBrowser, serveSite } = require('./site.cjs');

const site = resolve(process.env.PHONG_WEB_DIR ?? join(__dirname, '..', 'build-web'));
const scene = process.argv[2] ?? 'tarea10';
const seconds = Number(process.argv[3] ?? 5);
const turns = Number(process.argv[4] ?? 5);

// Milliseconds from the start of the navigation to `url` to phong's first frame: the moment the
// page's title becomes 'phong: ready', taken in the page (waiting for the load event instead
// would count phong's start-up twice where it runs before that event, as in phong.html).
async function firstFrame(browser, url) {
  const page = await browser.newPage();
  await page.evaluateOnNewDocument(() => {
    const title = Object.getOwnPropertyDescriptor(Document.prototype, 'title');
    Object.defineProperty(Document.prototype, 'title', {
      configurable: true,
      get: title.get,
      set(value) {
        if (value === 'phong: ready' && window.readyAt === undefined) window.readyAt = performance.now();
        title.set.call(this, value);
      },
    });
  });
  await page.setViewport({ width: 960, height: 720 });
  await page.goto(url, { waitUntil: 'domcontentloaded' });
  await page.waitForFunction(() => document.title.startsWith('phong: '), { timeout: 120000 });
  if ((await page.title()) !== 'phong: ready') throw new Error(await page.$eval('#diagnostics', (e) => e.textContent));
  const ms = Math.round(await page.evaluate(() => window.readyAt));
  await page.close();
  return ms;
}
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

(async () => {
  const server = await serveSite(site);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 960, height: 720 });
    const start = Date.now();
    await page.goto(server.base + `index.html?scene=${scene}&size=960x720&panel=0`);
    await page.waitForFunction(() => document.title.startsWith('phong: '), { timeout: 120000 });
    if ((await page.title()) !== 'phong: ready') throw new Error(await page.$eval('#diagnostics', (e) => e.textContent));
    const ready = Date.now() - start;
    const intervals = await page.evaluate((s) => new Promise((ok) => {
      const times = [];
      const step = (t) => {
        times.push(t);
        if (t - times[0] < s * 1000) requestAnimationFrame(step);
        else ok(times.slice(1).map((x, i) => x - times[i]));
      };
      // A second first, so that start-up work is done.
      setTimeout(() => requestAnimationFrame(step), 1000);
    }), seconds);
    intervals.sort((a, b) => a - b);
    const middle = intervals[Math.floor(intervals.length / 2)];
    const mean = intervals.reduce((a, b) => a + b, 0) / intervals.length;
    console.log(`page ${scene}, 960x720, headless Chromium (SwiftShader): ready after ${ready} ms; ` +
                `${intervals.length} frames in ${seconds} s: median ${middle.toFixed(1)} ms ` +
                `(${(1000 / middle).toFixed(1)} fps), mean ${mean.toFixed(1)} ms, fastest ${intervals[0].toFixed(1)} ms`);
    await page.close();
    const query = `?scene=${scene}&size=960x720&panel=0`;
    const served = [], single = [];
    for (let i = 0; i < turns; ++i) {
      served.push(await firstFrame(browser, server.base + 'index.html' + query));
      single.push(await firstFrame(browser, 'file://' + join(site, 'phong.html') + query));
    }
    console.log(`first frame, ${turns} turns each: served page median ${median(served)} ms ` +
                `(${served.join(', ')}), phong.html from file:// median ${median(single)} ms ` +
                `(${single.join(', ')}): ${(median(single) / median(served)).toFixed(2)}x`);
  } finally {
    await browser.close();
    server.close();
  }
})().catch((e) => { console.error('page_bench:', e.message ?? e); process.exitCode = 1; });
