#!/usr/bin/env bash
# The house rules a reader relies on (docs/layout.md): approx/ includes nothing of ours above it,
# exact/ and voxel/ are blind to each other and to cli/ and viewer/, CGAL appears only in exact/ and
# OpenVDB only in voxel/ (tests and benchmarks aside), and no source file exceeds 700 lines.
set -uo pipefail
cd "$(dirname "$0")/.."
failures=0
fail() { echo "layout: $*"; failures=$((failures + 1)); }
sources() { git ls-files "$@" 2>/dev/null | grep -E '\.(cpp|h)$'; }

check_includes() {  # folder, then the patterns its files may not include
  local folder="$1"; shift
  for pattern in "$@"; do
    hits="$(sources "$folder" | xargs -r grep -nE "^#include [<\"]$pattern" || true)"
    [ -n "$hits" ] && fail "$folder includes $pattern: $(echo "$hits" | head -3 | tr '\n' ' ')"
  done
}
check_includes approx/ exact/ voxel/ cli/ viewer/ CGAL/ openvdb/
check_includes exact/ voxel/ cli/ viewer/ openvdb/
check_includes voxel/ exact/ cli/ viewer/ CGAL/
check_includes cli/ viewer/ CGAL/ openvdb/
check_includes viewer/ CGAL/ openvdb/

while read -r lines file; do
  [ "$file" = total ] && continue
  [ "$lines" -gt 700 ] && fail "$file has $lines lines (at most 700)"
done < <(sources | xargs wc -l)

# Every source folder of approx/ has its tests in the mirrored folder.
for folder in $(git ls-files 'approx/*.cpp' | xargs -n1 dirname | sort -u); do
  [ -d "tests/$folder" ] || fail "tests/$folder is missing: the tests mirror the source folders"
done

[ "$failures" -eq 0 ] && echo "layout: the includes, the libraries' places, file sizes and test folders follow docs/layout.md"
exit $((failures > 0))
