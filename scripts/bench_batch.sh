#!/usr/bin/env bash
# Objects per second of `quadgrasp batch` on a folder of meshes at --jobs 1 and 2, with the
# run's CPU time (docs/benchmarks-batch.md):  scripts/bench_batch.sh [FOLDER] [REPEATS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
folder=${1:-$root/../shared/data/meshes/ycb}
repeats=${2:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for rep in $(seq "$repeats"); do
  for jobs in 1 2; do
    rm -rf "$out/run"
    /usr/bin/time -o "$out/time" -f "%e %U %S" \
      "$root/build/quadgrasp" batch "$folder" --out "$out/run" --jobs "$jobs" 2>/dev/null || true
    n=$(wc -l < "$out/run/summary.jsonl")
    read -r wall user sys < "$out/time"
    awk -v n="$n" -v w="$wall" -v c="$(echo "$user + $sys" | bc)" -v j="$jobs" -v r="$rep" \
      -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
        printf "jobs %d run %d: %d objects, %.2f s wall = %.2f objects/s; CPU %.2f s (%.2f s/object); load average %s\n",
               j, r, n, w, n / w, c, c / n, load }'
  done
done
