#include "exact/volume.h"

#include <CGAL/Exact_rational.h>
#include <CGAL/Mpzf.h>

namespace meshpro::exact {

double exact_volume(const Mesh& mesh) {
  // Summed in CGAL's Mpzf, an exact multiprecision float: products and sums of doubles are exact
  // in it without the gcds of a rational, and no lazy-number expression tree builds up (the
  // kernel's lazy numbers summed over a million faces overflow the stack when destroyed).
  CGAL::Mpzf six_volume = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_fan_triangle(f, [&](Index ia, Index ib, Index ic) {
      const Vec3 &a = mesh.position(ia), &b = mesh.position(ib), &c = mesh.position(ic);
      const CGAL::Mpzf ax(a.x), ay(a.y), az(a.z), bx(b.x), by(b.y), bz(b.z), cx(c.x), cy(c.y), cz(c.z);
      // a . (b x c): six times the signed volume of the tetrahedron (0, a, b, c).
      six_volume = six_volume + (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx));
    });
  }
  CGAL::Exact_rational volume;  // zero, as the export requires
  six_volume.export_to_mpq_t(volume.get_mpq_t());
  volume /= 6;
  return CGAL::to_double(volume);
}

}  // namespace meshpro::exact
