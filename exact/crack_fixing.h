#pragma once
// Stitching cracks (-fixcracks): boundary vertices within a tolerance are merged, boundary vertices
// lying on a boundary edge within it are inserted into that edge (T-junctions), and the mesh is
// rebuilt, so a mesh cut into pieces along seams becomes one surface. No point is constructed:
// merged vertices take the position of one of them. Which vertex lies within the tolerance of
// which is decided exactly on the doubles (squared distances compared in exact arithmetic), and the
// stitched faces are checked exactly: stitching that would make a face zero-area, or make faces
// cross that did not, is refused.
#include <cstddef>

#include "approx/mesh/mesh.h"

namespace meshpro::exact {

struct CrackReport {
  size_t merged_vertices = 0;  // boundary vertices merged into another one
  size_t t_junctions = 0;      // boundary vertices inserted into a boundary edge
  size_t boundary_loops_before = 0;
  size_t boundary_loops_after = 0;
  BuildReport rebuild;  // what rebuilding the stitched mesh repaired
};

// `tolerance` is absolute and must be positive (std::invalid_argument otherwise). Throws
// PreconditionError, leaving the mesh as it was, when a stitched face would have zero area or
// more face pairs at the stitched rims would cross than crossed there before.
CrackReport fix_cracks(Mesh& mesh, double tolerance);

}  // namespace meshpro::exact
