#!/usr/bin/env bash
# Draw time of a `quadgrasp view` page in headless Chromium (software WebGL, as screenshot.sh):
# the page's own record of its first frame (ms since navigation start, <body
# data-first-frame-ms>), read back with --dump-dom.
#   scripts/viewer_timing.sh VIEW.html [RUNS]     prints each run's ms, then the median
set -euo pipefail
page=$(realpath "$1")
runs=${2:-5}
command -v chromium >/dev/null 2>&1 || { echo "viewer_timing: chromium is not installed" >&2; exit 3; }
times=()
for _ in $(seq "$runs"); do
  profile=$(mktemp -d)
  ms=$(chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader \
    --user-data-dir="$profile" --window-size=1280,800 --dump-dom "file://$page" 2>/dev/null |
    grep -o 'data-first-frame-ms="[0-9.]*"' | grep -o '[0-9.]\+' || true)
  rm -rf "$profile"
  [ -n "$ms" ] || { echo "viewer_timing: the page drew no frame" >&2; exit 1; }
  echo "first frame: $ms ms"
  times+=("$ms")
done
printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print "median: " a[int((NR+1)/2)] " ms of " NR " runs"}'
