#!/usr/bin/env bash
# The gallery: for every registered operation, meshpro on a shipped mesh with one to three
# settings (viewer/gallery/entries.txt), input and outputs rendered by meshview, on one static
# HTML page with the exact command lines and the -info counts; plus an animation of -truncate
# with t from 0 to 0.5. Generated into OUT_DIR (the build target `gallery` uses build/gallery).
#
#   scripts/gallery.sh BUILD_DIR OUT_DIR [--quick] [--entries FILE]
#
# --quick renders only each operation's first setting and a 3-frame animation (the test's run).
# Exits 1 when a registered operation has no entry (before rendering anything) or produced no
# image, naming it.
set -euo pipefail
original_args=("$@")
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 2 ] || { echo "usage: scripts/gallery.sh BUILD_DIR OUT_DIR [--quick] [--entries FILE]" >&2; exit 1; }
build=$(cd "$1" && pwd)
out=$2
shift 2
quick=0
entries=$root/viewer/gallery/entries.txt
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --entries) entries=$2; shift ;;
    *) echo "gallery: unknown option $1" >&2; exit 1 ;;
  esac
  shift
done
# meshview needs a display: without one, the whole script runs again under Xvfb.
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1024x1024x24" bash "$0" "${original_args[@]}"
fi

meshpro=$build/meshpro
meshview=$build/meshview
assemble=$build/assemble_apng
data=$root/tests/data
for tool in "$meshpro" "$meshview" "$assemble"; do
  [ -x "$tool" ] || { echo "gallery: $tool is not built (cmake --build $build)" >&2; exit 1; }
done
mkdir -p "$out/images" "$out/meshes"
out=$(cd "$out" && pwd)

html_escape() { sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g'; }
trim() { sed -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//'; }
# "8 vertices, 12 edges, 6 faces": the leading count of each of -info's three lines.
counts() { "$meshpro" "$1" /dev/null -info | sed -n 's/^\(vertices\|edges\|faces\): \([0-9][0-9]*\).*/\2 \1/p' | paste -sd, - | sed 's/,/, /g'; }

# render MESH KEYS IMAGE: one 800 x 800 frame of MESH with the display keys pressed.
render() {
  local keys=()
  [ -n "$2" ] && keys=(-keys "$2")
  "$meshview" "$1" "${keys[@]}" -output_image "$3" -exit_immediately
}

mapfile -t operations < <("$meshpro" -help | awk '/^operations/ {on = 1; next} /^flags/ {on = 0} on && $1 ~ /^-/ {print substr($1, 2)}')
entry_of() { awk -F'|' -v op="$1" '$0 !~ /^[[:space:]]*#/ { name = $1; gsub(/[[:space:]]/, "", name); if (name == op) print }' "$entries"; }
# Every registered operation needs an entry: checked before anything is rendered.
unlisted=()
for op in "${operations[@]}"; do [ -n "$(entry_of "$op")" ] || unlisted+=("-$op"); done
if [ ${#unlisted[@]} -gt 0 ]; then
  echo "gallery: registered operations without an entry in $entries: ${unlisted[*]}" >&2
  exit 1
fi
page=$out/index.html.partial
{
  cat <<'HTML'
<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>meshpro: every operation</title>
<style>
body { font-family: sans-serif; margin: 2em; background: #fafafa; color: #222; }
section { margin-bottom: 2.5em; }
.row { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; width: 270px; }
figure img { width: 270px; height: 270px; border: 1px solid #ccc; }
figcaption { font-size: 0.8em; }
code { font-size: 0.85em; word-break: break-all; }
pre { font-size: 0.8em; background: #eee; padding: 0.5em; }
.error { color: #b00; }
</style></head><body>
<h1>meshpro: every operation</h1>
<p>Each row: the input, then the result of each command line (as run from the repository's top folder), rendered by <code>meshview -output_image</code>; counts from <code>meshpro -info</code>.</p>
HTML
} > "$page"

missing=()
declare -A rendered_inputs=()
for op in "${operations[@]}"; do
  line=$(entry_of "$op")
  input=$(echo "$line" | cut -d'|' -f2 | trim)
  keys=$(echo "$line" | cut -d'|' -f3 | trim)
  IFS=';' read -r -a settings <<< "$(echo "$line" | cut -d'|' -f4-)"
  [ ${#settings[@]} -eq 0 ] && settings=("")
  [ "$quick" = 1 ] && settings=("${settings[0]}")
  help=$("$meshpro" -help | awk -v op="-$op" '$1 == op {sub(/^ *-[a-z]+ +/, ""); print}' | html_escape)

  input_key="$input|$keys"
  if [ -z "${rendered_inputs[$input_key]:-}" ]; then
    image=images/input_$(echo "$input_key" | md5sum | cut -c1-10).png
    render "$data/$input" "$keys" "$out/$image"
    rendered_inputs[$input_key]=$image
  fi
  {
    echo "<section id=\"$op\"><h2>-$op</h2><p>$(echo "$help" | sed "s/^-$op *//")</p><div class=\"row\">"
    echo "<figure><img src=\"${rendered_inputs[$input_key]}\" alt=\"input\"><figcaption>input <code>$input</code><br>$(counts "$data/$input")</figcaption></figure>"
  } >> "$page"
  produced=0
  for k in "${!settings[@]}"; do
    setting=$(echo "${settings[$k]}" | trim | sed "s|@data/|$data/|g")
    read -r -a words <<< "$setting"
    result=meshes/${op}_$k.off
    image=images/${op}_$k.png
    # The command as run, from the repository's top folder.
    shown="meshpro tests/data/$input $(basename "$result") -$op $(echo "${settings[$k]}" | trim | sed 's|@data/|tests/data/|g')"
    start=$(date +%s%N)
    if report=$("$meshpro" "$data/$input" "$out/$result" "-$op" "${words[@]}" 2> "$out/stderr.txt"); then
      seconds=$(awk -v ns=$(( $(date +%s%N) - start )) 'BEGIN {printf "%.2f", ns / 1e9}')
      render "$out/$result" "$keys" "$out/$image"
      produced=$((produced + 1))
      {
        echo "<figure><img src=\"$image\" alt=\"-$op\"><figcaption><code>$(echo "$shown" | html_escape)</code><br>$(counts "$out/$result") ($seconds s)"
        [ -n "$report" ] && echo "<pre>$(echo "$report" | html_escape)</pre>"
        echo "</figcaption></figure>"
      } >> "$page"
    else
      echo "<figure><figcaption><code>$(echo "$shown" | html_escape)</code><br><span class=\"error\">$(html_escape < "$out/stderr.txt")</span></figcaption></figure>" >> "$page"
    fi
  done
  echo "</div></section>" >> "$page"
  [ "$produced" -gt 0 ] || missing+=("-$op (no setting succeeded: $(head -1 "$out/stderr.txt"))")
done
rm -f "$out/stderr.txt"

# The animation: -truncate on the cube as t goes from 0 to 0.5 and back.
frames=()
steps=$([ "$quick" = 1 ] && echo 2 || echo 20)
for i in $(seq 0 "$steps"); do
  t=$(awk -v i="$i" -v n="$steps" 'BEGIN {printf "%.4f", 0.5 * i / n}')
  "$meshpro" "$data/meshes/cos426/cube.off" "$out/meshes/truncate_frame.off" -truncate "$t"
  frame=$out/images/truncate_frame_$(printf '%02d' "$i").png
  render "$out/meshes/truncate_frame.off" E "$frame"
  frames+=("$frame")
done
for ((i = ${#frames[@]} - 2; i > 0; i--)); do frames+=("${frames[$i]}"); done
"$assemble" "$out/images/truncate_animation.png" 80 "${frames[@]}"
cat >> "$page" <<HTML
<section id="animation"><h2>-truncate, t from 0 to 0.5</h2><div class="row">
<figure><img src="images/truncate_animation.png" alt="-truncate animation"><figcaption>animated PNG: <code>meshpro cube.off frame.off -truncate t</code>, ${#frames[@]} frames</figcaption></figure>
</div></section>
</body></html>
HTML
mv "$page" "$out/index.html"

if [ ${#missing[@]} -gt 0 ]; then
  echo "gallery: ${#missing[@]} operations have no image:" >&2
  printf '  %s\n' "${missing[@]}" >&2
  exit 1
fi
echo "gallery: ${#operations[@]} operations, written to $out/index.html"
