#!/usr/bin/env bash
# meshstress with its default seed: 100 cases through the exact path, none invalid, and the
# report, the page and every case's inputs and results where it says.
#   tests/cli/meshstress_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
out=$build/meshstress-test
rm -rf "$out"
fail() { echo "meshstress_test: $*" >&2; exit 1; }
"$build/meshstress" "$out" -cases 100 > "$out.log" || fail "exit $?: $(tail -n 3 "$out.log")"
last=$(tail -n 1 "$out.log")
[ "$last" = "meshstress: 100 cases, 100 valid, 0 refused, 0 invalid" ] || fail "last line: $last"
[ -s "$out/report.md" ] && [ -s "$out/index.html" ] || fail "no report or page"
[ "$(find "$out/results" -mindepth 1 -maxdepth 1 -type d | wc -l)" -eq 100 ] || fail "not 100 case folders"
for f in A.off B.off exact_union.off exact_intersect.off exact_a_minus_b.off exact_b_minus_a.off; do
  [ -s "$out/results/rotate_generic_1e-15/$f" ] || fail "no $f for rotate_generic_1e-15"
done
grep -q "| tiny rigid motions of shipped pairs | 32 | 32 | 0 | 0 |" "$out/report.md" || fail "the motions row: $(grep motions "$out/report.md" | head -1)"
grep -q -- "-subtract $out/results/share_edge/A.off" "$out/report.md" || fail "no command line to redo B - A of share_edge"
# A bad option is a usage error.
if "$build/meshstress" "$out-bad" -method fast 2> "$out.err"; then fail "-method fast was accepted"; fi
grep -q "^meshstress: error: -method must be" "$out.err" || fail "$(cat "$out.err")"
echo "meshstress_test: $last"
