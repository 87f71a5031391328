#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole suite.
#   scripts/test.sh [CTEST_ARGS...]              the Release build
#   scripts/test.sh --sanitize [CTEST_ARGS...]   the same suite under ASan + UBSan
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$root/build"
build_args=()
if [ "${1:-}" = "--sanitize" ]; then
  shift
  build_dir="$root/build-sanitize"
  build_args=(--sanitize)
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  # Leaks inside Assimp on its own error paths (a corpus file triggers one): see the file.
  export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi
"$root/scripts/build.sh" "${build_args[@]}"
jobs=$(nproc 2>/dev/null || echo 2)
cd "$build_dir"
ctest --output-on-failure -j "$jobs" "$@"
