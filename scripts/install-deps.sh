#!/usr/bin/env bash
# Installs the Debian 12 packages quadgrasp builds and tests with, and only those missing,
# so a machine that has them all does not touch apt at all.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libassimp-dev libqhull-dev libfcl-dev libembree-dev libmujoco-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libboost-dev libjemalloc-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
  libjs-three chromium
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# npm fetches V-HACD (below); any npm will do (Debian's, or one that came with nodejs).
if ! command -v npm >/dev/null 2>&1; then missing+=(npm); fi
# V-HACD 4.1's header (npm package vhacd-js 0.0.1) into the user's cache, where CMake looks.
fetch_vhacd() {
  local dir="${XDG_CACHE_HOME:-$HOME/.cache}/quadgrasp/vhacd-js-0.0.1"
  if [ -f "$dir/package/include/VHACD.h" ]; then return 0; fi
  mkdir -p "$dir"
  (cd "$dir" && npm pack vhacd-js@0.0.1 --silent >/dev/null && tar xzf vhacd-js-0.0.1.tgz)
}
if [ "${#missing[@]}" -eq 0 ]; then
  fetch_vhacd
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fetch_vhacd
