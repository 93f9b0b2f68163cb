#!/usr/bin/env bash
# Builds and runs the frame-time benchmark, then prints each lit frame over its unlit baseline.
# Usage: bench/render_ratios.sh [BUILD_DIR=build-bench]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-bench}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHONG_BENCH=ON -DPHONG_TESTS=OFF >/dev/null
cmake --build "$dir" --target phong_bench_render >/dev/null
"$dir/bench/phong_bench_render" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$dir/render.json" --benchmark_out_format=json >/dev/null
python3 - "$dir/render.json" <<'PY'
import json, sys
def base_name(run_name):
    # Google Benchmark 1.7 appends "/min_time:2.000/real_time"; older versions do not.
    return "/".join(p for p in run_name.split("/") if not p.startswith("min_time:") and p != "real_time")
runs = {base_name(b["run_name"]): b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
lit, unlit = runs["BM_DefaultSceneLit"], runs["BM_DefaultSceneUnlit"]
print(f"default scene: lit {lit:.2f} ms, unlit {unlit:.2f} ms, ratio {lit / unlit:.2f}")
base = runs["BM_SphereLights/0"]
print(f"one sphere unlit: {base:.2f} ms")
prev = base
for n in (1, 3, 10):
    t = runs[f"BM_SphereLights/{n}"]
    print(f"one sphere, {n:2d} lights: {t:.2f} ms, {t / base:.2f}x unlit")
per = (runs["BM_SphereLights/10"] - runs["BM_SphereLights/1"]) / 9
print(f"each added light: {per:.3f} ms, {100 * per / base:.1f}% of the unlit frame")
four = runs["BM_Lanterns/4"]
print(f"many lights scene, 4 unranged lights: {four:.2f} ms")
for n in (100, 1000, 10000):
    t = runs[f"BM_Lanterns/{n}"]
    print(f"many lights scene, {n:5d} ranged: {t:.2f} ms, {t / four:.2f}x the 4-light frame, "
          f"of which assigning them {runs[f'BM_LanternAssignment/{n}']:.3f} ms")
PY
