// The exact volumes: of a double mesh (exact/volume.h) and of an exact one (exact/exact_mesh.h),
// with the sign of an exact mesh's volume that orients solids.
#include "exact/volume.h"

#include <CGAL/Mpzf.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "exact/exact_mesh_impl.h"

namespace meshpro::exact {

ExactVolumeSums::ExactVolumeSums(size_t shells) : of_doubles(shells, CGAL::Mpzf(0)), of_others(shells, Rational(0)) {}

void ExactVolumeSums::add(Index shell, const Vec3& a, const Vec3& b, const Vec3& c) {
  const CGAL::Mpzf ax(a.x), ay(a.y), az(a.z), bx(b.x), by(b.y), bz(b.z), cx(c.x), cy(c.y), cz(c.z);
  // a . (b x c)
  of_doubles[shell] =
      of_doubles[shell] + (ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx));
}

void ExactVolumeSums::add(Index shell, const Point& a, const Point& b, const Point& c) {
  std::array<double, 3> da, db, dc;
  if (known_doubles(a, da) && known_doubles(b, db) && known_doubles(c, dc))
    return add(shell, Vec3{da[0], da[1], da[2]}, Vec3{db[0], db[1], db[2]}, Vec3{dc[0], dc[1], dc[2]});
  const Rational ax = CGAL::exact(a.x()), ay = CGAL::exact(a.y()), az = CGAL::exact(a.z());
  const Rational bx = CGAL::exact(b.x()), by = CGAL::exact(b.y()), bz = CGAL::exact(b.z());
  const Rational cx = CGAL::exact(c.x()), cy = CGAL::exact(c.y()), cz = CGAL::exact(c.z());
  of_others[shell] += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
}

std::vector<Rational> ExactVolumeSums::volumes() const {
  std::vector<Rational> out(of_doubles.size());
  for (size_t s = 0; s < out.size(); ++s) {
    Rational doubles;  // zero, as the export requires
    of_doubles[s].export_to_mpq_t(doubles.get_mpq_t());
    out[s] = (doubles + of_others[s]) / 6;
  }
  return out;
}

double exact_volume(const Mesh& mesh) {
  ExactVolumeSums sum(1);
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_fan_triangle(
        f, [&](Index a, Index b, Index c) { sum.add(0, mesh.position(a), mesh.position(b), mesh.position(c)); });
  return CGAL::to_double(sum.volumes()[0]);
}

ExactScalar exact_volume(const ExactMesh& exact_mesh) {
  const SurfaceMesh& mesh = exact_mesh.impl().surface();
  // Triangles whose corners are doubles (most of a boolean's result) take the Mpzf sum.
  ExactVolumeSums sum(1);
  for (auto f : mesh.faces()) {
    const auto h0 = mesh.halfedge(f);
    const Point& a = mesh.point(mesh.target(h0));
    for (auto h = mesh.next(h0); mesh.next(h) != h0; h = mesh.next(h))
      sum.add(0, a, mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
  }
  return ExactScalar(std::make_shared<const ExactScalar::Impl>(ExactScalar::Impl{sum.volumes()[0]}));
}

namespace {
// The sum of the faces' triple products in doubles, and the bound past which its sign is the exact
// sum's: n eps times the sum of the terms' magnitudes with a wide margin, plus what the widths of
// interval approximations can change.
struct FilteredVolumeSum {
  double sum = 0, magnitude = 0, width_error = 0;
  // c: a triangle's corners' coordinates; width and largest, of their intervals (0 for doubles).
  void add(const double c[9], double width = 0, double largest = 0) {
    // Each of the term's six products moves by at most width x largest per factor.
    width_error += 6 * width * (2 * largest + width) * (largest + width);
    const double ax = c[0], ay = c[1], az = c[2], bx = c[3], by = c[4], bz = c[5], cx = c[6], cy = c[7], cz = c[8];
    sum += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    magnitude += std::fabs(ax) * (std::fabs(by * cz) + std::fabs(bz * cy)) +
                 std::fabs(ay) * (std::fabs(bz * cx) + std::fabs(bx * cz)) +
                 std::fabs(az) * (std::fabs(bx * cy) + std::fabs(by * cx));
  }
  // 1 or -1, or 0 when the doubles do not decide it.
  int sign() const {
    const double bound = 1e-6 * magnitude + 2 * width_error + 1e-300;  // far above n eps for any mesh in memory
    return sum > bound ? 1 : sum < -bound ? -1 : 0;
  }
};
}  // namespace

// Each group's sign: its double sum's where that decides it, else its exact sum's, which
// add_undecided(exact, signs) fills with the triangles of the groups whose sign is still 0.
template <class AddUndecided>
std::vector<int> settled_signs(const std::vector<FilteredVolumeSum>& sums, AddUndecided add_undecided) {
  std::vector<int> signs(sums.size());
  for (size_t g = 0; g < sums.size(); ++g) signs[g] = sums[g].sign();
  if (std::find(signs.begin(), signs.end(), 0) == signs.end()) return signs;
  ExactVolumeSums exact(sums.size());
  add_undecided(exact, signs);
  const std::vector<Rational> volumes = exact.volumes();
  for (size_t g = 0; g < sums.size(); ++g)
    if (signs[g] == 0) signs[g] = CGAL::sign(volumes[g]);
  return signs;
}

// The sign of the enclosed volume, per group of faces: from doubles when their error bound cannot
// change it, exactly otherwise (only the undecided groups' faces summed again). The doubles are the
// midpoints of the points' interval approximations: reading those makes no lazy numbers, and for
// points that are doubles they are exact.
std::vector<int> volume_signs(const SurfaceMesh& mesh, const std::vector<Index>& group_of_face, size_t groups) {
  std::vector<FilteredVolumeSum> sums(groups);
  auto corners_of = [&](SurfaceMesh::Face_index f) {
    const auto h = mesh.halfedge(f);
    return std::array<const Point*, 3>{&mesh.point(mesh.source(h)), &mesh.point(mesh.target(h)),
                                       &mesh.point(mesh.target(mesh.next(h)))};
  };
  for (auto f : mesh.faces()) {
    const std::array<const Point*, 3> t = corners_of(f);
    double c[9], width = 0, largest = 0;
    for (int k = 0; k < 3; ++k) {
      const auto& a = t[k]->approx();
      const CGAL::Interval_nt<false> xyz[3] = {a.x(), a.y(), a.z()};
      for (int i = 0; i < 3; ++i) {
        c[3 * k + i] = 0.5 * (xyz[i].inf() + xyz[i].sup());
        width = std::max(width, xyz[i].sup() - xyz[i].inf());
        largest = std::max({largest, std::fabs(xyz[i].inf()), std::fabs(xyz[i].sup())});
      }
    }
    sums[group_of_face[f]].add(c, width, largest);
  }
  return settled_signs(sums, [&](ExactVolumeSums& exact, const std::vector<int>& signs) {
    for (auto f : mesh.faces())
      if (signs[group_of_face[f]] == 0) {
        const std::array<const Point*, 3> t = corners_of(f);
        exact.add(group_of_face[f], *t[0], *t[1], *t[2]);
      }
  });
}

std::vector<int> volume_signs(const Mesh& mesh, const std::vector<Index>& group_of_face, size_t groups) {
  std::vector<FilteredVolumeSum> sums(groups);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const Vec3 &p = mesh.position(a), &q = mesh.position(b), &r = mesh.position(c);
      const double corners[9] = {p.x, p.y, p.z, q.x, q.y, q.z, r.x, r.y, r.z};
      sums[group_of_face[f]].add(corners);
    });
  }
  return settled_signs(sums, [&](ExactVolumeSums& exact, const std::vector<int>& signs) {
    for (Index f = 0; f < mesh.num_faces(); ++f)
      if (signs[group_of_face[f]] == 0)
        mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
          exact.add(group_of_face[f], mesh.position(a), mesh.position(b), mesh.position(c));
        });
  });
}

int volume_sign(const SurfaceMesh& mesh) {
  return volume_signs(mesh, std::vector<Index>(mesh.number_of_faces() + mesh.number_of_removed_faces(), 0), 1)[0];
}

int volume_sign(const Mesh& mesh) { return volume_signs(mesh, std::vector<Index>(mesh.num_faces(), 0), 1)[0]; }

}  // namespace meshpro::exact
