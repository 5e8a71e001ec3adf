#!/usr/bin/env bash
# run_target.sh FUZZER FORMAT DATA_DIR RUNS|--seconds N
# Seeds the corpus from the shipped meshes of that format and the malformed corpus, then fuzzes.
# A crash leaves its input as crash-* in the corpus folder: copy it into tests/data/malformed/.
set -euo pipefail
fuzzer="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; format="$2"; data="$3"; budget="$4"
corpus="$(dirname "$fuzzer")/corpus-$format"
mkdir -p "$corpus"
case "$format" in
  image) patterns=("*.png" "*.ppm" "*.jpg") ;;
  arguments) patterns=() ;;
  *) patterns=("*.$format") ;;
esac
for p in "${patterns[@]}"; do
  find "$data/meshes" "$data/malformed" "$data/shapes" -name "$p" -size -200k -exec cp -n {} "$corpus/" \; 2>/dev/null || true
done
if [ "$format" = arguments ]; then
  printf 'in.off\nout.off\n-rotate\n1\n0\n0\n0\n0\n0\n1\n-smooth' > "$corpus/seed1"
  printf 'a.obj\n-\n-bezier\ngrid.off\n4\n4\n-v\n-seed\n7' > "$corpus/seed2"
fi
if [ "${5:-}" = "" ] && [ "$budget" != "--seconds" ]; then
  limit=(-runs="$budget")
else
  limit=(-max_total_time="${5:-60}")
fi
cd "$(dirname "$fuzzer")"
# Any sanitizer report is a failure, not a warning.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
exec "$fuzzer" "${limit[@]}" -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$corpus"
