// The page in headless Chromium (SwiftShader's WebGL2), driven by puppeteer-core: a bundled scene
// opened by its address matches the native golden image. Usage: node --test web/page_test.cjs
// with PHONG_WEB_DIR (default build-web) holding the built site.
// CommonJS, so that NODE_PATH finds puppeteer-core where scripts/web.sh installed it.
const assert = require('node:assert/strict');
const { readFileSync, mkdirSync, writeFileSync, existsSync } = require('node:fs');
const { createServer } = require('node:http');
const { extname, join, normalize, resolve } = require('node:path');
const { after, before, test } = require('node:test');
const puppeteer = require('puppeteer-core');

const source = resolve(__dirname, '..');
const site = resolve(process.env.PHONG_WEB_DIR ?? join(source, 'build-web'));
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
                '.data': 'application/octet-stream' };

let server, browser, base;

before(async () => {
  assert.ok(existsSync(join(site, 'index.html')), `no site in ${site}: run scripts/web.sh first`);
  // The built folder, on 127.0.0.1 only, at a free port.
  server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
    const file = join(site, path === '/' ? 'index.html' : path);
    if (!file.startsWith(site) || !existsSync(file)) { res.writeHead(404).end(); return; }
    res.writeHead(200, { 'Content-Type': types[extname(file)] ?? 'application/octet-stream' });
    res.end(readFileSync(file));
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  base = `http://127.0.0.1:${server.address().port}/`;
  browser = await puppeteer.launch({
    executablePath: process.env.PHONG_CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
});

after(async () => {
  await browser?.close();
  server?.close();
});

// Opens `query` and waits for phong to say how it went; returns the title and the diagnostics.
async function open(query, width, height) {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  await page.goto(base + 'index.html' + query);
  await page.waitForFunction(() => document.title.startsWith('phong: '), { timeout: 120000 });
  const title = await page.title();
  const diagnostics = await page.$eval('#diagnostics', (e) => e.textContent);
  return { page, title, diagnostics };
}

// The canvas against a golden PNG: mean difference per channel (0..255) and the share of
// pixels with a channel off by more than 16; `shot` is the canvas as a PNG data URL.
async function compareWithGolden(page, goldenPath) {
  const golden = readFileSync(join(source, goldenPath)).toString('base64');
  return page.evaluate(async (png) => {
    const pixelsOf = (image, w, h) => {
      const c = new OffscreenCanvas(w, h).getContext('2d', { willReadFrequently: true });
      c.drawImage(image, 0, 0);
      return c.getImageData(0, 0, w, h).data;
    };
    const canvas = document.getElementById('canvas');
    const blob = await (await fetch('data:image/png;base64,' + png)).blob();
    const want = pixelsOf(await createImageBitmap(blob, { premultiplyAlpha: 'none',
      colorSpaceConversion: 'none' }), canvas.width, canvas.height);
    const got = pixelsOf(canvas, canvas.width, canvas.height);
    let sum = 0, far = 0;
    for (let i = 0; i < got.length; i += 4) {
      let worst = 0;
      for (let k = 0; k < 3; ++k) {
        const d = Math.abs(got[i + k] - want[i + k]);
        sum += d;
        worst = Math.max(worst, d);
      }
      if (worst > 16) ++far;
    }
    const pixels = got.length / 4;
    return { mean: sum / (pixels * 3), farShare: far / pixels, shot: canvas.toDataURL('image/png') };
  }, golden);
}

test('tarea10 at t=2.5 matches the golden image', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=960x720&panel=0&paused=1', 960, 720);
  assert.equal(title, 'phong: ready', diagnostics);
  const box = await page.$eval('#canvas', (c) => {
    const r = c.getBoundingClientRect();
    return [r.left, r.top, r.width, r.height, c.width, c.height];
  });
  assert.deepEqual(box, [0, 0, 960, 720, 960, 720]);

  const result = await compareWithGolden(page, 'tests/golden/tarea10_t2.5.png');
  // What the page drew, to look at beside the golden image.
  mkdirSync(join(site, 'test-out'), { recursive: true });
  writeFileSync(join(site, 'test-out', 'tarea10_t2.5.png'), Buffer.from(result.shot.split(',')[1], 'base64'));
  console.log(`tarea10 t=2.5: mean difference ${result.mean.toFixed(3)}/255, ` +
              `${(100 * result.farShare).toFixed(3)}% of pixels off by more than 16/255`);
  assert.ok(result.mean <= 2, `mean difference ${result.mean} > 2/255`);
  assert.ok(result.farShare <= 0.01, `${100 * result.farShare}% of pixels off by > 16/255`);
  await page.close();
});

test('the picker lists the bundled scenes', async () => {
  const { page, title } = await open('?scene=fog&paused=1', 960, 720);
  assert.equal(title, 'phong: ready');
  const names = await page.$$eval('#scenes option', (os) => os.map((o) => o.value));
  assert.ok(names.includes('tarea10') && names.includes('fog') && names.length >= 9, names.join(' '));
  assert.equal(await page.$eval('#scenes', (s) => s.value), 'fog');
  await page.close();
});

test('the panel opens unless panel=0', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=960x720&paused=1', 960, 720);
  assert.equal(title, 'phong: ready', diagnostics);
  assert.doesNotMatch(diagnostics, /no panel/);
  // The panel's window covers part of the frame: the picture is no longer the golden one.
  const result = await compareWithGolden(page, 'tests/golden/tarea10_t2.5.png');
  mkdirSync(join(site, 'test-out'), { recursive: true });
  writeFileSync(join(site, 'test-out', 'tarea10_t2.5_panel.png'), Buffer.from(result.shot.split(',')[1], 'base64'));
  assert.ok(result.farShare > 0.05, `only ${100 * result.farShare}% of pixels changed`);
  await page.close();
});

test('W moves the camera', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=960x720&panel=0&paused=1', 960, 720);
  assert.equal(title, 'phong: ready', diagnostics);
  await page.click('#canvas');
  await page.keyboard.down('w');
  await new Promise((ok) => setTimeout(ok, 700));
  await page.keyboard.up('w');
  await new Promise((ok) => setTimeout(ok, 300));
  // Paused: only the camera changed, and the picture with it.
  const result = await compareWithGolden(page, 'tests/golden/tarea10_t2.5.png');
  assert.ok(result.farShare > 0.05, `only ${100 * result.farShare}% of pixels changed`);
  await page.close();
});

test('an unknown scene says so on the page', async () => {
  const { page, title, diagnostics } = await open('?scene=nosuchscene', 960, 720);
  assert.equal(title, 'phong: error');
  assert.match(diagnostics, /no bundled scene 'nosuchscene'/);
  await page.close();
});
