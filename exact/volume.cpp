#include "exact/volume.h"

#include <CGAL/Exact_rational.h>

namespace meshpro::exact {

namespace {
// The GMP rational that CGAL's exact kernel computes with.
using Exact = CGAL::Exact_rational;
}  // namespace

double exact_volume(const Mesh& mesh) {
  // Summed in the exact rational type directly, not in the kernel's lazy numbers: a long running
  // sum of those builds an expression tree whose destruction overflows the stack.
  Exact six_volume = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_fan_triangle(f, [&](Index ia, Index ib, Index ic) {
      const Vec3 &a = mesh.position(ia), &b = mesh.position(ib), &c = mesh.position(ic);
      const Exact ax(a.x), ay(a.y), az(a.z), bx(b.x), by(b.y), bz(b.z), cx(c.x), cy(c.y), cz(c.z);
      // a . (b x c): six times the signed volume of the tetrahedron (0, a, b, c).
      six_volume += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    });
  }
  return CGAL::to_double(six_volume / Exact(6));
}

}  // namespace meshpro::exact
