#!/usr/bin/env bash
# Installs what is needed, builds and runs the whole test suite.
# PHONG_SANITIZE=1 builds with clang, AddressSanitizer and UndefinedBehaviorSanitizer in build-asan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
if [[ ${PHONG_SANITIZE:-0} == 1 ]]; then
  dir=build-asan
  bash scripts/build.sh "$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHONG_SANITIZE=ON
  # intercept_tls_get_addr=0: clang 14's __tls_get_addr interceptor can misread the dynamic TLS
  # of the dlopen'ed GL driver, and LeakSanitizer's tracer then crashes at exit now and then.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
else
  dir=build
  bash scripts/build.sh "$dir"
fi
ctest --test-dir "$dir" --output-on-failure -j2
