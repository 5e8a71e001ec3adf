#pragma once
// Volumes computed exactly (CGAL's exact kernel on GMP rationals) and rounded once, for checks
// where the double sum's cancellation error would hide the answer, e.g. volume identities.
#include "approx/mesh/mesh.h"

namespace meshpro::exact {

// Signed volume enclosed by the faces (fan-triangulated), exact up to the final rounding.
// Meaningful for closed meshes.
double exact_volume(const Mesh& mesh);

}  // namespace meshpro::exact
