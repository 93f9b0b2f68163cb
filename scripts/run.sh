#!/usr/bin/env bash
# The main job: installs what is needed, builds, checks the bundled default scene and renders it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build
./build/phong check scenes/tarea10/SM.txt
mkdir -p out
./build/phong render scenes/tarea10/SM.txt -o out/tarea10.png
echo "rendered out/tarea10.png (960x720); live: ./build/phong view (needs a display)"
