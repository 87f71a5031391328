#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (in build-fuzz/) and runs each for a bounded time.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     default 60
# Seeds come from tests/data and fuzz/seeds/<target>/; findings land in build-fuzz/findings/.
# A finding becomes a regression test: add the input to tests/data/bad/ with the error it must get.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
"$root/scripts/install-deps.sh"
if ! command -v clang++ >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libclang-rt-14-dev
fi
build="$root/build-fuzz"
CXX=clang++ CC=clang cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQUADGRASP_FUZZ=ON \
  -DQUADGRASP_BUILD_TESTS=OFF -DQUADGRASP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "${QUADGRASP_JOBS:-$(nproc)}" --target $(cd "$root/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')
mkdir -p "$build/findings"
targets=${QUADGRASP_FUZZ_TARGETS:-$(cd "$root/fuzz" && ls fuzz_*.cpp | sed 's/\.cpp$//')}
status=0
for name in $targets; do
  corpus="$build/corpus/$name"
  mkdir -p "$corpus"
  if [ -d "$root/fuzz/seeds/$name" ]; then cp -n "$root/fuzz/seeds/$name"/* "$corpus"/ 2>/dev/null || true; fi
  echo "fuzz: $name for ${seconds}s" >&2
  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$root/scripts/lsan.supp" "$build/fuzz/$name" "$corpus" -max_total_time="$seconds" -max_len=65536 \
    -rss_limit_mb=4096 -timeout=10 -artifact_prefix="$build/findings/$name-" -print_final_stats=1 \
    2>"$build/$name.log" || { echo "fuzz: $name found a problem: see $build/$name.log" >&2; status=1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/$name.log" >&2 || true
done
exit $status
