#pragma once
// Edge-queue remeshing: -splitlongedges and -collapseshortedges. Both work on a private editable
// polygon structure with a priority queue of edges (O(n log n)) and rebuild the shared mesh once
// at the end.
#include <cstddef>

#include "approx/mesh.h"

namespace meshpro {

// Splits edges longer than max_length at their midpoints, longest first, until none is longer.
// A triangle on a split edge becomes two triangles through the opposite corner; a larger polygon
// gains the midpoint as a corner. Returns the number of splits. Throws UsageError for a
// non-positive or non-finite max_length.
size_t split_long_edges(Mesh& mesh, double max_length);

struct CollapseReport {
  size_t collapsed = 0;
  size_t skipped_nonmanifold = 0;  // would have joined two sheets (link condition) or pinched a boundary
  size_t skipped_flip = 0;         // would have turned a face over or made it degenerate
};

// Collapses edges shorter than min_length to their midpoints, shortest first, until none is
// shorter, except where a collapse would break manifoldness or flip a face: those are skipped and
// counted. Triangles on a collapsed edge disappear; larger polygons lose a corner.
// Throws UsageError for a negative or non-finite min_length.
CollapseReport collapse_short_edges(Mesh& mesh, double min_length);

}  // namespace meshpro
