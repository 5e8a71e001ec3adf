#!/usr/bin/env bash
# The gallery's quick run renders an image for every registered operation and the animation;
# an operation without an entry fails it before anything is rendered.
#   tests/viewer/gallery_test.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
out=$build/gallery-quick
rm -rf "$out"
fail() { echo "gallery_test: $*" >&2; exit 1; }

# An entries file without -translate: refused at once, naming it.
without=$build/gallery-entries-without-translate.txt
grep -v '^translate ' "$root/viewer/gallery/entries.txt" > "$without"
if bash "$root/scripts/gallery.sh" "$build" "$out-missing" --quick --entries "$without" 2> "$build/gallery-missing.err"; then
  fail "a missing entry was not refused"
fi
grep -q -- "-translate" "$build/gallery-missing.err" || fail "the refusal does not name -translate: $(cat "$build/gallery-missing.err")"
[ ! -e "$out-missing/index.html" ] || fail "a page was written despite the missing entry"

bash "$root/scripts/gallery.sh" "$build" "$out" --quick
mapfile -t operations < <("$build/meshpro" -help | awk '/^operations/ {on = 1; next} /^flags/ {on = 0} on && $1 ~ /^-/ {print substr($1, 2)}')
[ ${#operations[@]} -gt 30 ] || fail "only ${#operations[@]} operations listed by meshpro -help"
for op in "${operations[@]}"; do
  image=$out/images/${op}_0.png
  [ -s "$image" ] || fail "-$op has no image ($image)"
  head -c 8 "$image" | od -An -c | grep -q 'P   N   G' || fail "$image is not a PNG"
  grep -q "images/${op}_0.png" "$out/index.html" || fail "the page does not show -$op's image"
  grep -q "<code>meshpro .* -$op" "$out/index.html" || fail "the page does not show -$op's command line"
done
# A caption's counts, as -info gives them for the input of -translate (spot.obj).
caption="input <code>meshes/real/clean/spot.obj</code><br>2930 vertices, 8784 edges, 5856 faces</figcaption>"
grep -qF "$caption" "$out/index.html" ||
  fail "spot.obj's caption is not '2930 vertices, 8784 edges, 5856 faces': $(grep -o 'spot.obj</code><br>[^<]*' "$out/index.html" | head -1)"
grep -q "acTL" "$out/images/truncate_animation.png" || fail "the animation is not an animated PNG"
grep -q "truncate_animation.png" "$out/index.html" || fail "the page does not show the animation"
echo "gallery_test: ${#operations[@]} operations each rendered, animation written"
