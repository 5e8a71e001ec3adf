#pragma once
// The -info report: the mesh report of approx/ plus the exact self-intersection count of exact/.
#include <iosfwd>

#include "approx/mesh/mesh.h"

namespace meshpro::cli {

// Writes "key: value" lines. `input_repairs` is printed when non-null and non-empty.
void print_info(const Mesh& mesh, std::ostream& out, const BuildReport* input_repairs);
// The same facts as one JSON object on one line (for scripts: scripts/batch.sh's report). Keys:
// vertices, edges, faces, boundary_edges, boundary_loops, components, closed, manifold_in_file,
// self_intersections, euler_characteristic, genus, area, volume (null when not closed),
// bounding_box {min, max}, repairs_on_reading (each BuildReport count by name, when read).
void print_info_json(const Mesh& mesh, std::ostream& out, const BuildReport* input_repairs);

}  // namespace meshpro::cli
