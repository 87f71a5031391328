#!/usr/bin/env bash
# Rewrites tests/data/golden/results.json, the segmentation and plans of the demo model and the
# soup can that tests/plan/test_golden.cpp compares against. Run it only when results change
# on purpose (and say why in the commit); a refactor must pass the test unchanged.
#   scripts/regenerate-golden.sh [BUILD_DIR]   (default build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir="${1:-$root/build}"
cmake --build "$build_dir" -j2 --target quadgrasp_cli test_plan
QUADGRASP_REGENERATE_GOLDEN=1 "$build_dir/tests/test_plan" --gtest_filter='Golden.*'
git -C "$root" diff --stat -- tests/data/golden/results.json
