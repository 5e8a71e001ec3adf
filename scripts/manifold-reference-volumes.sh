#!/usr/bin/env bash
# Writes tests/data/reference/manifold_boolean_volumes.tsv: Manifold's volumes of A u B, A n B, A - B
# and B - A for every shipped boolean pair, the reference the exact tests compare with (they read the
# file and never need npm or node). Run it again when a pair is added; it installs npm's manifold-3d
# (the version the benchmarks use) into build/benchmark-peers unless MANIFOLD_3D names one.
#   scripts/manifold-reference-volumes.sh [BUILD_DIR]
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$top/build}"
manifold="${MANIFOLD_3D:-$bin/benchmark-peers/node_modules/manifold-3d}"
if [ ! -f "$manifold/manifold.js" ]; then
  mkdir -p "$bin/benchmark-peers"
  (cd "$bin/benchmark-peers" && npm install --silent --no-audit --no-fund manifold-3d@3.5.4 > /dev/null)
fi
meshes="$top/tests/data/meshes"
out="$top/tests/data/reference/manifold_boolean_volumes.tsv"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cube=real/booleans/cgal_coplanar_cube
pairs=(
  "real/booleans/ballA_ballB/ballA.off real/booleans/ballA_ballB/ballB.off"
  "real/booleans/ember582/ember582_A_thingi79741.obj real/booleans/ember582/ember582_B_thingi65004.obj"
  "real/booleans/manifold_generic_twin_7081/Generic_Twin_7081.1.t0_left.obj real/booleans/manifold_generic_twin_7081/Generic_Twin_7081.1.t0_right.obj"
  "real/booleans/manifold_havocglass8/Havocglass8_left.obj real/booleans/manifold_havocglass8/Havocglass8_right.obj"
  "real/booleans/manifold_offset34/Offset3.obj real/booleans/manifold_offset34/Offset4.obj"
  "real/booleans/manifold_perturb3/perturb3A.obj real/booleans/manifold_perturb3/perturb3B.obj"
  "real/booleans/manifold_self_intersect/self_intersectA.obj real/booleans/manifold_self_intersect/self_intersectB.obj"
  "real/booleans/manifold_union_difference/UnionDifference1.obj real/booleans/manifold_union_difference/UnionDifference2.obj"
  "real/booleans/mcut_042/src-mesh042.off real/booleans/mcut_042/cut-mesh042.off"
  "real/booleans/mcut_052/src-mesh052.off real/booleans/mcut_052/cut-mesh052.off"
  "real/booleans/mcut_057/src-mesh057.off real/booleans/mcut_057/cut-mesh057.off"
)
for other in coplanar_with_cube coplanar_with_cube2 coplanar_with_cube4 cube_on_cube_edge cube_on_cube_corner \
  edge_tangent_to_cube; do
  pairs+=("$cube/cube.off $cube/$other.off")
done

{
  echo "# Manifold's volumes of the four booleans of each shipped pair (npm manifold-3d@3.5.4, written by"
  echo "# scripts/manifold-reference-volumes.sh). Operands are paths under tests/data/meshes; status is"
  echo "# Manifold's for the operands (a result is a reference only where it is NoError). Manifold rounds"
  echo "# the input to float32 and collapses faces it finds degenerate: volume(A) and volume(B), the"
  echo "# operands as Manifold built them, show how far that moved each pair."
  echo "# Manifold's JavaScript build cannot resolve an operand's own crossings (processOverlaps is not"
  echo "# exposed): it counts a region an operand covers twice twice. Such operands ('crossings removed')"
  echo "# are given to it after meshpro's -fixintersections, the solid meshpro's booleans take them for."
  printf 'A\tB\toperands\tstatus\tvolume(A)\tvolume(B)\tunion\tintersection\tA-B\tB-A\n'
  for pair in "${pairs[@]}"; do
    read -r first second <<< "$pair"
    operands="as shipped"
    for side in a b; do
      [ "$side" = a ] && path="$meshes/$first" || path="$meshes/$second"
      if "$bin/meshpro" "$path" /dev/null -info 2>&1 | grep -q '^self-intersections: [1-9]'; then
        "$bin/meshpro" "$path" "$work/$side.off" -fixintersections 2> /dev/null
        operands="crossings removed"
      else
        "$bin/meshpro" "$path" "$work/$side.off"
      fi
    done
    printf '%s\t%s\t%s\t%s\n' "$first" "$second" "$operands" \
      "$(MANIFOLD_3D="$manifold" node "$top/benchmarks/peers/manifold_volumes.mjs" "$work/a.off" "$work/b.off")"
  done
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
