#!/usr/bin/env bash
# Builds and runs the post effects benchmark, then prints per effect what it adds to the frame,
# that against its passes drawn alone (at most 1.1x: an effect costs its passes and no more),
# and the frame with it over the frame without (the engine's bloom: at most 1.25x).
# Usage: bench/effect_ratios.sh [BUILD_DIR=build-bench]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-bench}
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHONG_BENCH=ON -DPHONG_TESTS=OFF >/dev/null
cmake --build "$dir" --target phong_bench_effects >/dev/null
"$dir/bench/phong_bench_effects" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$dir/effects.json" --benchmark_out_format=json >/dev/null
python3 - "$dir/effects.json" <<'PY'
import json, sys
def base_name(run_name):
    return "/".join(p for p in run_name.split("/") if not p.startswith("min_time:") and p != "real_time")
medians = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
for key, what in (("real_time", "wall time"), ("all_threads_cpu_ms", "CPU time, all threads")):
    runs = {base_name(b["run_name"]): b[key] for b in medians}
    plain = runs["BM_Frame/none"]
    print(f"{what}: default scene, 960x720, no effect: {plain:.2f} ms")
    for name, t in runs.items():
        if not name.startswith("BM_Frame/") or name == "BM_Frame/none":
            continue
        effect = name[len("BM_Frame/"):]
        passes = runs[f"BM_Passes/{effect}"]
        added = t - plain
        print(f"  {effect:24s} frame {t:7.2f} ms ({t / plain:.2f}x), adds {added:6.2f} ms; "
              f"its passes alone {passes:6.2f} ms: {added / passes:.2f}x")
PY
