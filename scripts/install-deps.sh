#!/usr/bin/env bash
# Installs the Debian 12 packages quadgrasp builds and tests with, and only those missing,
# so a machine that has them all does not touch apt at all.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libassimp-dev libqhull-dev libfcl-dev libembree-dev libmujoco-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
