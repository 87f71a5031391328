#!/usr/bin/env bash
# Are two builds' plans the same? Plans the demo, every YCB scan of the shared corpus (with
# its mass, and with --mass 1.5 --support lowest) and the corpus's other meshes (in the unit
# each needs, at the default density) with both programs and compares the JSONs
# byte for byte without their `timing` lines; with `big`, also /tmp/ell_100k.stl and
# /tmp/ell_1m.stl (tests/reliability/make_ellipsoid_stl.py). With --close, numbers need only
# agree to 1e-9 relative (scripts/plan_diff.py; the rest exactly). Prints DIFF lines and exits
# 1 on any difference.
#   scripts/compare_plans.sh [--close] OLD/quadgrasp NEW/quadgrasp [big]
set -uo pipefail
close=0
if [ "${1:-}" = --close ]; then
  close=1
  shift
fi
old=$1 new=$2
root="$(cd "$(dirname "$0")/.." && pwd)"
corpus="$(cd "${QUADGRASP_SHARED_MESH_DIR:-$root/../shared/data/meshes}" && pwd)"
ycb="$corpus/ycb"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
status=0
compare() {  # NAME PLAN_ARGS...
  local name=$1
  shift
  "$old" plan "$@" -o "$out/old_$name.json" >/dev/null 2>&1
  local old_status=$?
  "$new" plan "$@" -o "$out/new_$name.json" >/dev/null 2>&1
  local new_status=$?
  local same=1
  if [ "$close" = 1 ]; then
    /usr/bin/python3 "$root/scripts/plan_diff.py" "$out/old_$name.json" "$out/new_$name.json" \
      >"$out/diff" || same=0
    [ "$same" = 1 ] && echo "$name: $(head -1 "$out/diff")"
  elif ! cmp -s <(grep -v -e '_s"' -e '"file": ' "$out/old_$name.json") <(grep -v -e '_s"' -e '"file": ' "$out/new_$name.json"); then
    same=0
  fi
  if [ "$old_status" != "$new_status" ] || [ "$same" = 0 ]; then
    echo "DIFF $name (exit $old_status, $new_status)"
    status=1
  fi
}
compare demo
for dir in "$ycb"/*/; do
  name=$(basename "$dir")
  [ -f "$dir/nontextured.stl" ] || continue
  mass=$(grep "^$name," "$ycb/masses.csv" | cut -d, -f2)
  compare "$name" "$dir/nontextured.stl" --mass "${mass:-0.3}"
  compare "${name}_lowest" "$dir/nontextured.stl" --mass 1.5 --support lowest
done
# The other folders' meshes: path and unit (the corpus README: several are not in metres).
while read -r path unit; do
  [ -f "$corpus/$path" ] || continue
  compare "$(echo "$path" | tr / _)" "$corpus/$path" --unit "$unit"
done <<'LIST'
bullet3/banana.obj m
bullet3/bunny.obj m
bullet3/mug.obj m
bullet3/teddy.obj cm
bullet3/torus.obj in
cgal/elephant.off m
cgal/fandisk.off m
mujoco/mug.obj cm
mujoco/stanford_bunny.obj m
npm_bunny/bunny.obj cm
LIST
if [ "${3:-}" = big ]; then
  compare ell_100k /tmp/ell_100k.stl --unit m
  compare ell_1m /tmp/ell_1m.stl --unit m
fi
if [ "$status" = 0 ]; then
  [ "$close" = 1 ] && echo "all plans agree" || echo "all plans identical"
fi
exit "$status"
