#!/usr/bin/env bash
# scripts/batch.sh on a folder of a few good meshes and one malformed file: one output per good
# mesh, one CSV row per file (the malformed one with exit 2 and its error line), and a rerun that
# skips what is done.
#   tests/cli/batch_test.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
work=$build/batch-test
rm -rf "$work"
mkdir -p "$work/in/sub"
fail() { echo "batch_test: $*" >&2; exit 1; }
cp "$root/tests/data/meshes/cos426/cube.off" "$root/tests/data/meshes/cos426/ico.off" "$work/in/"
cp "$root/tests/data/meshes/real/nonmanifold/fan3.obj" "$work/in/sub/fan, 3.obj"  # a comma in the name
cp "$root/tests/data/malformed/index_out_of_range.off" "$work/in/sub/bad.off"
echo "not a mesh" > "$work/in/notes.txt"

MESHPRO=$build/meshpro bash "$root/scripts/batch.sh" -j 2 "$work/in" "$work/out" -- -splitfaces > "$work/log.txt"
report=$work/out/report.csv
[ "$(head -n 1 "$report")" = "file,exit_code,seconds,error,vertices,faces,closed,manifold,exact_crossings,volume" ] ||
  fail "unexpected header: $(head -n 1 "$report")"
[ "$(tail -n +2 "$report" | wc -l)" -eq 4 ] || fail "expected 4 rows:\n$(cat "$report")"
for f in cube.off ico.off "sub/fan, 3.obj"; do [ -s "$work/out/$f" ] || fail "no output for $f"; done
[ ! -e "$work/out/sub/bad.off" ] || fail "the malformed input left an output"
grep -q '^"cube.off",0,[0-9.]*,"",20,30,true,true,0,1' "$report" || fail "cube row: $(grep cube "$report")"
grep -q '^"sub/bad.off",2,[0-9.]*,".*bad.off:6: vertex index 3 is out of range' "$report" ||
  fail "malformed row: $(grep bad "$report")"
grep -q '^"sub/fan, 3.obj",0,.*,false,true,0,null$' "$report" || fail "open mesh row: $(grep fan "$report")"
grep -q "4 inputs, 3 written, 1 failed" "$work/log.txt" || fail "summary: $(cat "$work/log.txt")"

# Resumable: a rerun touches nothing that is done.
stamp=$(stat -c %Y.%N "$work/out/cube.off")
sleep 1
MESHPRO=$build/meshpro bash "$root/scripts/batch.sh" "$work/in" "$work/out" -- -splitfaces > /dev/null
[ "$(stat -c %Y.%N "$work/out/cube.off")" = "$stamp" ] || fail "the rerun redid cube.off"
[ "$(tail -n +2 "$report" | wc -l)" -eq 4 ] || fail "the rerun changed the rows"
echo "batch_test: 4 rows, 3 outputs, the malformed file exit 2, the rerun skipped them"
