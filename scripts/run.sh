#!/usr/bin/env bash
# The main job: installs what is needed, builds, then checks the bundled default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build
./build/phong check scenes/tarea10/SM.txt
