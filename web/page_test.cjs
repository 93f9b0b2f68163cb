// The page in headless Chromium (SwiftShader's WebGL2), driven by puppeteer-core: bundled scenes
// opened by their address match the native golden image and the native renderer's pictures,
// opened folders and .zip files load as `phong check` loads them, the keys, the mouse and the
// panel act. Usage: node --test web/page_test.cjs with PHONG_WEB_DIR (default build-web) holding
// the built site and PHONG_NATIVE (default build/phong) the native phong.
// CommonJS, so that NODE_PATH finds puppeteer-core where scripts/web.sh installed it.
const assert = require('node:assert/strict');
const { spawnSync } = require('node:child_process');
const { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } = require('node:fs');
const { tmpdir } = require('node:os');
const { join, resolve } = require('node:path');
const { after, before, test } = require('node:test');
const { launchBrowser, launchFirefox, serveSite } = require('./site.cjs');

const source = resolve(__dirname, '..');
const site = resolve(process.env.PHONG_WEB_DIR ?? join(source, 'build-web'));
const native = resolve(process.env.PHONG_NATIVE ?? join(source, 'build', 'phong'));
const corpus = resolve(source, '..', 'shared', 'corpus');
const out = join(site, 'test-out');
const work = mkdtempSync(join(tmpdir(), 'phong-page-'));
let server, browser, base;

before(async () => {
  assert.ok(existsSync(join(site, 'index.html')), `no site in ${site}: run scripts/web.sh first`);
  server = await serveSite(site);
  base = server.base;
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  server?.close();
  rmSync(work, { recursive: true, force: true });
});

// Opens `query` on the served page (or the page at `url`) and waits for phong to say how it went;
// returns the title and the diagnostics. `requests` collects every address the page asks for.
async function open(query, width, height, url = base + 'index.html', requests = []) {
  const page = await browser.newPage();
  page.on('request', (r) => requests.push(r.url()));
  await page.setViewport({ width, height });
  await page.goto(url + query);
  await page.waitForFunction(() => document.title.startsWith('phong: '), { timeout: 120000 });
  const title = await page.title();
  const diagnostics = await page.$eval('#diagnostics', (e) => e.textContent);
  return { page, title, diagnostics };
}

// The canvas against a PNG (a path from the source folder, or absolute): mean difference per
// channel (0..255) and the share of pixels with a channel off by more than 16; `shot` is the
// canvas as a PNG data URL.
async function compareWithGolden(page, goldenPath) {
  const golden = readFileSync(resolve(source, goldenPath)).toString('base64');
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

test('an unknown scene says so on the page', async () => {
  const { page, title, diagnostics } = await open('?scene=nosuchscene', 960, 720);
  assert.equal(title, 'phong: error');
  assert.match(diagnostics, /no bundled scene 'nosuchscene'/);
  await page.close();
});

// ---- Helpers for the tests below.

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

function saveShot(result, name) {
  mkdirSync(out, { recursive: true });
  writeFileSync(join(out, name), Buffer.from(result.shot.split(',')[1], 'base64'));
}

// The page's picture matches `png` within the golden test's thresholds.
async function expectMatch(page, png, label) {
  const result = await compareWithGolden(page, png);
  saveShot(result, label + '.png');
  console.log(`${label}: mean difference ${result.mean.toFixed(3)}/255, ` +
              `${(100 * result.farShare).toFixed(3)}% of pixels off by more than 16/255`);
  assert.ok(result.mean <= 2, `${label}: mean difference ${result.mean} > 2/255`);
  assert.ok(result.farShare <= 0.01, `${label}: ${100 * result.farShare}% of pixels off by > 16/255`);
}

// Runs the native phong in `cwd`; its exit status, stdout and stderr.
function phong(args, cwd = source) {
  assert.ok(existsSync(native), `no native phong at ${native}: build it first (scripts/build.sh)`);
  const r = spawnSync(native, args, { cwd, encoding: 'utf8', timeout: 120000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

// The native renderer's picture of a scene, run in `cwd` as a user would.
function nativeRender(args, png, cwd = source) {
  const r = phong(['render', ...args, '-o', png], cwd);
  assert.equal(r.status, 0, `phong render ${args.join(' ')}: ${r.stderr}`);
}

// Waits for a few of the page's frames.
async function frames(page, n = 3) {
  await page.evaluate((k) => new Promise((ok) => {
    const step = () => (k-- > 0 ? requestAnimationFrame(step) : ok());
    step();
  }), n);
}

// The canvas's pixels kept in the page, and the share of pixels (with a channel off by more than
// 16) that differ from them now; `fromX`: only the columns from there on.
async function keepPicture(page) {
  await page.evaluate(() => {
    const c = document.getElementById('canvas');
    const g = new OffscreenCanvas(c.width, c.height).getContext('2d', { willReadFrequently: true });
    g.drawImage(c, 0, 0);
    window.keptPicture = g.getImageData(0, 0, c.width, c.height).data;
  });
}
async function changedShare(page, fromX = 0) {
  return page.evaluate((x0) => {
    const c = document.getElementById('canvas');
    const g = new OffscreenCanvas(c.width, c.height).getContext('2d', { willReadFrequently: true });
    g.drawImage(c, 0, 0);
    const now = g.getImageData(0, 0, c.width, c.height).data, was = window.keptPicture;
    let far = 0, all = 0;
    for (let y = 0; y < c.height; ++y)
      for (let x = x0; x < c.width; ++x) {
        const i = 4 * (y * c.width + x);
        let worst = 0;
        for (let k = 0; k < 3; ++k) worst = Math.max(worst, Math.abs(now[i + k] - was[i + k]));
        if (worst > 16) ++far;
        ++all;
      }
    return far / all;
  }, fromX);
}

// Waits for the title phong gives after an open: 'phong: ready' or 'phong: error'.
async function settled(page) {
  await page.waitForFunction(() => document.title === 'phong: ready' || document.title === 'phong: error',
                             { timeout: 120000 });
  return { title: await page.title(), diagnostics: await page.$eval('#diagnostics', (e) => e.textContent) };
}

// Drops `files` ([{ name, base64 }]) on the page as a drag and drop of plain files does.
async function dropFiles(page, files) {
  await page.evaluate(async (list) => {
    const dt = new DataTransfer();
    for (const f of list) {
      const bytes = Uint8Array.from(atob(f.base64), (ch) => ch.charCodeAt(0));
      dt.items.add(new File([bytes], f.name));
    }
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, files);
}

// A course folder as course programs lay them out: Resources/ with SM.txt, RM.txt and the
// assets, RM.txt's paths written from the program's working folder ("../Resources/..."), and a
// second, broken SM file.
function writeCourseFolder() {
  const dir = join(work, 'course');
  const res = join(dir, 'Resources');
  mkdirSync(res, { recursive: true });
  cpSync(join(source, 'scenes/spot/models'), join(res, 'models'), { recursive: true });
  cpSync(join(source, 'scenes/spot/textures'), join(res, 'textures'), { recursive: true });
  const rm = readFileSync(join(source, 'scenes/spot/RM.txt'), 'utf8')
    .replace(/^FILE (models|textures)\//gm, 'FILE ../Resources/$1/');
  assert.match(rm, /FILE \.\.\/Resources\/models\//);
  writeFileSync(join(res, 'RM.txt'), rm);
  writeFileSync(join(res, 'SM.txt'), readFileSync(join(source, 'scenes/spot/SM.txt')));
  const broken = readFileSync(join(source, 'scenes/spot/SM.txt'), 'utf8').replace('SCALE 10.0, 1.0, 10.0', 'SCALE 10.0, oops, 10.0');
  writeFileSync(join(res, 'SM1.txt'), broken);
  return dir;
}

// ---- Every bundled scene against the native renderer at the same time and size.

const gallery = readdirSync(join(source, 'scenes')).filter((n) => existsSync(join(source, 'scenes', n, 'SM.txt'))).sort();

test('every bundled scene matches its native render', async () => {
  assert.ok(gallery.length >= 9, gallery.join(' '));
  mkdirSync(out, { recursive: true });
  for (const name of gallery) {
    const t = '1.5';
    const png = join(out, `${name}_native.png`);
    nativeRender([`scenes/${name}/SM.txt`, '--time', t, '--size', '960x720'], png);
    const { page, title, diagnostics } = await open(`?scene=${name}&time=${t}&size=960x720&panel=0&paused=1`, 960, 720);
    assert.equal(title, 'phong: ready', `${name}: ${diagnostics}`);
    await expectMatch(page, png, `${name}_page`);
    await page.close();
  }
});

// ---- Opening folders and .zip files.

// The page at 480x360 with folder `dir` opened through the folder input: its first scene loads
// and matches the native render `png` (shot `shot`).
async function openFolder(dir, png, shot, url = undefined) {
  const { page, title } = await open('?scene=tarea10&size=480x360&panel=0&paused=1', 480, 360, url);
  assert.equal(title, 'phong: ready');
  const input = await page.$('#folder');
  await page.evaluate(() => { document.title = 'phong: opening'; });
  await input.uploadFile(dir);
  const r = await settled(page);
  assert.equal(r.title, 'phong: ready', r.diagnostics);
  await frames(page);
  await expectMatch(page, png, shot);
  return page;
}

test('a course folder opened through the folder input loads as phong check loads it', async () => {
  const dir = writeCourseFolder();
  const png = join(out, 'course_native.png');
  mkdirSync(out, { recursive: true });
  nativeRender(['Resources/SM.txt', '--size', '480x360'], png, dir);
  const page = await openFolder(dir, png, 'course_page');
  // Two SM files: the picker offers both, SM.txt first; SM1.txt's errors are phong check's.
  const sms = await page.$$eval('#sm option', (os) => os.map((o) => o.value));
  assert.deepEqual(sms, ['Resources/SM.txt', 'Resources/SM1.txt']);
  assert.equal(await page.$eval('#choices', (e) => e.hidden), false);
  await page.select('#sm', 'Resources/SM1.txt');
  let r = await settled(page);
  assert.equal(r.title, 'phong: error');
  const check = phong(['check', '--no-compile', 'Resources/SM1.txt'], dir);
  assert.notEqual(check.status, 0);
  const messages = check.stderr.split('\n').filter((l) => !l.startsWith('phong check:')).join('\n');
  assert.match(messages, /SM1\.txt:\d+:\d+: error/);
  assert.ok(r.diagnostics.includes(messages), `the page says:\n${r.diagnostics}\nphong check says:\n${messages}`);
  // The error box over the frame: more than the clear colour is drawn.
  await frames(page);
  const drawn = await page.evaluate(() => {
    const c = document.getElementById('canvas');
    const g = new OffscreenCanvas(c.width, c.height).getContext('2d', { willReadFrequently: true });
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let other = 0;
    for (let i = 0; i < d.length; i += 4)
      if (Math.abs(d[i] - 26) + Math.abs(d[i + 1] - 31) + Math.abs(d[i + 2] - 41) > 12) ++other;
    return other / (d.length / 4);
  });
  saveShot(await compareWithGolden(page, png), 'course_error.png');
  assert.ok(drawn > 0.01, `the error box covers only ${100 * drawn}% of the frame`);
  // Back to SM.txt: the scene again.
  await page.select('#sm', 'Resources/SM.txt');
  r = await settled(page);
  assert.equal(r.title, 'phong: ready', r.diagnostics);
  await page.close();
});

// A course shader (GLSL ES 1.00) that takes its light's shadow as course shaders do.
const courseShadowVs = `attribute vec3 a_posL;
attribute vec2 a_uv;
uniform mat4 u_WVP;
uniform mat4 u_W;
uniform mat4 u_LightSpaceMatrix;
varying vec2 v_uv;
varying vec4 v_FragPosLightSpace;
void main() {
  v_uv = a_uv;
  v_FragPosLightSpace = u_LightSpaceMatrix * u_W * vec4(a_posL, 1.0);
  gl_Position = u_WVP * vec4(a_posL, 1.0);
}
`;
const courseShadowFs = `precision highp float;
uniform sampler2D u_texture0;
uniform sampler2D u_ShadowMap;
varying vec2 v_uv;
varying vec4 v_FragPosLightSpace;
void main() {
  vec3 c = v_FragPosLightSpace.xyz / v_FragPosLightSpace.w * 0.5 + 0.5;
  float shadow = c.z - 0.002 > texture2D(u_ShadowMap, c.xy).r ? 0.4 : 1.0;
  gl_FragColor = vec4(texture2D(u_texture0, v_uv).rgb * shadow, 1.0);
}
`;

test('a course shader reads its light-space matrix and shadow map in the page as natively', async () => {
  const res = join(work, 'course_shadows', 'Resources');
  mkdirSync(res, { recursive: true });
  for (const sub of ['models', 'textures'])
    cpSync(join(source, 'scenes/shadows', sub), join(res, sub), { recursive: true });
  const rm = readFileSync(join(source, 'scenes/shadows/RM.txt'), 'utf8')
    .replace('VS phong.vs\nFS phong.fs', 'VS course.vs\nFS course.fs');
  assert.match(rm, /VS course\.vs/);
  writeFileSync(join(res, 'RM.txt'), rm);
  writeFileSync(join(res, 'SM.txt'), readFileSync(join(source, 'scenes/shadows/SM.txt')));
  writeFileSync(join(res, 'course.vs'), courseShadowVs);
  writeFileSync(join(res, 'course.fs'), courseShadowFs);
  const dir = join(work, 'course_shadows');
  const png = join(out, 'course_shadows_native.png');
  mkdirSync(out, { recursive: true });
  nativeRender(['Resources/SM.txt', '--size', '480x360'], png, dir);
  const page = await openFolder(dir, png, 'course_shadows_page');
  await page.close();
});

test('a course .zip dropped on the page loads with the --base phong\'s finder picks', async () => {
  const original = join(corpus, 'precision19__Kien_3D_Training');
  assert.ok(existsSync(original), `no corpus at ${corpus}`);
  // Its terrain's vertex shader lifts each vertex by the height map read with LINEAR filtering:
  // the filter's sub-texel precision is the GPU's own (SwiftShader's and llvmpipe's differ), and
  // x10 in height it moves the near ground by a few pixels. Read NEAREST, the heights are the
  // texels' on both, and the pictures agree within the gallery's thresholds.
  const entry = join(work, 'kien');
  cpSync(original, entry, { recursive: true });
  const rmPath = join(entry, 'Resources/RM.txt');
  writeFileSync(rmPath, readFileSync(rmPath, 'utf8').replace(/(heightmap\.tga\s+WRAP REPEAT\s+)FILTER LINEAR LINEAR/, '$1FILTER NEAREST NEAREST'));
  const { zipSync } = require('fflate');
  const files = {};
  const walk = (dir, rel) => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      if (e.isDirectory()) walk(join(dir, e.name), rel + e.name + '/');
      else files[rel + e.name] = readFileSync(join(dir, e.name));
    }
  };
  walk(entry, 'Kien_3D_Training/');
  const zip = Buffer.from(zipSync(files));
  const png = join(out, 'kien_native.png');
  mkdirSync(out, { recursive: true });
  nativeRender(['Resources/SM.txt', '--rm', 'Resources/RM.txt', '--base', 'ResourcesPacket', '--size', '480x360'], png, entry);

  const { page, title } = await open('?scene=tarea10&size=480x360&panel=0&paused=1', 480, 360);
  assert.equal(title, 'phong: ready');
  await page.evaluate(() => { document.title = 'phong: opening'; });
  await dropFiles(page, [{ name: 'kien.zip', base64: zip.toString('base64') }]);
  // phong's finder picks --base ResourcesPacket, as `phong check FOLDER` does.
  let r = await settled(page);
  assert.equal(r.title, 'phong: ready', r.diagnostics);
  assert.equal(await page.$eval('#base', (b) => b.value), 'ResourcesPacket');
  assert.match(r.diagnostics, /phong check Resources\/SM\.txt --base ResourcesPacket/);
  await frames(page);
  await expectMatch(page, png, 'kien_page');
  // Without --base its models are not found, as phong check finds them.
  await page.select('#base', '');
  r = await settled(page);
  assert.equal(r.title, 'phong: error', r.diagnostics);
  const check = phong(['check', '--no-compile', 'Resources/SM.txt'], entry);
  const messages = check.stderr.split('\n').filter((l) => !l.startsWith('phong check:')).join('\n');
  assert.match(messages, /Woman1\.nfg/);
  assert.ok(r.diagnostics.includes(messages), `the page says:\n${r.diagnostics}\nphong check says:\n${messages}`);
  await page.close();
});

test('a broken .zip and a folder with no scene say so on the page', async () => {
  const { page, title } = await open('?scene=tarea10&size=320x240&panel=0&paused=1', 320, 240);
  assert.equal(title, 'phong: ready');
  await dropFiles(page, [{ name: 'broken.zip', base64: Buffer.from('PK\x03\x04 not really a zip').toString('base64') }]);
  let r = await settled(page);
  assert.equal(r.title, 'phong: error');
  assert.match(r.diagnostics, /broken\.zip: not a \.zip that can be read/);
  await page.evaluate(() => { document.title = 'phong: opening'; });
  await dropFiles(page, [{ name: 'notes.txt', base64: Buffer.from('hello').toString('base64') }]);
  r = await settled(page);
  assert.equal(r.title, 'phong: error');
  assert.match(r.diagnostics, /no SM\.txt in it/);
  // The page still works: the bundled scene opens again.
  await page.goto(base + 'index.html?scene=spot&size=320x240&panel=0&paused=1');
  r = await settled(page);
  assert.equal(r.title, 'phong: ready', r.diagnostics);
  await page.close();
});

// ---- Input: every key of the fly camera, the mouse, P, L and the panel.

test('every fly camera key and a mouse drag move the camera; P and L act', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=480x360&panel=0&paused=1', 480, 360);
  assert.equal(title, 'phong: ready', diagnostics);
  await page.click('#canvas');
  // L: small markers at the two point lights in view; L again takes them away.
  await frames(page);
  await keepPicture(page);
  await page.keyboard.press('l');
  await frames(page);
  const markers = await changedShare(page);
  assert.ok(markers > 0.0002, `after L only ${100 * markers}% of pixels changed`);
  await page.keyboard.press('l');
  await frames(page);
  assert.equal(await changedShare(page), 0, 'the markers stayed after L again');
  for (const key of ['w', 's', 'a', 'd', 'q', 'e', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown']) {
    await frames(page);
    await keepPicture(page);
    await page.keyboard.down(key);
    await sleep(500);
    await page.keyboard.up(key);
    await frames(page);
    const share = await changedShare(page);
    assert.ok(share > 0.02, `${key}: only ${100 * share}% of pixels changed`);
  }
  await keepPicture(page);
  await page.mouse.move(240, 180);
  await page.mouse.down();
  for (let i = 1; i <= 10; ++i) {
    await page.mouse.move(240 + 12 * i, 180 + 4 * i);
    await frames(page, 1);
  }
  await page.mouse.up();
  await frames(page);
  let share = await changedShare(page);
  assert.ok(share > 0.02, `mouse drag: only ${100 * share}% of pixels changed`);
  // Paused: nothing changes by itself; P lets the lights move, P again stops them.
  await keepPicture(page);
  await sleep(400);
  await frames(page);
  assert.equal(await changedShare(page), 0, 'the picture changed while paused');
  await page.keyboard.press('p');
  await sleep(800);
  await frames(page);
  share = await changedShare(page);
  assert.ok(share > 0.005, `after P only ${100 * share}% of pixels changed`);
  await page.keyboard.press('p');
  await frames(page);
  await keepPicture(page);
  await sleep(400);
  await frames(page);
  assert.equal(await changedShare(page), 0, 'the picture changed after P paused it again');
  await page.close();
});

test('F keys and the picker show the post effects as phong render --effect draws them', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=480x360&panel=0&paused=1', 480, 360);
  assert.equal(title, 'phong: ready', diagnostics);
  await page.click('#canvas');
  await page.waitForFunction(() => document.getElementById('effect').options.length === 5, { timeout: 10000 });
  const names = await page.$$eval('#effect option', (o) => o.map((e) => e.textContent));
  assert.deepEqual(names, ['none (F1)', "bw (the engine's) (F2)", "blur (the engine's) (F3)",
                           "bloom (the engine's) (F4)", "dof (the engine's) (F5)"]);
  await frames(page);
  await keepPicture(page);
  for (const [key, effect] of [['F4', 'bloom'], ['F2', 'bw'], ['F5', 'dof']]) {
    await page.keyboard.press(key);
    await frames(page);
    const png = join(work, `effect_${effect}.png`);
    nativeRender(['scenes/tarea10/SM.txt', '--time', '2.5', '--size', '480x360', '--effect', effect], png);
    await expectMatch(page, png, `page-effect-${effect}`);
  }
  // The picker follows the keys, and choosing in it is F3.
  assert.equal(await page.$eval('#effect', (e) => e.value), '3');
  await page.select('#effect', '1');
  await frames(page);
  const blurPng = join(work, 'effect_blur.png');
  nativeRender(['scenes/tarea10/SM.txt', '--time', '2.5', '--size', '480x360', '--effect', 'blur'], blurPng);
  await expectMatch(page, blurPng, 'page-effect-blur');
  await page.click('#canvas');
  await page.keyboard.press('F1');
  await frames(page);
  assert.equal(await changedShare(page), 0, 'F1 did not bring back the picture without an effect');
  await page.close();
});

// In the panel (960x720, as in test-out/panel_*.png): Light 0's header opened, then its COLOR's
// B field dragged to the left (blue 148 down to 0), the pointer inside the canvas.
async function editLightZero(page) {
  await page.mouse.move(100, 160);
  await frames(page);
  await page.mouse.click(100, 160);
  await frames(page);
  await page.mouse.move(192, 199);
  await frames(page);
  await page.mouse.down();
  for (let i = 1; i <= 10; ++i) {
    await page.mouse.move(192 - 15 * i, 199);
    await frames(page, 1);
  }
  await page.mouse.up();
  await frames(page);
}

test('the panel edits a light; undo, redo and Save (a download of the SM.txt) work', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=960x720&paused=1', 960, 720);
  assert.equal(title, 'phong: ready', diagnostics);
  const downloads = join(work, 'downloads');
  mkdirSync(downloads, { recursive: true });
  const cdp = await page.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  const fromX = 380;  // right of the panel's window
  await keepPicture(page);
  await editLightZero(page);
  const edited = await changedShare(page, fromX);
  saveShot(await compareWithGolden(page, 'tests/golden/tarea10_t2.5.png'), 'panel_edited.png');
  assert.ok(edited > 0.05, `the light's edit changed only ${100 * edited}% of pixels`);
  // Ctrl+Z: the picture as before the edit, exactly.
  // The pointer goes to a place first, then clicks (as a hand does; a jump and a press in one
  // frame would read as a drag of the camera).
  const clickAt = async (x, y) => {
    await page.mouse.move(x, y);
    await frames(page);
    await page.mouse.click(x, y);
    await frames(page);
  };
  await clickAt(700, 600);
  await page.keyboard.down('Control');
  await page.keyboard.press('z');
  await page.keyboard.up('Control');
  await frames(page);
  assert.equal(await changedShare(page, fromX), 0, 'Ctrl+Z did not undo the edit');
  // The Redo button: the edit again.
  await clickAt(279, 45);
  const redone = await changedShare(page, fromX);
  saveShot(await compareWithGolden(page, 'tests/golden/tarea10_t2.5.png'), 'panel_redone.png');
  assert.ok(Math.abs(redone - edited) < 0.001, `redo: ${100 * redone}% changed, the edit ${100 * edited}%`);
  // Save: the SM.txt with the edited COLOR, downloaded.
  await clickAt(64, 45);
  const saved = join(downloads, 'SM.txt');
  for (let i = 0; i < 100 && !existsSync(saved); ++i) await sleep(100);
  assert.ok(existsSync(saved), 'no SM.txt downloaded');
  const before = readFileSync(join(source, 'scenes/tarea10/SM.txt'), 'utf8').split('\n');
  const after = readFileSync(saved, 'utf8').split('\n');
  assert.equal(after.length, before.length);
  const changed = after.filter((line, i) => line !== before[i]);
  assert.ok(changed.length >= 1 && changed.length <= 2 && changed.every((l) => /COLOR/.test(l)), changed.join('\n'));
  assert.match(await page.$eval('#diagnostics', (e) => e.textContent), /saved \/scenes\/tarea10\/SM\.txt/);
  await page.close();
});

test('the screenshot button downloads the frame as a PNG', async () => {
  const { page, title, diagnostics } = await open('?scene=spot&size=320x240&panel=0&paused=1', 320, 240);
  assert.equal(title, 'phong: ready', diagnostics);
  const downloads = join(work, 'shots');
  mkdirSync(downloads, { recursive: true });
  const cdp = await page.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  await page.click('#screenshot');
  const shot = join(downloads, 'phong_spot.png');
  for (let i = 0; i < 100 && !existsSync(shot); ++i) await sleep(100);
  assert.ok(existsSync(shot), 'no phong_spot.png downloaded');
  const png = readFileSync(shot);
  assert.equal(png.subarray(1, 4).toString(), 'PNG');
  assert.deepEqual([png.readUInt32BE(16), png.readUInt32BE(20)], [320, 240]);
  // The picture is the frame: as the canvas shows it.
  const result = await compareWithGolden(page, shot);
  assert.equal(result.farShare, 0);
  await page.close();
});

// ---- phong.html: the page as one file, opened from file:// as a double-click opens it.

const single = 'file://' + join(site, 'phong.html');

test('phong.html from file:// draws the golden image and asks for nothing but its own data', async () => {
  const requests = [];
  const { page, title, diagnostics } =
    await open('?scene=tarea10&time=2.5&size=960x720&panel=0&paused=1', 960, 720, single, requests);
  assert.equal(title, 'phong: ready', diagnostics);
  await expectMatch(page, 'tests/golden/tarea10_t2.5.png', 'tarea10_t2.5_single');
  const names = await page.$$eval('#scenes option', (os) => os.map((o) => o.value));
  assert.deepEqual(names, gallery);
  await page.close();
  const elsewhere = requests.filter((u) => !/^(data|blob):/.test(u) && !u.startsWith(single));
  assert.deepEqual(elsewhere, []);
  assert.ok(requests.some((u) => u.startsWith(single)), requests.join(' '));
});

test('phong.html from file:// opens a course folder through its folder input', async () => {
  const dir = writeCourseFolder();
  const png = join(out, 'course_native.png');
  mkdirSync(out, { recursive: true });
  nativeRender(['Resources/SM.txt', '--size', '480x360'], png, dir);
  const page = await openFolder(dir, png, 'course_single', single);
  await page.close();
  // A course folder from the corpus, as its author keeps it.
  const entry = join(corpus, 'Nhan1989__SimpleOpenGLESFramework');
  if (existsSync(entry)) {
    const corpusPng = join(out, 'nhan_native.png');
    nativeRender(['Resources/SM.txt', '--size', '480x360'], corpusPng, entry);
    const corpusPage = await openFolder(entry, corpusPng, 'nhan_single', single);
    await corpusPage.close();
  } else {
    assert.ok(!process.env.CI, `CI is set but there is no corpus at ${corpus}`);
  }
});

test('a damaged phong.html says so on the page', async () => {
  const html = readFileSync(join(site, 'phong.html'), 'utf8');
  const blockAt = (id) => {
    const start = html.indexOf(`id="${id}"`);
    assert.ok(start > 0, id);
    return [start, html.indexOf('</script>', start)];
  };
  const [wasm, wasmEnd] = blockAt('phong-wasm');
  const [scene, sceneEnd] = blockAt('phong-bundled-tarea10');
  assert.ok(sceneEnd - scene > 10000);
  for (const [name, damaged] of [
    ['cut', html.slice(0, wasm) + html.slice(wasm, wasmEnd).slice(0, (wasmEnd - wasm) / 2) + html.slice(wasmEnd)],
    ['altered', html.slice(0, scene + 5000) + 'AAAA' + html.slice(scene + 5004)],
  ]) {
    const file = join(work, `phong_${name}.html`);
    writeFileSync(file, damaged);
    const { page, title, diagnostics } = await open('?scene=tarea10&paused=1', 480, 360, 'file://' + file);
    assert.equal(title, 'phong: error', `${name}: ${diagnostics}`);
    assert.match(diagnostics, /this file is damaged/, name);
    await page.close();
  }
});

// ---- phong share: a scene as one file.

// `phong share ARGS -o NAME.html` into the test's folder, written into the site's phong.html.
function share(args, name, cwd = source) {
  const file = join(work, name);
  const r = phong(['share', ...args, '--page', join(site, 'phong.html'), '-o', file], cwd);
  assert.equal(r.status, 0, `phong share ${args.join(' ')}: ${r.stderr}`);
  return { file, listed: r.stdout };
}

test('a shared scene opens from file:// as phong render draws it, asking for nothing else', async () => {
  const { file, listed } = share(['scenes/tarea10/SM.txt', '--time', '2.5', '--size', '960x720', '--paused'],
                                 'tarea10.html');
  assert.match(listed, /models\/torus\.nfg/);
  const bytes = readFileSync(file).length;
  console.log(`shared tarea10: ${bytes} bytes`);
  assert.ok(bytes <= 4 * 1024 * 1024, `${bytes} bytes`);
  const requests = [];
  const url = 'file://' + file;
  const { page, title, diagnostics } = await open('?panel=0', 960, 720, url, requests);
  assert.equal(title, 'phong: ready', diagnostics);
  await expectMatch(page, 'tests/golden/tarea10_t2.5.png', 'tarea10_shared');
  assert.equal(await page.$eval('#scenes', (s) => s.parentElement.hidden), true);
  await page.close();
  assert.deepEqual(requests.filter((u) => !/^(data|blob):/.test(u) && !u.startsWith(url)), []);
});

test('a shared course folder opens at its time and effect as phong render draws them', async () => {
  const dir = writeCourseFolder();
  const png = join(out, 'course_blur_native.png');
  mkdirSync(out, { recursive: true });
  nativeRender(['Resources/SM.txt', '--size', '480x360', '--time', '1', '--effect', 'blur'], png, dir);
  const { file } = share(['Resources/SM.txt', '--size', '480x360', '--time', '1', '--effect', 'blur', '--paused'],
                         'course.html', dir);
  const { page, title, diagnostics } = await open('?panel=0', 480, 360, 'file://' + file);
  assert.equal(title, 'phong: ready', diagnostics);
  await frames(page);
  await expectMatch(page, png, 'course_blur_shared');
  await page.close();
});

test('a shared file whose scene is cut short or altered says so on the page', async () => {
  const { file } = share(['scenes/spot/SM.txt', '--size', '480x360'], 'spot.html');
  const html = readFileSync(file, 'utf8');
  const start = html.indexOf('id="phong-scene"');
  const body = html.indexOf('>', start) + 1, end = html.indexOf('</script>', body);
  assert.ok(end - body > 10000);
  for (const [name, damaged] of [
    ['cut', html.slice(0, body) + html.slice(body, (body + end) >> 1) + html.slice(end)],
    ['altered', html.slice(0, body + 8000) + '!!!!' + html.slice(body + 8004)],
  ]) {
    const broken = join(work, `spot_${name}.html`);
    writeFileSync(broken, damaged);
    const { page, title, diagnostics } = await open('?panel=0', 480, 360, 'file://' + broken);
    assert.equal(title, 'phong: error', `${name}: ${diagnostics}`);
    assert.match(diagnostics, /the scene in this file is damaged/, name);
    await page.close();
  }
});

test('a shared scene whose folder name is markup opens as that name and runs nothing', async () => {
  const markup = `x" onload="alert(1)' <img src=x onerror=alert(2)>`;
  const dir = join(work, markup);
  cpSync(join(source, 'scenes/spot'), dir, { recursive: true });
  const { file } = share(['SM.txt', '--size', '480x360'], 'markup.html', dir);
  const page = await browser.newPage();
  const dialogs = [];
  page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });
  await page.setViewport({ width: 480, height: 360 });
  await page.goto('file://' + file + '?panel=0');
  const r = await settled(page);
  assert.equal(r.title, 'phong: ready', r.diagnostics);
  assert.ok(r.diagnostics.includes(`phong: ${markup}: phong check SM.txt`), r.diagnostics);
  assert.equal(await page.$$eval('img', (is) => is.length), 0);
  await frames(page);
  assert.deepEqual(dialogs, []);
  await page.close();
});

test('Save as page writes the scene shown, with the panel\'s edits, as a file that opens at it', async () => {
  const { page, title, diagnostics } = await open('?scene=tarea10&time=2.5&size=960x720&paused=1', 960, 720, single);
  assert.equal(title, 'phong: ready', diagnostics);
  const downloads = join(work, 'saved-pages');
  mkdirSync(downloads, { recursive: true });
  const cdp = await page.createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads });
  await keepPicture(page);
  await editLightZero(page);
  assert.ok(await changedShare(page, 380) > 0.05, 'the edit changed nothing');
  // The panel closed (Tab): the picture the saved page must show.
  await page.mouse.move(700, 600);
  await frames(page);
  await page.mouse.click(700, 600);
  await page.keyboard.press('Tab');
  await frames(page);
  const edited = join(out, 'save_as_page_edited.png');
  saveShot(await compareWithGolden(page, 'tests/golden/tarea10_t2.5.png'), 'save_as_page_edited.png');
  await page.click('#save-page');
  const saved = join(downloads, 'tarea10.html');
  for (let i = 0; i < 100 && !existsSync(saved); ++i) await sleep(100);
  assert.ok(existsSync(saved), 'no tarea10.html downloaded');
  await page.close();
  const html = readFileSync(saved, 'utf8');
  assert.doesNotMatch(html, /id="phong-bundled-/);
  const reopened = await open('?panel=0', 960, 720, 'file://' + saved);
  assert.equal(reopened.title, 'phong: ready', reopened.diagnostics);
  await expectMatch(reopened.page, edited, 'save_as_page_reopened');
  await reopened.page.close();
});

test('phong share of every bundled scene and of course folders draws what phong render draws', async () => {
  mkdirSync(out, { recursive: true });
  const scenes = gallery.map((name) => ({ label: name, cwd: source, args: [`scenes/${name}/SM.txt`] }));
  // The corpus's scenes that load (Kien_3D_Training's too, but its terrain's LINEAR height map
  // differs between GPUs: see the .zip test).
  for (const [entry, args] of [['Nhan1989__SimpleOpenGLESFramework', ['Resources/SM.txt']],
                               ['precision19__Game-GL', ['TrainingFramework/Managers/SM.txt']],
                               ['hungnguyenmanhGL__3DTrainingFramework', ['Resources/SM1.txt', '--rm', 'Resources/RM1.txt']]]) {
    assert.ok(existsSync(join(corpus, entry)) || !process.env.CI, `CI is set but there is no ${entry} in ${corpus}`);
    if (existsSync(join(corpus, entry))) scenes.push({ label: entry, cwd: join(corpus, entry), args });
  }
  for (const { label, cwd, args } of scenes) {
    const png = join(out, `${label}_share_native.png`);
    nativeRender([...args, '--time', '1.5', '--size', '480x360'], png, cwd);
    const { file } = share([...args, '--time', '1.5', '--size', '480x360', '--paused'], `${label}.html`, cwd);
    const { page, title, diagnostics } = await open('?panel=0', 480, 360, 'file://' + file);
    assert.equal(title, 'phong: ready', `${label}: ${diagnostics}`);
    await expectMatch(page, png, `${label}_share_page`);
    await page.close();
  }
});

test('phong.html and a shared file open from file:// in Firefox as in Chromium', async () => {
  const firefox = await launchFirefox();
  try {
    const { file } = share(['scenes/tarea10/SM.txt', '--time', '2.5', '--size', '960x720', '--paused'], 'tarea10_firefox.html');
    for (const [label, url] of [['phong.html', single + '?scene=tarea10&time=2.5&size=960x720&panel=0&paused=1'],
                                ['shared', 'file://' + file + '?panel=0']]) {
      const page = await firefox.newPage();
      await page.setViewport({ width: 960, height: 720 });
      await page.goto(url, { waitUntil: 'domcontentloaded' });
      const r = await settled(page);
      assert.equal(r.title, 'phong: ready', `${label}: ${r.diagnostics}`);
      await expectMatch(page, 'tests/golden/tarea10_t2.5.png', `tarea10_firefox_${label}`);
      await page.close();
    }
  } finally {
    await firefox.close();
  }
});
