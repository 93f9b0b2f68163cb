#!/usr/bin/env bash
# The web build: Emscripten (WebGL2 = OpenGL ES 3.0) into build-web/.
# Usage: scripts/web.sh          installs what it needs and builds the site and phong.html, the
#                                page as one file that opens from file://
#        scripts/web.sh test     builds, runs the parser tests under node and the page in
#                                headless Chromium (compared with the golden image and with
#                                the native build's renders of every bundled scene)
#        scripts/web.sh bench    builds, prints the download sizes (gzip), phong.html's size, the
#                                default scene's frame time in headless Chromium and its first
#                                frame from file:// (phong.html) beside the served page's
#        scripts/web.sh serve    serves build-web/ on 127.0.0.1:8080
# Idempotent: packages already present are left alone; apt-get update runs at most once.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-build}
dir=build-web

if [[ $mode == serve ]]; then
  exec python3 -m http.server 8080 --bind 127.0.0.1 --directory "$dir"
fi

# ---- Packages: emscripten 3.1.6 and binaryen from Debian, GoogleTest's sources, the header-only
# libraries the shared code includes; chromium, firefox-esr (in a window on Xvfb: headless it has
# no WebGL2 here) and python3 for the page and its test.
packages=(emscripten binaryen chromium firefox-esr xvfb xauth googletest python3
  libglm-dev libstb-dev libtinygltf-dev libtinyobjloader-dev nlohmann-json3-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
# node and npm may come from another packaging than Debian's; any will do.
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
sudo_cmd=()
[[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Emscripten's tools are node programs that need Debian's node modules (acorn, ...).
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}

# ---- Host headers the shared code needs, as links: never -I/usr/include (glibc's headers).
mkdir -p "$dir/include"
for h in /usr/include/glm /usr/include/nlohmann /usr/include/tiny_gltf.h /usr/include/tiny_obj_loader.h \
         /usr/include/stb/stb_image.h /usr/include/stb/stb_image_write.h; do
  ln -sfn "$h" "$dir/include/$(basename "$h")"
done

# ---- Dear ImGui's core sources (Debian ships its headers only): apt-get source, with a deb-src
# entry in a private sources folder so that /etc/apt stays as it is.
imgui=$dir/imgui-src/imgui-1.86+ds
if [[ ! -f $imgui/imgui.cpp ]]; then
  command -v dpkg-source >/dev/null || "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends dpkg-dev
  parts=$PWD/$dir/apt/sources.list.d
  mkdir -p "$parts" "$dir/imgui-src"
  # The machine's own sources, each with its deb-src twin (the lists of all of them stay).
  for f in /etc/apt/sources.list.d/*.sources; do
    if [[ -f $f ]]; then sed 's/^Types: deb$/Types: deb deb-src/' "$f" >"$parts/$(basename "$f")"; fi
  done
  for f in /etc/apt/sources.list.d/*.list; do
    if [[ -f $f ]]; then sed 'p;s/^deb /deb-src /;t;d' "$f" >"$parts/$(basename "$f")"; fi
  done
  if [[ -f /etc/apt/sources.list ]]; then
    sed -n 's/^deb /deb-src /p' /etc/apt/sources.list >"$parts/sources-src.list"
  fi
  "${sudo_cmd[@]}" apt-get -qq -o Dir::Etc::SourceParts="$parts" update
  (cd "$dir/imgui-src" && apt-get -qq -o Dir::Etc::SourceParts="$parts" source imgui=1.86+ds-1)
fi

if [[ ! -f $dir/CMakeCache.txt ]]; then
  emcmake cmake -S . -B "$dir" -G Ninja -DPHONG_WEB=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$dir" --target phong_web_tests phong_web

# ---- npm packages, into the build folder only: fflate reads a dropped .zip in the page
# (its browser build is copied beside index.html); puppeteer-core drives the machine's chromium
# in the test and never downloads a browser.
npm_packages=(fflate@0.8)
[[ $mode == test || $mode == bench ]] && npm_packages+=(puppeteer-core@24)
need=()
for p in "${npm_packages[@]}"; do
  [[ -f $dir/npm/node_modules/${p%@*}/package.json ]] || need+=("$p")
done
if ((${#need[@]})); then
  PUPPETEER_SKIP_DOWNLOAD=1 npm install --no-audit --no-fund --prefix "$dir/npm" "${need[@]}"
fi
cp "$dir/npm/node_modules/fflate/umd/index.js" "$dir/fflate.js"
# The page as one file beside the site: phong.html, which opens from file://.
NODE_PATH=$PWD/$dir/npm/node_modules:$NODE_PATH node web/single.cjs "$dir"

if [[ $mode == test ]]; then
  ctest --test-dir "$dir" --output-on-failure
  # The page is compared with the native renderer's pictures: build/phong.
  bash scripts/install-deps.sh
  [[ -f build/CMakeCache.txt ]] || bash scripts/build.sh build
  cmake --build build --target phong
  NODE_PATH=$PWD/$dir/npm/node_modules:$NODE_PATH PHONG_WEB_DIR=$PWD/$dir PHONG_NATIVE=$PWD/build/phong \
    xvfb-run -a -s "-screen 0 1280x1024x24" node --test web/page_test.cjs
fi

if [[ $mode == bench ]]; then
  total=0
  for f in phong.wasm phong.js phong.data fflate.js index.html; do
    raw=$(stat -c %s "$dir/$f")
    gz=$(gzip -9 -c "$dir/$f" | wc -c)
    total=$((total + gz))
    printf '%-11s %9d bytes, %9d gzip -9\n' "$f" "$raw" "$gz"
  done
  printf 'download   %9s        %9d gzip -9\n' "" "$total"
  printf 'phong.html %9d bytes, %9d gzip -9 (the page as one file)\n' "$(stat -c %s "$dir/phong.html")" \
    "$(gzip -9 -c "$dir/phong.html" | wc -c)"
  NODE_PATH=$PWD/$dir/npm/node_modules:$NODE_PATH PHONG_WEB_DIR=$PWD/$dir node web/page_bench.cjs tarea10 5
fi
