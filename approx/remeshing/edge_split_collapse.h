#pragma once
// -splitlongedges and -collapseshortedges: edges split or collapsed in order of length from a
// priority queue (O(n log n)), with the mesh's own Euler operations; the collapse check is shared
// with -simplify.
#include <cstddef>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

// Splits edges longer than max_length at their midpoints, longest first, until none is longer.
// A triangle on a split edge becomes two triangles through the opposite corner; a larger polygon
// gains the midpoint as a corner. Returns the number of splits. max_length must be positive and
// finite (the registry checks it).
size_t split_long_edges(Mesh& mesh, double max_length);

struct CollapseReport {
  size_t collapsed = 0;
  size_t skipped_nonmanifold = 0;  // would have joined two sheets (link condition) or pinched a boundary
  size_t skipped_flip = 0;         // would have turned a face over or made it degenerate
};

// Collapses edges shorter than min_length to their midpoints, shortest first, until none is
// shorter, except where a collapse would break manifoldness or flip a face: those are skipped and
// counted. Triangles on a collapsed edge disappear; larger polygons lose a corner.
CollapseReport collapse_short_edges(Mesh& mesh, double min_length);

// Why collapsing halfedge h (its from-vertex into its to-vertex, placed at `target`) would be
// invalid, if it would: Mesh::is_collapse_ok, then no surviving face may turn over or lose its area.
enum class CollapseVerdict { Ok, BreaksManifold, FlipsFace };
CollapseVerdict check_collapse(const Mesh& mesh, Index h, const Vec3& target);
// The vertices joined to v by an edge, in increasing order: the order the collapse queues are
// refilled in, so that ties of equal cost break the same way every run.
std::vector<Index> sorted_neighbours(const Mesh& mesh, Index v);

}  // namespace meshpro
