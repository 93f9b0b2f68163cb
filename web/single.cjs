// Writes phong.html: the page as one file that opens from file:// with no request at all. It is
// the site's index.html with fflate.js inline, and phong.js, the wasm and the bundled scenes
// (phong.data) deflated, as base64 in blocks that the page unpacks before it runs phong.js: the
// wasm as Module.wasmBinary, the scenes through the file packager's getPreloadedPackage hook
// (docs/WEB.md).
// Usage: node web/single.cjs [SITE] (default build-web), with NODE_PATH finding fflate.
const { readFileSync, writeFileSync } = require('node:fs');
const { join, resolve } = require('node:path');
const fflate = require('fflate');

const site = resolve(process.argv[2] ?? join(__dirname, '..', 'build-web'));
const read = (name) => readFileSync(join(site, name));

// Script text inline in HTML: "</script" would end its block and "<!--" change how it is read.
function inlineScript(name, text) {
  if (/<!--/.test(text)) throw new Error(`${name} holds "<!--", which an inline script cannot`);
  return text.replace(/<\/(script)/gi, '<\\/$1');
}

// FNV-1a over the bytes: the page checks what it unpacked against it (inflate alone may not see
// a changed byte).
const hashSource = `(bytes) => {
  let h = 0x811c9dc5;
  for (let i = 0; i < bytes.length; ++i) h = Math.imul(h ^ bytes[i], 0x01000193);
  return h >>> 0;
}`;
const hash = eval(hashSource);

// A block of bytes, deflated (zlib) and base64: data for the page, never run.
function dataBlock(id, bytes) {
  const packed = Buffer.from(fflate.zlibSync(bytes, { level: 9 })).toString('base64');
  return `<script type="application/octet-stream" id="${id}" data-size="${bytes.length}" ` +
         `data-hash="${hash(bytes)}">${packed}</script>\n`;
}

// Unpacks the blocks into Module before phong.js reads it; a damaged file says so on the page.
const unpack = `<script>
  (() => {
    const hash = ${hashSource};
    const unpack = (id) => {
      const block = document.getElementById(id);
      const size = Number(block.dataset.size);
      const text = atob(block.textContent);
      const packed = new Uint8Array(text.length);
      for (let i = 0; i < text.length; ++i) packed[i] = text.charCodeAt(i);
      const bytes = fflate.unzlibSync(packed, { out: new Uint8Array(size) });
      if (bytes.length !== size || hash(bytes) !== Number(block.dataset.hash))
        throw new Error(id + ' is not what was packed');
      block.remove();
      return bytes;
    };
    let program;
    try {
      Module.wasmBinary = unpack('phong-wasm');
      const data = unpack('phong-data');
      Module.getPreloadedPackage = () => data.buffer;
      program = new TextDecoder('utf-8', { fatal: true }).decode(unpack('phong-js'));
    } catch (e) {
      return failed('phong: this file is damaged (' + (e && e.message ? e.message : e) + '): get it again');
    }
    const script = document.createElement('script');
    script.textContent = program;  // runs now, as the served page's phong.js would
    document.body.appendChild(script);
  })();
</script>
`;

let html = read('index.html').toString();
const fflateTag = '<script src="fflate.js"></script>';
const phongTag = '<script async src="phong.js"></script>';
for (const tag of [fflateTag, phongTag])
  if (!html.includes(tag)) throw new Error(`index.html has no ${tag}`);
html = html.replace(fflateTag, () => `<script>${inlineScript('fflate.js', read('fflate.js').toString())}</script>`);
html = html.replace(phongTag, () => dataBlock('phong-wasm', read('phong.wasm')) +
  dataBlock('phong-data', read('phong.data')) + dataBlock('phong-js', read('phong.js')) + unpack);
writeFileSync(join(site, 'phong.html'), html);
console.log(`phong.html: ${html.length} bytes`);
