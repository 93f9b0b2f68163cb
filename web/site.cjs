// The built site served on 127.0.0.1 at a free port, and headless Chromium on SwiftShader's
// WebGL2, for the page's test and its benchmark.
const { existsSync, readFileSync } = require('node:fs');
const { createServer } = require('node:http');
const { extname, join, normalize } = require('node:path');
const puppeteer = require('puppeteer-core');

const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm',
                '.data': 'application/octet-stream' };

// Resolves to { base (the site's address, ending in '/'), close() }.
async function serveSite(site) {
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname));
    const file = join(site, path === '/' ? 'index.html' : path);
    if (!file.startsWith(site) || !existsSync(file)) { res.writeHead(404).end(); return; }
    res.writeHead(200, { 'Content-Type': types[extname(file)] ?? 'application/octet-stream' });
    res.end(readFileSync(file));
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  return { base: `http://127.0.0.1:${server.address().port}/`, close: () => server.close() };
}

// The machine's chromium (PHONG_CHROMIUM, default /usr/bin/chromium); never a downloaded one.
function launchBrowser() {
  return puppeteer.launch({
    executablePath: process.env.PHONG_CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}

// The machine's Firefox (PHONG_FIREFOX, default /usr/bin/firefox-esr) in a window on the display
// (scripts/web.sh runs the tests under Xvfb): headless, it gives no WebGL2 on this machine.
function launchFirefox() {
  return puppeteer.launch({
    browser: 'firefox',
    executablePath: process.env.PHONG_FIREFOX ?? '/usr/bin/firefox-esr',
    headless: false,
    extraPrefsFirefox: { 'webgl.force-enabled': true },
  });
}

module.exports = { serveSite, launchBrowser, launchFirefox };
