#!/usr/bin/env bash
# Installs every Debian package phong needs to build, test, fuzz and benchmark.
# Idempotent: packages already present are left alone; apt-get update runs at most once.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  clang libclang-rt-14-dev            # libFuzzer and sanitizers
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libglm-dev libstb-dev libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libglfw3-dev libimgui-dev
  libspng-dev                         # fast PNG frames
  libavformat-dev libavcodec-dev libavfilter-dev libswscale-dev libavutil-dev  # MP4, WebM, GIF
  libarchive-dev                      # phong share: a scene's files as a .zip
  xvfb xauth xdotool                  # the viewer under a virtual display, keys sent to it
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if ((${#missing[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
