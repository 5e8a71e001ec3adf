#pragma once
// The -info report: the mesh report of approx/ plus the exact self-intersection count of exact/.
#include <iosfwd>

#include "approx/mesh.h"

namespace meshpro::cli {

// Writes "key: value" lines. `input_repairs` is printed when non-null and non-empty.
void print_info(const Mesh& mesh, std::ostream& out, const BuildReport* input_repairs);

}  // namespace meshpro::cli
