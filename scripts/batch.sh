#!/usr/bin/env bash
# Runs meshpro on every mesh file under a folder, in parallel, with GNU parallel as the engine:
#   scripts/batch.sh [-j N] [--sshloginfile F] IN_DIR OUT_DIR -- OPS...
# Each input IN_DIR/a/b.off is written to OUT_DIR/a/b.off; OUT_DIR/report.csv gets one row per
# input: file, exit code, seconds, the error line, and the result's counts (from -infojson).
# All cores by default; -j N chooses; --sshloginfile F spreads the jobs over those machines (they
# must see the same paths). Rerunning skips the inputs already done; Ctrl-C leaves no partial
# output (meshpro writes through a temporary). MESHPRO overrides the binary (build/meshpro).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
meshpro=${MESHPRO:-$root/build/meshpro}
usage() { echo "usage: scripts/batch.sh [-j N] [--sshloginfile F] IN_DIR OUT_DIR -- OPS..." >&2; exit 1; }

parallel_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    -j) [ $# -ge 2 ] || usage; parallel_args+=(-j "$2"); shift 2 ;;
    --sshloginfile) [ $# -ge 2 ] || usage; parallel_args+=(--sshloginfile "$2"); shift 2 ;;
    --) break ;;
    -*) usage ;;
    *) break ;;
  esac
done
[ $# -ge 3 ] || usage
in_dir=$(cd "$1" && pwd) || usage
out_dir=$2
[ "$3" = "--" ] || usage
shift 3
command -v parallel > /dev/null || { echo "batch: GNU parallel is missing (scripts/setup.sh installs it)" >&2; exit 1; }
[ -x "$meshpro" ] || { echo "batch: $meshpro is not an executable (build first, or set MESHPRO)" >&2; exit 1; }
case "$meshpro" in /*) ;; */*) meshpro=$(cd "$(dirname "$meshpro")" && pwd)/$(basename "$meshpro") ;; esac
mkdir -p "$out_dir/.rows"
out_dir=$(cd "$out_dir" && pwd)

# One input: run it, and write its row atomically (a row file exists only for a finished input,
# which is what makes a rerun skip it).
run_one() {
  local meshpro=$1 in_dir=$2 out_dir=$3 relative=$4
  shift 4
  local row="$out_dir/.rows/$(printf '%s' "$relative" | md5sum | cut -c1-32).csv"
  [ -e "$row" ] && return 0
  mkdir -p "$(dirname "$out_dir/$relative")"
  local err
  err=$(mktemp)
  local start end code=0
  start=$(date +%s.%N)
  "$meshpro" "$in_dir/$relative" "$out_dir/$relative" "$@" -infojson 2> "$err" || code=$?
  end=$(date +%s.%N)
  # 126, 127: the binary could not be run here (a remote machine without it): no row, so a rerun retries.
  if [ "$code" -eq 126 ] || [ "$code" -eq 127 ]; then cat "$err" >&2; rm -f "$err"; return "$code"; fi
  local json error
  json=$(grep '^{' "$err" | tail -n 1 || true)
  error=$(grep '^meshpro: error: ' "$err" | head -n 1 | sed 's/^meshpro: error: //' || true)
  rm -f "$err"
  field() { printf '%s' "$json" | sed -n "s/.*\"$1\": \\([^,}]*\\).*/\\1/p"; }
  csv() { printf '"%s"' "$(printf '%s' "$1" | sed 's/"/""/g')"; }
  local seconds
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
  {
    csv "$relative"; printf ',%s,%s,' "$code" "$seconds"; csv "$error"
    if [ -n "$json" ]; then
      printf ',%s,%s,%s,%s,%s,%s\n' "$(field vertices)" "$(field faces)" "$(field closed)" \
        "$(field manifold_in_file)" "$(field self_intersections)" "$(field volume)"
    else
      printf ',,,,,,\n'
    fi
  } > "$row.tmp"
  mv "$row.tmp" "$row"
}
export -f run_one

cd "$in_dir"
find . -type f \( -iname '*.off' -o -iname '*.obj' -o -iname '*.ply' -o -iname '*.stl' -o -iname '*.ray' \) \
  -printf '%P\n' | sort |
  parallel --will-cite -q --halt never "${parallel_args[@]}" --env run_one run_one "$meshpro" "$in_dir" "$out_dir" {} "$@"

{
  echo "file,exit_code,seconds,error,vertices,faces,closed,manifold,exact_crossings,volume"
  find "$out_dir/.rows" -name '*.csv' -exec cat {} + | sort
} > "$out_dir/report.csv.tmp"
mv "$out_dir/report.csv.tmp" "$out_dir/report.csv"
rows=$(($(wc -l < "$out_dir/report.csv") - 1))
failed=$(grep -cE '^"([^"]|"")*",[1-9]' "$out_dir/report.csv" || true)
echo "batch: $rows inputs, $((rows - failed)) written, $failed failed; report in $out_dir/report.csv"
