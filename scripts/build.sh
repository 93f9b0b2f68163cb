#!/usr/bin/env bash
# Configures and builds phong. Usage: scripts/build.sh [BUILD_DIR] [extra cmake args...]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
shift || true
# Warnings are errors in CI only: a user's or a packager's compiler may warn where ours does not.
werror=OFF
[[ -n ${CI:-} && ${CI} != false ]] && werror=ON
cmake -S . -B "$dir" -G Ninja -DPHONG_WERROR=$werror "$@" >/dev/null
cmake --build "$dir"
