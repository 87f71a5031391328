#!/usr/bin/env bash
# Wall time of `plan` for several builds, run alternately: per program the least (and the
# median) `timing` total of RUNS runs, the least per stage, the least process wall time and the
# largest peak resident memory (/usr/bin/time).
#   scripts/plan_timing.sh RUNS "PROGRAM..." MESH [PLAN_ARGS...]
#   scripts/plan_timing.sh 7 "old/quadgrasp build/quadgrasp" soup.stl --mass 0.349
set -euo pipefail
runs=$1 programs=$2 mesh=$3
shift 3
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for ((i = 0; i < runs; ++i)); do
  k=0
  for p in $programs; do
    /usr/bin/time -f "%e %M" -o "$out/time" "$p" plan "$mesh" "$@" -o "$out/plan.json" \
      >/dev/null 2>&1 || true
    /usr/bin/python3 - "$out/plan.json" "$out/time" >>"$out/rows_$k" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timing"]
wall, peak = open(sys.argv[2]).read().split()
print(t["total_s"], t["load_s"], t["model_s"], t["segment_s"], t["candidates_s"],
      t["rating_s"], wall, peak)
PY
    k=$((k + 1))
  done
done
k=0
for p in $programs; do
  /usr/bin/python3 - "$p" "$out/rows_$k" <<'PY'
import sys
rows = [list(map(float, line.split())) for line in open(sys.argv[2])]
least = [min(c) for c in zip(*rows)]
median = sorted(r[0] for r in rows)[len(rows) // 2]
print("%s: total %.4f s (median %.4f), load %.4f, model %.4f, segment %.4f, candidates %.4f, "
      "rating %.4f; process %.2f s, peak %.0f MB"
      % (sys.argv[1], least[0], median, *least[1:7], max(r[7] for r in rows) / 1024))
PY
  k=$((k + 1))
done
