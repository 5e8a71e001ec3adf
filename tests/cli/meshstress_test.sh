#!/usr/bin/env bash
# meshstress with its default seed: 200 cases through the exact path (the named ones, 100 of boxes
# on a coarse grid, one in ten of them rotated, and tiny motions of the shipped pairs), none invalid,
# and the report, the page and every case's inputs and results where it says. Snap rounding does not
# yet converge on the rotated boxes (issue "From exact to doubles"): the 10 are refused, never
# written wrong; the count is pinned so that a change in it is seen.
#   tests/cli/meshstress_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
out=$build/meshstress-test
rm -rf "$out"
fail() { echo "meshstress_test: $*" >&2; exit 1; }
"$build/meshstress" "$out" -cases 200 > "$out.log" || fail "exit $?: $(tail -n 3 "$out.log")"
last=$(tail -n 1 "$out.log")
[ "$last" = "meshstress: 200 cases, 190 valid, 10 refused, 0 invalid" ] || fail "last line: $last"
[ -s "$out/report.md" ] && [ -s "$out/index.html" ] || fail "no report or page"
[ "$(find "$out/results" -mindepth 1 -maxdepth 1 -type d | wc -l)" -eq 200 ] || fail "not 200 case folders"
grep -q "| boxes on a coarse grid | 90 | 90 | 0 | 0 |" "$out/report.md" || fail "the boxes row: $(grep 'coarse grid |' "$out/report.md" | head -1)"
grep -q "| boxes on a coarse grid, rotated | 10 | 0 | 10 | 0 |" "$out/report.md" || fail "the rotated boxes row: $(grep 'grid, rotated' "$out/report.md" | head -1)"
[ -s "$out/results/boxes_0_"*/exact_self_union_a.off ] || fail "no self-union for boxes_0"
for f in A.off B.off exact_union.off exact_intersect.off exact_a_minus_b.off exact_b_minus_a.off; do
  [ -s "$out/results/rotate_generic_1e-15/$f" ] || fail "no $f for rotate_generic_1e-15"
done
grep -q "| tiny rigid motions of shipped pairs | 32 | 32 | 0 | 0 |" "$out/report.md" || fail "the motions row: $(grep motions "$out/report.md" | head -1)"
grep -q -- "-subtract $out/results/share_edge/A.off" "$out/report.md" || fail "no command line to redo B - A of share_edge"
# A bad option is a usage error.
if "$build/meshstress" "$out-bad" -method fast 2> "$out.err"; then fail "-method fast was accepted"; fi
grep -q "^meshstress: error: -method must be" "$out.err" || fail "$(cat "$out.err")"
echo "meshstress_test: $last"
