#pragma once
// -simplify: quadric-error edge-collapse decimation (Garland and Heckbert, SIGGRAPH 1997).
#include <cstddef>

#include "approx/mesh/mesh.h"

namespace meshpro {

struct SimplifyReport {
  size_t collapsed = 0;
  size_t skipped = 0;  // collapse attempts refused (would break manifoldness or flip a face)
};

// Collapses edges in order of quadric error, each to the point minimizing the sum of its
// endpoints' quadrics (or the best of the endpoints and midpoint where that is singular), until at
// most fraction x the original faces remain or no valid collapse is left. The mesh stays manifold
// (link condition, no face turned over) and its boundaries are kept by boundary-plane quadrics of
// high weight. Throws std::invalid_argument for f outside [0, 1] and PreconditionError for non-triangle faces.
SimplifyReport simplify(Mesh& mesh, double fraction);

}  // namespace meshpro
