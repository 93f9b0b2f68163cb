#!/usr/bin/env bash
# After `cmake --install`, phong finds its shaders and default scene under the prefix.
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
cd "$prefix"
"$prefix/bin/phong" check >/dev/null
"$prefix/bin/phong" render --size 96x72 -o "$prefix/frame.png"
test -s "$prefix/frame.png"
echo "installed phong renders its default scene"
