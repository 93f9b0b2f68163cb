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
function dataBlock(id, bytes, attributes = '') {
  const packed = Buffer.from(fflate.zlibSync(bytes, { level: 9 })).toString('base64');
  return `<script type="application/octet-stream" id="${id}" data-size="${bytes.length}" ` +
         `data-hash="${hash(bytes)}"${attributes}>${packed}</script>\n`;
}

// The file packager's table of phong.data (in phong.js): { files: [{ filename, start, end }] }.
function packageOf(program) {
  const start = program.indexOf('loadPackage({');
  if (start < 0) throw new Error('phong.js has no loadPackage({...}): not the build expected');
  let depth = 0, end = start + 'loadPackage('.length;
  for (; end < program.length; ++end) {
    if (program[end] === '{') ++depth;
    else if (program[end] === '}' && --depth === 0) break;
  }
  return JSON.parse(program.slice(start + 'loadPackage('.length, end + 1));
}

// phong.data as two blocks: the bundled scenes' bytes in one (phong-scenes, which phong share
// leaves out: a shared page needs only its own scene) and the rest, with the scenes' ranges
// zeroed, in the other.
function dataBlocks(data, program) {
  const ranges = packageOf(program).files.filter((f) => f.filename.startsWith('/scenes/'))
    .map((f) => [f.start, f.end]).sort((a, b) => a[0] - b[0]);
  const rest = Buffer.from(data);
  const scenes = Buffer.concat(ranges.map(([a, b]) => data.subarray(a, b)));
  for (const [a, b] of ranges) rest.fill(0, a, b);
  return dataBlock('phong-data', rest) +
    dataBlock('phong-scenes', scenes, ` data-ranges="${ranges.map((r) => r.join('-')).join(',')}"`);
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
      if (document.getElementById('phong-scenes')) {
        const ranges = document.getElementById('phong-scenes').dataset.ranges;
        const scenes = unpack('phong-scenes');
        let at = 0;
        for (const [a, b] of ranges.split(',').map((r) => r.split('-').map(Number))) {
          data.set(scenes.subarray(at, at + b - a), a);
          at += b - a;
        }
      }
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
const program = read('phong.js');
html = html.replace(phongTag, () => dataBlock('phong-wasm', read('phong.wasm')) +
  dataBlocks(read('phong.data'), program.toString()) + dataBlock('phong-js', program) + unpack);
writeFileSync(join(site, 'phong.html'), html);
console.log(`phong.html: ${html.length} bytes`);
