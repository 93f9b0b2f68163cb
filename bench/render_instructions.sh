#!/usr/bin/env bash
# The frames of bench/render_ratios.sh counted in instructions (callgrind) instead of timed:
# the same ratios, unmoved by other work on the machine. Needs valgrind. Takes a few minutes.
# Usage: bench/render_instructions.sh [BUILD_DIR=build-bench]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-bench}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHONG_BENCH=ON -DPHONG_TESTS=OFF >/dev/null
cmake --build "$dir" --target phong_bench_render_count >/dev/null
frames=4
count() {  # SCENE LIGHTS -> millions of instructions per frame
  local out
  out=$(mktemp -d)
  MESA_SHADER_CACHE_DISABLE=true valgrind --tool=callgrind --instr-atstart=no --smc-check=all \
    --callgrind-out-file="$out/cg" "$dir/bench/phong_bench_render_count" "$1" "$2" "$frames" \
    >/dev/null 2>&1
  awk -v f="$frames" '/^(summary|totals):/ {s += $2} END {printf "%.2f\n", s / f / 1e6}' "$out"/cg*
  rm -rf "$out"
}
lit=$(count default 0); unlit=$(count default-unlit 0)
s0=$(count sphere 0); s1=$(count sphere 1); s3=$(count sphere 3); s10=$(count sphere 10)
l4=$(count lanterns 4); l100=$(count lanterns 100); l1k=$(count lanterns 1000)
l10k=$(count lanterns 10000)
python3 - "$lit" "$unlit" "$s0" "$s1" "$s3" "$s10" "$l4" "$l100" "$l1k" "$l10k" <<'PY'
import sys
lit, unlit, base, one, three, ten, l4, l100, l1k, l10k = map(float, sys.argv[1:])
print(f"default scene: lit {lit:.2f} M instructions, unlit {unlit:.2f} M, ratio {lit / unlit:.2f}")
print(f"one sphere unlit: {base:.2f} M")
for n, t in ((1, one), (3, three), (10, ten)):
    print(f"one sphere, {n:2d} lights: {t:.2f} M, {t / base:.2f}x unlit")
per = (ten - one) / 9
print(f"each added light: {per:.2f} M, {100 * per / base:.1f}% of the unlit frame")
print(f"many lights scene, 4 unranged lights: {l4:.2f} M")
for n, t in ((100, l100), (1000, l1k), (10000, l10k)):
    print(f"many lights scene, {n:5d} ranged: {t:.2f} M, {t / l4:.2f}x the 4-light frame")
PY
