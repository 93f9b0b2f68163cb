#!/usr/bin/env bash
# Fuzzes the pure parsers (RM.txt, SM.txt, EM.txt, NFG, TGA, OBJ, glTF) with libFuzzer, one
# target after another.
#
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET=60] [TARGET...]   (targets: rm sm em nfg tga obj gltf)
#
# Builds the fuzz_<target> executables in build-fuzz (clang, -DPHONG_FUZZ=ON), seeds each from the shared corpus, scenes/ and tests/bad/, and runs it for SECONDS_PER_TARGET seconds.
# Crashes, leaks and timeouts land in fuzz-artifacts/<target>-*. Exits non-zero if any target failed.
set -euo pipefail

SECONDS_PER_TARGET="${1:-60}"
# Optional: the targets to run (default all), e.g. scripts/fuzz.sh 60 obj gltf
shift || true
TARGETS=("$@")
[ "${#TARGETS[@]}" -gt 0 ] || TARGETS=(rm sm em nfg tga obj gltf)
if ! [[ "$SECONDS_PER_TARGET" =~ ^[0-9]+$ ]] || [ "$SECONDS_PER_TARGET" -lt 1 ]; then
  echo "usage: $0 [SECONDS_PER_TARGET=60] [TARGET...]" >&2
  exit 2
fi

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
CORPUS="$ROOT/../shared/corpus"  # i.e. "$(dirname "$0")/../../shared/corpus"
BUILD="$ROOT/build-fuzz"
ARTIFACTS="$ROOT/fuzz-artifacts"
MAX_SEED_BYTES=$((1024 * 1024))

cd "$ROOT"

echo "== building fuzz targets in $BUILD"
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ -f "$BUILD/CMakeCache.txt" ]; then generator=(); fi
cmake -S "$ROOT" -B "$BUILD" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++ -DPHONG_FUZZ=ON \
  -DPHONG_TESTS=OFF >/dev/null
cmake --build "$BUILD" --target "${TARGETS[@]/#/fuzz_}"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/phong-fuzz.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$ARTIFACTS"

SEARCH=()
if [ -d "$CORPUS" ]; then
  SEARCH+=("$CORPUS")
else
  echo "note: no shared corpus at $CORPUS; seeding from the repository only"
fi
for d in scenes tests/bad tests/fuzz-regressions; do
  [ -d "$ROOT/$d" ] && SEARCH+=("$ROOT/$d")
done

# copy_seeds TARGET FIND-ARGS...: copies every matching file under $SEARCH (up to 1 MiB) into the
# target's seed folder, each under a unique name.
copy_seeds() {
  local target="$1"
  shift
  local dir="$WORK/seeds-$target" n=0 f
  mkdir -p "$dir"
  if [ "${#SEARCH[@]}" -gt 0 ]; then
    while IFS= read -r -d '' f; do
      n=$((n + 1))
      cp "$f" "$dir/seed-$n-$(basename "$f" | tr -c 'A-Za-z0-9._-' '_')"
    done < <(find "${SEARCH[@]}" -type f "$@" -size -$((MAX_SEED_BYTES + 1))c -print0 2>/dev/null)
  fi
  # Regression inputs saved for this target (any name).
  if [ -d "$ROOT/tests/fuzz-regressions/$target" ]; then
    while IFS= read -r -d '' f; do
      n=$((n + 1))
      cp "$f" "$dir/regression-$n"
    done < <(find "$ROOT/tests/fuzz-regressions/$target" -type f -print0)
  fi
  echo "   $target: $n seed file(s) found (hand-made ones are added too)"
}

echo "== building seed corpora in $WORK"
copy_seeds rm -name RM.txt
copy_seeds sm -name SM.txt
copy_seeds em -name EM.txt
copy_seeds nfg -iname '*.nfg'
copy_seeds tga -iname '*.tga'
copy_seeds obj -iname '*.obj'
copy_seeds gltf \( -iname '*.gltf' -o -iname '*.glb' \)

# Small hand-made seeds, so each target has something to start from even without a corpus.
cat >"$WORK/seeds-nfg/handmade-triangle.nfg" <<'NFG'
NrVertices: 3
   0. pos:[0.0, 0.0, 0.0]; norm:[0.0, 0.0, 1.0]; binorm:[0.0, 1.0, 0.0]; tgt:[1.0, 0.0, 0.0]; uv:[0.0, 0.0];
   1. pos:[1.0, 0.0, 0.0]; norm:[0.0, 0.0, 1.0]; binorm:[0.0, 1.0, 0.0]; tgt:[1.0, 0.0, 0.0]; uv:[1.0, 0.0];
   2. pos:[0.0, 1.0, 0.0]; norm:[0.0, 0.0, 1.0]; binorm:[0.0, 1.0, 0.0]; tgt:[1.0, 0.0, 0.0]; uv:[0.0, 1.0];
NrIndices: 3
   0.    0,    1,    2
NFG
cat >"$WORK/seeds-rm/handmade-RM.txt" <<'RM'
#Models: 1
ID 0
FILE "../Resources/Models/Woman1.nfg"

#2D Textures: 1
ID 0
FILE "../Resources/Textures/Woman1.tga"
TILING REPEAT

#Cube Textures: 1
ID 0
FILE "../Resources/Textures/skybox.tga"

#Shaders: 1
ID 0
VS "../Resources/Shaders/TriangleShaderVS.vs"
FS "../Resources/Shaders/TriangleShaderFS.fs"
STATES 2
GL_CULL_FACE
GL_DEPTH_TEST
RM
cat >"$WORK/seeds-sm/handmade-SM.txt" <<'SM'
#Objects: 1

ID 0
MODEL 0
TEXTURES 1
TEXTURE 0
CUBETEXTURES 0
SHADER 0
LIGHTS 1
LIGHT 0
POSITION 0.0, 0.0, 0.0
ROTATION 0.0, 0.0, 0.0
SCALE 1.0, 1.0, 1.0

#LIGHTS
AmbientColor 0.2, 0.2, 0.2
AmbientWeight 0.2
LightsCount: 1

ID 0
POS/DIR 0.0, 10.0, 0.0
TYPE POINT
COLOR 1.0, 1.0, 1.0
MOVING CIRCLE
RADIUS 5.0
SPEED 30.0

#CAMERA
NEAR 0.1
FAR 500.0
FOV 1.0
SPEED 10.0
SM
cat >"$WORK/seeds-em/handmade-EM.txt" <<'EM'
#Shaders: 2
ID 0
VSFile: "..\Shaders\VSEffect.vs"
FSFile: FSBlur.fs
UNIFORM u_step BLUR_STEP
ID 1
VS VSEffect.vs
FS FSDOF.fs

#FBO: 3

#Effects: 1
ID 0
Name DOF
NoPasses: 2
PassID 0 blur
   ShaderID 0
   Textures: 1c, 0, 00
   Target: 2
   OtherData: 3
   5.0
   0.1
   500.0
PassID 0
   ShaderID 1
   ColorTextures: 1, 2, 0
   DepthTextures: 0, 0, 1
   Target: 0
   OtherData: 1.0, 0.1, 500.0, 15.0, 5.0 //Step - Near - Far - Fade - Clarity

Notes: a depth of field in two passes.
EM
# A 2x2 true-colour TGA and the same picture RLE-packed.
printf '\0\0\2\0\0\0\0\0\0\0\0\0\2\0\2\0\30\0\377\0\0\0\377\0\0\0\377\377\377\377' \
  >"$WORK/seeds-tga/handmade-2x2.tga"
printf '\0\0\12\0\0\0\0\0\0\0\0\0\2\0\2\0\40\50\201\377\0\0\377\201\0\377\0\377' \
  >"$WORK/seeds-tga/handmade-2x2-rle.tga"

# A quad and a glTF triangle (its buffer embedded as a data: uri).
cat >"$WORK/seeds-obj/handmade-quad.obj" <<'OBJ'
mtllib quad.mtl
o quad
v -1 0 1
v 1 0 1
v 1 0 -1
v -1 0 -1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 1 0
usemtl tile
f 1/1/1 2/2/1 3/3/1 4/4/1
f -4 -3 -2
OBJ
cat >"$WORK/seeds-gltf/handmade-triangle.gltf" <<'GLTF'
{"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"mesh": 0, "translation": [1, 0, 0], "children": [1]}, {"mesh": 0, "scale": [-1, 1, 1]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
 "buffers": [{"byteLength": 42, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}]}
GLTF

declare -A MAX_LEN=([rm]=65536 [sm]=65536 [em]=65536 [nfg]=65536 [tga]=1048576 [obj]=65536 [gltf]=65536)
declare -A DICT=([rm]=fuzz/rm.dict [sm]=fuzz/sm.dict [em]=fuzz/em.dict [nfg]=fuzz/nfg.dict [tga]= [obj]=fuzz/obj.dict
  [gltf]=fuzz/gltf.dict)
declare -A RESULT SUMMARY
failed=0

for t in "${TARGETS[@]}"; do
  echo "== fuzz_$t for ${SECONDS_PER_TARGET}s"
  corpus="$WORK/corpus-$t"
  mkdir -p "$corpus"
  args=(-max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 -max_len="${MAX_LEN[$t]}"
        -workers=1 -print_final_stats=1 -artifact_prefix="$ARTIFACTS/$t-")
  [ -n "${DICT[$t]}" ] && args+=(-dict="$ROOT/${DICT[$t]}")
  log="$WORK/fuzz_$t.log"
  set +e
  "$BUILD/fuzz/fuzz_$t" "${args[@]}" "$corpus" "$WORK/seeds-$t" 2>&1 | tee "$log" |
    grep -E --line-buffered 'INITED|DONE|ERROR|SUMMARY|==[0-9]+==|Test unit written|runtime error|deadly signal|timeout|leak'
  rc="${PIPESTATUS[0]}"
  set -e
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1 || true)"
  eps="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1 || true)"
  # A run that crashed prints no final stats: fall back on its last status line.
  [ -n "$execs" ] || execs="$(grep -oE '^#[0-9]+' "$log" | tail -n1 | tr -d '#' || true)"
  cov="$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -n1 || true)"
  corp="$(grep -oE 'corp: [0-9]+/[0-9]+[a-zA-Z]*' "$log" | tail -n1 || true)"
  if [ "$rc" -eq 0 ]; then
    RESULT[$t]=ok
  else
    RESULT[$t]="FAILED (exit $rc)"
    failed=1
  fi
  SUMMARY[$t]="executions=${execs:-?} exec/s=${eps:-?} ${cov:-cov: ?} ${corp:-}"
done

echo
echo "== summary (${SECONDS_PER_TARGET}s per target)"
for t in "${TARGETS[@]}"; do
  printf 'fuzz_%-4s %-18s %s\n' "$t" "${RESULT[$t]}" "${SUMMARY[$t]}"
done
if [ "$failed" -ne 0 ]; then
  echo "artifacts (crash/leak/timeout inputs): $ARTIFACTS"
  ls -1 "$ARTIFACTS" 2>/dev/null | sed 's/^/  /'
  exit 1
fi
