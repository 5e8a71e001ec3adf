// The rounding's volume bound and the checks that a rounded mesh is the same solid
// (exact/rounding_check.h, and check_same_solid of exact/rounding.h).
#include "exact/rounding_check.h"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "approx/analysis/components.h"
#include "approx/common/errors.h"

namespace meshpro::exact {

// Each vertex's exact point where it is not its doubles, else null.
std::vector<const Point*> exact_point_of_vertex(const Rounding& r) {
  std::vector<const Point*> exact(r.mesh.num_vertices(), nullptr);
  for (const auto& [v, p] : r.exact_points) exact[v] = &p;
  return exact;
}

// The faces with a corner rounding may have moved, each once, ascending.
std::vector<Index> faces_around_moved(const Rounding& r) {
  std::vector<Index> faces;
  for (const auto& [v, p] : r.exact_points)
    r.mesh.for_each_outgoing(v, [&](Index h) {
      if (!r.mesh.is_boundary_halfedge(h)) faces.push_back(r.mesh.face(h));
    });
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

namespace {

// ---- The volume bound -------------------------------------------------------------------------
//
// When the corners of a triangle move linearly from their exact points to their doubles, each by at
// most delta, the signed volume the triangle sweeps is at most delta * |e1 x e2| / 2 at every
// instant, with e1 and e2 two of its edges; each edge grows by at most 2 delta while it moves. So
// it is at most delta (|e1'| + 4 delta)(|e2'| + 4 delta) / 2 in the rounded edge lengths |e'|. A
// closed surface's volume changes by the sum of what its faces sweep, and a point changes sides
// only where some face sweeps through it: the sum bounds both.

using Interval = CGAL::Interval_nt<false>;  // under CGAL::Protect_FPU_rounding
struct IntervalVector {
  Interval x, y, z;
};
Interval det(const IntervalVector& a, const IntervalVector& b, const IntervalVector& c) {
  return a.x * (b.y * c.z - b.z * c.y) + a.y * (b.z * c.x - b.x * c.z) + a.z * (b.x * c.y - b.y * c.x);
}
Rational det(const std::array<Rational, 3>& a, const std::array<Rational, 3>& b, const std::array<Rational, 3>& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The sweep bound of one triangle whose corners moved by at most `delta`, from its rounded corners.
double swept_volume_bound(const Vec3& a, const Vec3& b, const Vec3& c, double delta) {
  if (delta == 0) return 0;
  std::array<double, 3> edge = {distance(a, b), distance(b, c), distance(c, a)};
  std::sort(edge.begin(), edge.end());
  return 0.5 * delta * (edge[0] + 4 * delta) * (edge[1] + 4 * delta);
}

// How far a rounding moved the volume of each shell of a closed mesh, against the bound, computed
// over the faces with a moved corner alone (the others are their exact selves): in intervals about
// a point of the shell, where the change of each triangle's term is expanded in the corners' exact
// displacements so that the large terms cancel before they are rounded; exactly where the interval
// cannot decide.
struct ShellChanges {
  std::vector<double> bound;       // per shell
  std::vector<double> change;      // per shell, to a double
  std::vector<char> within_bound;  // per shell
};

// Each moved vertex's displacement (rounded minus exact), in tight intervals, and a bound on its
// length (0 for the vertices that did not move).
struct Displacements {
  std::vector<IntervalVector> of_vertex;
  std::vector<double> length;
};
Displacements displacements_of(const Rounding& r) {
  Displacements out;
  out.of_vertex.resize(r.mesh.num_vertices());
  out.length.assign(r.mesh.num_vertices(), 0);
  for (const auto& [v, p] : r.exact_points) {
    const Vec3& q = r.mesh.position(v);
    Interval d[3];
    double squared = 0;
    for (int k = 0; k < 3; ++k) {
      d[k] = Interval(CGAL::to_interval(Rational(Rational(q[k]) - CGAL::exact(p.cartesian(k)))));
      const double m = std::max(std::fabs(d[k].inf()), std::fabs(d[k].sup()));
      squared += m * m;
    }
    out.of_vertex[v] = {d[0], d[1], d[2]};
    out.length[v] = std::sqrt(squared) * kBoundSlack;
  }
  return out;
}

// The sweep bound of each shell (all faces in shell 0 when `shell_of_face` is null), over `faces`.
std::vector<double> shell_bounds(const Rounding& r, const Displacements& moved, const std::vector<Index>& faces,
                                 const std::vector<Index>* shell_of_face, size_t shells) {
  std::vector<double> bound(shells, 0);
  for (Index f : faces)
    r.mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const double delta = std::max({moved.length[a], moved.length[b], moved.length[c]});
      bound[shell_of_face ? (*shell_of_face)[f] : 0] +=
          swept_volume_bound(r.mesh.position(a), r.mesh.position(b), r.mesh.position(c), delta);
    });
  for (double& b : bound) b *= kBoundSlack;
  return bound;
}

ShellChanges shell_volume_changes(const Rounding& r, const std::vector<Index>& shell_of_face, size_t shells) {
  const Mesh& mesh = r.mesh;
  const std::vector<const Point*> exact = exact_point_of_vertex(r);
  const Displacements moved = displacements_of(r);
  const std::vector<Index> faces = faces_around_moved(r);
  ShellChanges out;
  out.bound = shell_bounds(r, moved, faces, &shell_of_face, shells);
  out.change.assign(shells, 0);
  out.within_bound.assign(shells, 1);
  std::vector<Interval> six_change(shells, Interval(0));
  std::vector<Vec3> origin(shells);
  std::vector<char> has_origin(shells, 0);
  {
    CGAL::Protect_FPU_rounding<true> upward;
    for (Index f : faces) {
      const Index s = shell_of_face[f];
      if (!has_origin[s]) origin[s] = mesh.position(mesh.to_vertex(mesh.face_halfedge(f))), has_origin[s] = 1;
      const Vec3& o = origin[s];
      mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
        const Index v[3] = {a, b, c};
        IntervalVector x[3], d[3];
        for (int k = 0; k < 3; ++k) {
          const Vec3& p = mesh.position(v[k]);
          x[k] = {Interval(p.x) - o.x, Interval(p.y) - o.y, Interval(p.z) - o.z};
          d[k] = exact[v[k]] ? moved.of_vertex[v[k]] : IntervalVector{0, 0, 0};
        }
        // det(x) - det(x - d), by multilinearity: the terms of first, second and third order in d.
        const Interval first = det(d[0], x[1], x[2]) + det(x[0], d[1], x[2]) + det(x[0], x[1], d[2]);
        const Interval second = det(d[0], d[1], x[2]) + det(d[0], x[1], d[2]) + det(x[0], d[1], d[2]);
        six_change[s] += first - second + det(d[0], d[1], d[2]);
      });
    }
  }
  std::vector<char> exact_needed(shells, 0);
  for (size_t s = 0; s < shells; ++s) {
    const Interval change = six_change[s] / 6;
    out.change[s] = CGAL::to_double(change);
    if (change.inf() >= -out.bound[s] && change.sup() <= out.bound[s]) continue;
    exact_needed[s] = 1;
  }
  // The shells the intervals could not decide, exactly.
  std::vector<Rational> exact_change(shells, Rational(0));
  bool any = false;
  for (Index f : faces) {
    const Index s = shell_of_face[f];
    if (!exact_needed[s]) continue;
    any = true;
    const Vec3& o = origin[s];
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      std::array<Rational, 3> rounded[3], exact_corner[3];
      const Index v[3] = {a, b, c};
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) {
          const Vec3& p = mesh.position(v[k]);
          rounded[k][i] = Rational(p[i]) - Rational(o[i]);
          exact_corner[k][i] =
              exact[v[k]] ? Rational(CGAL::exact(exact[v[k]]->cartesian(i)) - Rational(o[i])) : rounded[k][i];
        }
      exact_change[s] +=
          det(rounded[0], rounded[1], rounded[2]) - det(exact_corner[0], exact_corner[1], exact_corner[2]);
    });
  }
  if (any)
    for (size_t s = 0; s < shells; ++s) {
      if (!exact_needed[s]) continue;
      const Rational change = exact_change[s] / 6;
      out.change[s] = CGAL::to_double(change);
      out.within_bound[s] = CGAL::abs(change) <= Rational(out.bound[s]);
    }
  return out;
}

// ---- The whole-mesh comparison -----------------------------------------------------------------

// Each face's shell (connected through edges) of an exact mesh, and each shell's exact volume.
struct Shells {
  std::vector<Index> of_face;
  std::vector<Rational> volume;
};

Shells shells_of(const Mesh& mesh, const std::vector<const Point*>* exact) {
  Shells shells;
  const size_t n = label_components(mesh, shells.of_face);
  ExactVolumeSums sums(n);
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      if (exact && ((*exact)[a] || (*exact)[b] || (*exact)[c])) {
        auto point = [&](Index v) { return (*exact)[v] ? *(*exact)[v] : point_of(mesh.position(v)); };
        sums.add(shells.of_face[f], point(a), point(b), point(c));
      } else {
        sums.add(shells.of_face[f], mesh.position(a), mesh.position(b), mesh.position(c));
      }
    });
  shells.volume = sums.volumes();
  return shells;
}

// The shells of an exact surface, with each vertex's shell; a surface's shells as a double form's.
Shells shells_of(const SurfaceMesh& mesh, std::vector<Index>& shell_of_vertex) {
  Shells shells;
  ExactVolumeSums sums(label_shells(mesh, shells.of_face));
  shell_of_vertex.assign(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), kInvalid);
  for (auto f : mesh.faces()) {
    const auto h0 = mesh.halfedge(f);
    const Index s = shells.of_face[f];
    const Point& a = mesh.point(mesh.target(h0));
    for (auto v : CGAL::vertices_around_face(h0, mesh)) shell_of_vertex[v] = s;
    for (auto h = mesh.next(h0); mesh.next(h) != h0; h = mesh.next(h))
      sums.add(s, a, mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
  }
  shells.volume = sums.volumes();
  return shells;
}

}  // namespace

// The swept-volume bound of one pass, over its faces with a moved corner: what `r` may have moved
// of the solid, shell or whole.
double pass_volume_bound(const Rounding& r) {
  return shell_bounds(r, displacements_of(r), faces_around_moved(r), nullptr, 1)[0];
}

std::string volume_text(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

// The closed mesh's shells checked against the bound from the faces around its moved points, when
// rounding kept its connectivity.
void check_shells_locally(const Rounding& r, const std::string& op, RoundingReport& report) {
  std::vector<Index> shell_of_face;
  const size_t shells = label_components(r.mesh, shell_of_face);
  const ShellChanges changes = shell_volume_changes(r, shell_of_face, shells);
  report.shells = shells;
  report.volume_checked = true;
  for (size_t s = 0; s < shells; ++s) {
    report.volume_bound += changes.bound[s];
    report.volume_change += changes.change[s];
    if (!changes.within_bound[s])
      throw PreconditionError("-" + op +
                              ": rounding the exact result to double precision moves the volume of a shell by " +
                              volume_text(std::fabs(changes.change[s])) + ", beyond the rounding's bound " +
                              volume_text(changes.bound[s]) + " (a bug: the bound is proven)");
  }
}

SolidComparison check_same_solid(const ExactMesh& exact, const Mesh& rounded, double volume_bound,
                                 const std::string& op) {
  const std::string what = "-" + op + ": rounding the exact result to double precision ";
  // The exact shells, and where each exact point lands once rounded.
  Shells exact_shells;
  std::unordered_map<Vec3, Index, Vec3Hash> shell_at;  // kInvalid where points of two shells land
  auto land = [&](const Vec3& p, Index s) {
    const auto [it, inserted] = shell_at.emplace(p, s);
    if (!inserted && it->second != s) it->second = kInvalid;
  };
  if (const auto& form = exact.impl().doubles) {
    std::vector<const Point*> exact_of(form->mesh.num_vertices(), nullptr);
    for (const auto& [v, p] : form->exact_points) exact_of[v] = &p;
    exact_shells = shells_of(form->mesh, &exact_of);
    for (Index f = 0; f < form->mesh.num_faces(); ++f)
      form->mesh.for_each_face_halfedge(
          f, [&](Index h) { land(form->mesh.position(form->mesh.to_vertex(h)), exact_shells.of_face[f]); });
  } else {
    const SurfaceMesh& surface = exact.impl().surface();
    std::vector<Index> shell_of_vertex;
    exact_shells = shells_of(surface, shell_of_vertex);
    for (auto v : surface.vertices()) {
      if (shell_of_vertex[v] == kInvalid) continue;
      const Point& p = surface.point(v);
      land({round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())}, shell_of_vertex[v]);
    }
  }
  const Shells rounded_shells = shells_of(rounded, nullptr);
  SolidComparison out;
  out.exact_shells = exact_shells.volume.size();
  out.rounded_shells = rounded_shells.volume.size();
  // Each rounded shell's exact shell: the one its points landed from.
  std::vector<Index> match(out.rounded_shells, kInvalid);
  std::vector<char> ambiguous(out.rounded_shells, 0);
  for (Index f = 0; f < rounded.num_faces(); ++f) {
    const Index s = rounded_shells.of_face[f];
    rounded.for_each_face_halfedge(f, [&](Index h) {
      const auto it = shell_at.find(rounded.position(rounded.to_vertex(h)));
      if (it == shell_at.end() || it->second == kInvalid) return;
      if (match[s] == kInvalid) match[s] = it->second;
      ambiguous[s] |= match[s] != it->second;
    });
  }
  std::vector<Rational> matched_volume(out.exact_shells, Rational(0));
  std::vector<char> matched(out.exact_shells, 0);
  for (size_t s = 0; s < out.rounded_shells; ++s) {
    if (ambiguous[s])
      throw PreconditionError(what + "merges shells of the exact result into one; refusing to write another solid");
    if (match[s] == kInvalid)
      throw PreconditionError(what + "makes a shell the exact result does not have; refusing to write another solid");
    matched_volume[match[s]] += rounded_shells.volume[s];
    matched[match[s]] = 1;
  }
  const Rational bound(volume_bound);
  Rational exact_total(0), rounded_total(0);
  for (size_t s = 0; s < out.exact_shells; ++s) {
    exact_total += exact_shells.volume[s];
    rounded_total += matched_volume[s];
    const Rational change = matched_volume[s] - exact_shells.volume[s];
    if (CGAL::abs(change) > bound)
      throw PreconditionError(what + (matched[s] ? "moves the volume of a shell by " : "loses a shell of volume ") +
                              volume_text(CGAL::to_double(CGAL::abs(change))) + ", beyond the rounding's bound " +
                              volume_text(volume_bound) + "; refusing to write another solid");
    if (!matched[s])
      out.vanished_shells.push_back("-" + op + ": a shell of volume " +
                                    volume_text(CGAL::to_double(exact_shells.volume[s])) +
                                    ", thinner than the rounding, vanished when rounded to doubles");
  }
  const Rational change = rounded_total - exact_total;
  out.volume_change = CGAL::to_double(change);
  if (CGAL::abs(change) > bound)
    throw PreconditionError(what + "moves the volume by " + volume_text(std::fabs(out.volume_change)) +
                            ", beyond the rounding's bound " + volume_text(volume_bound) +
                            "; refusing to write another solid");
  return out;
}

}  // namespace meshpro::exact
