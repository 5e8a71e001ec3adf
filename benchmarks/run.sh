#!/usr/bin/env bash
# Runs every benchmark program and writes results.csv and RESULTS.md into the output folder.
#   benchmarks/run.sh [--quick] [--out DIR]     (default DIR: build/benchmarks-results)
# Full mode takes several minutes; quick mode (small inputs, 2 repetitions) is what ctest runs.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
top="$(dirname "$here")"
bin="${MESHPRO_BUILD_DIR:-$top/build}"
quick=""
out="$bin/benchmarks-results"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick="--quick" ;;
    --out) out="$2"; shift ;;
    *) echo "usage: $0 [--quick] [--out DIR]" >&2; exit 1 ;;
  esac
  shift
done
mkdir -p "$out/work"
csv="$out/results.csv"
echo "operation,input,input_faces,tool,median_seconds,peak_rss_mb,output_faces,repetitions,status,quality" > "$csv"
shared=""
[ -d "$top/../shared/meshes/real" ] && shared="$(cd "$top/../shared/meshes/real" && pwd)"
args=($quick --csv "$csv" --work "$out/work")
[ -n "$shared" ] && args+=(--shared "$shared")

for program in bench_io bench_ops bench_simplify bench_peers; do
  "$bin/benchmarks/$program" "${args[@]}"
done

# Whole-process figures: reading, building and writing included, as a user sees them.
if [ -z "$quick" ] && [ -x /usr/bin/time ]; then
  for input in "$out/work/sphere-1.3M.off" ${shared:+"$shared/big/stanford-bunny_mid2.ply"}; do
    [ -f "$input" ] || continue
    name="$(basename "${input%.*}")"
    faces="$("$bin/meshpro" "$input" /dev/null -info | sed -n 's/^faces: \([0-9]*\).*/\1/p')"
    /usr/bin/time -v "$bin/meshpro" "$input" "$out/work/process-out.ply" 2> "$out/work/time.txt"
    wall="$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$out/work/time.txt" | awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }')"
    rss="$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$out/work/time.txt")"
    echo "whole process: read + write PLY,$name,$faces,meshpro,$wall,$(awk "BEGIN { print $rss / 1024 }"),$faces,1,ok," >> "$csv"
  done
fi

{
  echo "# meshpro benchmarks"
  echo
  echo "- date: $(date -u +%Y-%m-%d)"
  echo "- machine: $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo), $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
  echo "- commit: $(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "- mode: ${quick:-full}; medians of $( [ -n "$quick" ] && echo 2 || echo 5 ) runs, each case in its own process (peak MB is that process's, input included)"
  echo
  "$bin/benchmarks/bench_report" "$csv"
} > "$out/RESULTS.md"
echo "benchmarks: wrote $csv and $out/RESULTS.md"
