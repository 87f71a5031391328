#!/usr/bin/env bash
# A picture of a `quadgrasp view` page in headless Chromium (Debian's chromium, software WebGL).
#   scripts/screenshot.sh VIEW.html OUT.png [WIDTHxHEIGHT] [FRAGMENT]
# WIDTHxHEIGHT defaults to 1280x800; FRAGMENT (e.g. grasp=2) selects a grasp through the
# page's #grasp=N hook. Exit status 3 when chromium is not installed.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: scripts/screenshot.sh VIEW.html OUT.png [WIDTHxHEIGHT] [FRAGMENT]" >&2
  exit 2
fi
page=$(realpath "$1")
out=$(realpath -m "$2")
size=${3:-1280x800}
fragment=${4:-}
if ! command -v chromium >/dev/null 2>&1; then
  echo "screenshot: chromium is not installed (Debian: apt-get install chromium)" >&2
  exit 3
fi
if [ ! -f "$page" ]; then
  echo "screenshot: $1: no such file" >&2
  exit 2
fi
url="file://$page"
if [ -n "$fragment" ]; then url="$url#$fragment"; fi
# SwiftShader through ANGLE: WebGL without a GPU. A throwaway profile keeps runs independent.
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader \
  --user-data-dir="$profile" --hide-scrollbars --window-size="${size/x/,}" \
  --screenshot="$out" "$url" >/dev/null 2>&1
test -s "$out" || { echo "screenshot: chromium wrote no picture" >&2; exit 1; }
