// Writes phong.html: the page as one file that opens from file:// with no request at all. It is
// the site's index.html with fflate.js inline, and phong.js, the wasm and the bundled scenes
// (phong.data) deflated, as base64 in blocks that the page unpacks before it runs phong.js: the
// wasm compiled while the rest unpacks and handed over by Module.instantiateWasm, the package
// through the file packager's getPreloadedPackage hook (docs/WEB.md).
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

// The scene the page shows when its address names none (src/web/main.cpp's PageOptions).
const defaultScene = 'tarea10';

// phong.data as blocks of the byte ranges of its files: each bundled scene's in one of its own
// (phong-bundled-NAME; phong share leaves them out, and the page unpacks only the scene it
// shows), the rest (the engine's shaders) in phong-data, whose data-package is the whole package's
// size.
function dataBlocks(data, program) {
  const groups = new Map();
  for (const f of packageOf(program).files) {
    const name = f.filename.match(/^\/scenes\/([^/]+)\//)?.[1];
    if (name && !/^[A-Za-z0-9_-]+$/.test(name)) throw new Error(`a bundled scene named ${name}: expected a plain name`);
    const id = name ? `phong-bundled-${name}` : 'phong-data';
    groups.set(id, [...(groups.get(id) ?? []), [f.start, f.end]]);
  }
  const blocks = { shaders: '', scenes: '' };
  const first = (id) => (id === `phong-bundled-${defaultScene}` ? 0 : 1);
  for (const [id, ranges] of [...groups].sort((a, b) => first(a[0]) - first(b[0]) || (a[0] < b[0] ? -1 : 1))) {
    const bytes = Buffer.concat(ranges.map(([a, b]) => data.subarray(a, b)));
    blocks[id === 'phong-data' ? 'shaders' : 'scenes'] +=
      dataBlock(id, bytes, ` data-ranges="${ranges.map((r) => r.join('-')).join(',')}"` +
                           (id === 'phong-data' ? ` data-package="${data.length}"` : ''));
  }
  return blocks;
}

// The page made of index.html (`shell`) and its parts: fflate's script, the scene's block (empty
// in phong.html) and the blocks and script in phong.js's place. Run here to write phong.html, and
// in the page to write it again with a scene (Save as page).
const assembleSource = `(shell, parts) => shell
  .replace('<script src="fflate.js"><\\/script>', () => parts.fflate)
  .replace('<script type="application/octet-stream" id="phong-scene"><\\/script>', () => parts.scene)
  .replace('<script async src="phong.js"><\\/script>', () => parts.tail)`;
const assemble = eval(assembleSource);

// Unpacks the blocks into Module, then runs phong.js; a damaged file says so on the page. The
// browser's own inflate (DecompressionStream, which checks zlib's checksum) where it has one,
// else fflate's and the hash. The blocks stay: Save as page (phongPage) writes them again.
const unpack = `<script id="phong-unpack">
  (async () => {
    const hash = ${hashSource};
    const unpack = async (block) => {
      const size = Number(block.dataset.size);
      const packed = bytesOf(block.textContent);  // index.html's
      let bytes;
      if (typeof DecompressionStream === 'function') {
        const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('deflate'));
        bytes = new Uint8Array(await new Response(stream).arrayBuffer());
      } else {
        bytes = fflate.unzlibSync(packed);
        if (hash(bytes) !== Number(block.dataset.hash)) bytes = null;
      }
      if (!bytes || bytes.length !== size) throw new Error(block.id + ' is not what was packed');
      return bytes;
    };
    const block = (id) => document.getElementById(id);
    const assemble = ${assembleSource};
    // Save as page: this page again, with \`zip\` (base64) as its scene, opened with \`settings\`
    // (JSON), and none of the bundled scenes.
    window.phongPage = (zip, settings) => {
      const shell = new TextDecoder().decode(bytesOf(block('phong-shell').textContent));
      const attribute = settings.replace(/[&<>"']/g, (c) => '&#' + c.charCodeAt(0) + ';');
      return assemble(shell, {
        fflate: block('phong-fflate').outerHTML,
        scene: '<script type="application/octet-stream" id="phong-scene" data-scene="' + attribute + '">' +
               zip + '<\\/script>',
        tail: ['phong-wasm', 'phong-js', 'phong-data', 'phong-shell', 'phong-unpack']
          .map((id) => block(id).outerHTML + '\\n').join(''),
      });
    };
    document.getElementById('save-page').hidden = false;
    // The bundled scenes' blocks follow this script (the default scene's first): the page reads
    // on while these unpack, and the scene the address names (main.cpp's default) is taken once
    // its block is read whole (something follows it), or when the page is, if it has none.
    const sceneId = 'phong-bundled-' + (new URLSearchParams(location.search).get('scene') || '${defaultScene}');
    const sceneBlock = new Promise((ok) => {
      const look = () => {
        const b = block(sceneId);
        if (b && b.nextSibling) return ok(b);
        if (document.readyState !== 'loading') return ok(b);
        setTimeout(look, 4);
      };
      look();
    });
    let program;
    try {
      const shaders = block('phong-data');
      // The wasm compiles while the rest unpacks; phong.js instantiates it (instantiateWasm).
      const compiled = unpack(block('phong-wasm')).then((wasm) => WebAssembly.compile(wasm));
      compiled.catch(() => {});  // reported where it is awaited
      const [data, js, scene] = await Promise.all([unpack(shaders), unpack(block('phong-js')), sceneBlock]);
      const bundled = scene && await unpack(scene);
      const module = await compiled;
      // The package as phong.js expects it, the files of the scenes not shown left as zeros.
      const pack = new Uint8Array(Number(shaders.dataset.package));
      for (const [b, bytes] of [[shaders, data], [scene, bundled]]) {
        if (!b) continue;
        let at = 0;
        for (const [from, to] of b.dataset.ranges.split(',').map((r) => r.split('-').map(Number))) {
          pack.set(bytes.subarray(at, at + to - from), from);
          at += to - from;
        }
      }
      Module.instantiateWasm = (imports, receive) => {
        WebAssembly.instantiate(module, imports).then((instance) => receive(instance, module),
                                                      (e) => failed('phong: cannot start: ' + e));
        return {};
      };
      Module.getPreloadedPackage = () => pack.buffer;
      program = new TextDecoder('utf-8', { fatal: true }).decode(js);
    } catch (e) {
      return failed('phong: this file is damaged (' + (e && e.message ? e.message : e) + '): get it again');
    }
    const script = document.createElement('script');
    script.textContent = program;  // runs now, as the served page's phong.js would
    document.body.appendChild(script);
  })();
</script>
`;

const shell = read('index.html').toString();
for (const tag of ['<script src="fflate.js"></script>', '<script async src="phong.js"></script>',
                   '<script type="application/octet-stream" id="phong-scene"></script>'])
  if (!shell.includes(tag)) throw new Error(`index.html has no ${tag}`);
const program = read('phong.js');
const { shaders, scenes } = dataBlocks(read('phong.data'), program.toString());
const shellBlock = `<script type="text/plain" id="phong-shell">${Buffer.from(shell).toString('base64')}</script>\n`;
const html = assemble(shell, {
  fflate: `<script id="phong-fflate">${inlineScript('fflate.js', read('fflate.js').toString())}</script>`,
  scene: '<script type="application/octet-stream" id="phong-scene"></script>',
  tail: dataBlock('phong-wasm', read('phong.wasm')) + dataBlock('phong-js', program) + shaders + shellBlock +
        unpack + scenes,
});
writeFileSync(join(site, 'phong.html'), html);
console.log(`phong.html: ${html.length} bytes`);
