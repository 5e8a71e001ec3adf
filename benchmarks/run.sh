#!/usr/bin/env bash
# Runs every benchmark in one run from one commit and writes the whole report: results.csv, RESULTS.md
# and the plots.
#   benchmarks/run.sh [--quick] [--out DIR] [--no-install] [--report-only]
# Full mode (about an hour on 2 cores) installs the peers that are programs of their own when they
# are missing (Debian's blender and python3-matplotlib, npm's manifold-3d) and writes the report
# into benchmarks/ (RESULTS.md, plots/): a rerun rewrites it. Quick mode (small inputs, 2
# repetitions) is what ctest runs: it installs nothing, uses the peers that are there, and writes
# into DIR (default build/benchmarks-quick). --report-only measures nothing: it redraws the report and
# the plots from the results.csv of the last run in DIR, with that run's date and commit.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
top="$(dirname "$here")"
bin="${MESHPRO_BUILD_DIR:-$top/build}"
quick=""
out=""
install=1
report_only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick="--quick" ;;
    --out) out="$2"; shift ;;
    --no-install) install="" ;;
    --report-only) report_only=1 ;;
    *) echo "usage: $0 [--quick] [--out DIR] [--no-install] [--report-only]" >&2; exit 1 ;;
  esac
  shift
done
[ -n "$quick" ] && install=""
if [ -z "$out" ]; then
  out="$bin/benchmarks-results"
  [ -n "$quick" ] && out="$bin/benchmarks-quick"
fi
report="$out"
[ -z "$quick" ] && report="$here"
work="$out/work"
csv="$out/results.csv"
reps=5
[ -n "$quick" ] && reps=2
notes="$out/peer-notes.txt"
run_info="$out/run-info.txt"
mkdir -p "$report/plots"
if [ -n "$report_only" ]; then
  [ -f "$csv" ] && [ -f "$run_info" ] || { echo "benchmarks: no earlier run in $out to report" >&2; exit 1; }
else
  rm -rf "$work" && mkdir -p "$work"
  echo "operation,input,input_faces,tool,median_seconds,peak_rss_mb,output_faces,repetitions,status,quality,notes,input_bytes,page_faults,operation_mb,double_meshes_mb" > "$csv"
  : > "$notes"
  # What the report's header says of this run: the code measured, whatever changes later.
  {
    echo "date: $(date -u +%Y-%m-%d)"
    echo "commit: $(git -C "$top" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$top" diff --quiet HEAD -- . ':!*.md' ':!benchmarks/plots' 2>/dev/null || echo ' (with uncommitted changes to the code)')"
  } > "$run_info"

  # The peers that are programs of their own, installed here and not by the test set-up.
  as_root=()
  [ "$(id -u)" -ne 0 ] && as_root=(sudo)
  peers="$bin/benchmark-peers"
  manifold="$peers/node_modules/manifold-3d"
  if [ -n "$install" ]; then
    missing=()
    command -v blender > /dev/null || missing+=(blender)
    /usr/bin/python3 -c "import matplotlib" 2> /dev/null || missing+=(python3-matplotlib)
    if [ ${#missing[@]} -gt 0 ]; then
      echo "benchmarks: installing ${missing[*]}"
      "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null ||
        echo "benchmarks: could not install ${missing[*]}: their rows are skipped" >&2
    fi
    if [ ! -f "$manifold/manifold.js" ] && command -v npm > /dev/null; then
      mkdir -p "$peers"
      (cd "$peers" && npm install --silent --no-audit --no-fund manifold-3d@3.5.4 > /dev/null) ||
        echo "benchmarks: could not install manifold-3d: its rows are skipped" >&2
    fi
  fi

  shared=""
  [ -d "$top/../shared/meshes/real" ] && shared="$(cd "$top/../shared/meshes/real" && pwd)"
  args=($quick --reps "$reps" --csv "$csv" --work "$work")
  [ -n "$shared" ] && args+=(--shared "$shared")
  for program in bench_io bench_ops bench_simplify bench_peers; do
    "$bin/benchmarks/$program" "${args[@]}"
  done

  # The booleans' peers that run as programs of their own, on the pairs bench_peers wrote. Blender's
  # output is checked by meshpro's exact checks (-infojson), as meshpro checks its own.
  # (Python's code starts at column 0: python3 -c refuses an indented first line.)
  validity() {
    "$bin/meshpro" "$1" /dev/null -infojson 2>&1 >/dev/null | /usr/bin/python3 -c '
import json, sys
r = json.loads(sys.stdin.readline())
read = r.get("repairs_on_reading", {})
parts = ["closed" if r["closed"] and r["boundary_edges"] == 0 else "open (%d boundary edges)" % r["boundary_edges"]]
for key, what in (("split_nonmanifold_edges", "non-manifold edges"), ("self_intersections", "crossing face pairs"),
                  ("zero_area_faces", "zero-area faces"), ("dropped_degenerate_faces", "faces with a repeated corner")):
    value = read.get(key, r.get(key, 0))
    if value: parts.append("%d %s" % (value, what))
print("; ".join(parts))'
  }
  have_node=""
  [ -f "$manifold/manifold.js" ] && command -v node > /dev/null && have_node=1
  [ -z "$have_node" ] && echo "Manifold (npm manifold-3d) not installed: its rows are missing." >> "$notes"
  command -v blender > /dev/null || echo "Blender not installed: its rows are missing." >> "$notes"
  if [ -f "$work/peer-pairs.txt" ]; then
    while IFS=$'\t' read -r name first second ops; do
      faces=$(( $(sed -n 2p "$first" | cut -d' ' -f2) + $(sed -n 2p "$second" | cut -d' ' -f2) ))
      for op in ${ops//,/ }; do
        if [ -n "$have_node" ]; then
          MANIFOLD_3D="$manifold" node "$here/peers/manifold_boolean.mjs" "$first" "$second" "$op" "$name" "$reps" "$csv" ||
            echo "$op,$name,$faces,Manifold boolean,0,0,0,$reps,failed,," >> "$csv"
        fi
        if command -v blender > /dev/null; then
          if [ "$faces" -gt 1000000 ]; then
            echo "Blender skipped on $name ($faces faces): one boolean takes minutes." >> "$notes"
            continue
          fi
          result="$work/blender-$op.off"
          line="$(blender -b --factory-startup -noaudio --python "$here/peers/blender_boolean.py" -- "$first" "$second" \
            "$op" "$reps" "$result" 2> /dev/null | sed -n 's/^blender_boolean: //p')" || line=""
          if [ -n "$line" ]; then
            read -r seconds out_faces peak <<< "$line"
            echo "$op,$name,$faces,Blender exact,$seconds,$peak,$out_faces,$reps,ok,,$(validity "$result" | tr ',' ';')" >> "$csv"
          else
            echo "$op,$name,$faces,Blender exact,0,0,0,$reps,failed,," >> "$csv"
          fi
          echo "  $op $name Blender exact: ${line:-failed}"
        fi
      done
    done < "$work/peer-pairs.txt"
  fi

  # Whole-process figures: reading, building and writing included, as a user sees them.
  if [ -z "$quick" ] && [ -x /usr/bin/time ]; then
    for input in "$work/sphere-1.3M.off" ${shared:+"$shared/big/stanford-bunny_mid2.ply"}; do
      [ -f "$input" ] || continue
      name="$(basename "${input%.*}")"
      faces="$("$bin/meshpro" "$input" /dev/null -info | sed -n 's/^faces: \([0-9]*\).*/\1/p')"
      /usr/bin/time -v "$bin/meshpro" "$input" "$work/process-out.ply" 2> "$work/time.txt"
      wall="$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt" | awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }')"
      rss="$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")"
      echo "whole process: read + write PLY,$name,$faces,meshpro,$wall,$(awk "BEGIN { print $rss / 1024 }"),$faces,1,ok,," >> "$csv"
    done
  fi

fi

rm -f "$report"/plots/*.png
/usr/bin/python3 -c "import matplotlib" 2> /dev/null && /usr/bin/python3 "$here/plot_results.py" "$csv" "$report/plots"
mode=full
[ -n "$quick" ] && mode=quick
{
  echo "# meshpro benchmarks"
  echo
  sed 's/^/- /' "$run_info"
  echo "- machine: $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo), $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
  echo "- mode: $mode; medians of $reps runs, each case in its own process (peak MB is that process's, input included, the program's own code not: benchmarks/README.md)"
  echo
  "$bin/benchmarks/bench_report" "$csv" "$notes" --plots "$report/plots"
} > "$report/RESULTS.md"
echo "benchmarks: wrote $csv and $report/RESULTS.md"
