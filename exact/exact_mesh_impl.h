#pragma once
// The CGAL types behind ExactMesh, for the translation units of exact/ only: nothing outside
// exact/ includes CGAL's exact kernel.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <map>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "exact/exact_mesh.h"

namespace meshpro::exact {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Rational = std::decay_t<decltype(CGAL::exact(Kernel::FT()))>;  // GMP rational

inline Point point_of(const Vec3& p) { return Point(p.x, p.y, p.z); }

// Exact points in lexicographic order (x, then y, then z): the key order of maps that merge
// exactly equal points.
struct PointLess {
  bool operator()(const Point& p, const Point& q) const { return CGAL::compare_xyz(p, q) == CGAL::SMALLER; }
};
template <class Value>
using PointMap = std::map<Point, Value, PointLess>;

// The double form of an exact mesh: meshpro's double mesh, and the exact points of the vertices an
// exact operation constructed (their positions in `mesh` are the nearest doubles). Every other
// vertex is exactly its doubles. Operations that cut few faces (crops) read and write this form,
// so the faces they leave alone never become exact points and rounding checks only the faces
// around constructed points.
struct DoubleForm {
  Mesh mesh;
  std::vector<std::pair<Index, Point>> exact_points;  // by vertex, ascending
};

// Calls fn(v, exact) for each vertex v < num_vertices, `exact` its point from the ascending
// `exact_points`, or nullptr when its doubles are its point.
template <class Fn>
void for_each_vertex_point(size_t num_vertices, const std::vector<std::pair<Index, Point>>& exact_points, Fn fn) {
  auto exact = exact_points.begin();
  for (Index v = 0; v < num_vertices; ++v) {
    const bool constructed = exact != exact_points.end() && exact->first == v;
    fn(v, constructed ? &(exact++)->second : nullptr);
  }
}

struct ExactMesh::Impl {
  // The surface with exact points, which every operation but those that read the double form
  // takes: made from the double form when first asked for. The non-const access drops the double
  // form, since the caller may change the surface.
  SurfaceMesh& surface() {
    make_surface();
    doubles.reset();
    return surface_;
  }
  const SurfaceMesh& surface() const {
    make_surface();
    return surface_;
  }
  void set_surface(SurfaceMesh mesh) {
    surface_ = std::move(mesh);
    surface_made_ = true;
    doubles.reset();
  }
  void set_doubles(DoubleForm form) {
    doubles = std::move(form);
    surface_.clear();
    surface_made_ = false;
  }
  std::optional<DoubleForm> doubles;  // while set, the state; the surface is made from it

 private:
  void make_surface() const;
  mutable SurfaceMesh surface_;
  mutable bool surface_made_ = true;  // an empty mesh is both
};

struct ExactScalar::Impl {
  Rational value;
};

// Faces given as lists of indices into `points`, consistently oriented where they share edges;
// edges with more than two faces and vertices with several fans are duplicated, so any soup
// becomes a valid mesh. Returns whether anything had to be duplicated.
bool build_from_soup(const std::vector<Point>& points, std::vector<std::vector<size_t>>& faces, SurfaceMesh& out);

// Builds `out` directly from consistently oriented faces that form an edge-manifold surface with one
// fan of faces per point (each directed edge used once, its reverse at most once): the usual
// output of an exact operation, built without the orienting builder's searches. Returns false,
// leaving `out` alone, for any other soup.
bool build_manifold_mesh(const std::vector<Point>& points, const std::vector<std::vector<size_t>>& faces,
                         SurfaceMesh& out);

// Splits every face of more than three vertices into a fan from its first vertex, as meshpro
// triangulates everywhere.
void fan_triangulate(SurfaceMesh& mesh);

// Whether the point's interval approximation is a single double in every coordinate, which is
// then the exact value (points made from doubles); `xyz` gets them.
inline bool known_doubles(const Point& p, std::array<double, 3>& xyz) {
  const auto& approx = p.approx();
  const CGAL::Interval_nt<false> c[3] = {approx.x(), approx.y(), approx.z()};
  for (int i = 0; i < 3; ++i) {
    if (c[i].inf() != c[i].sup()) return false;
    xyz[i] = c[i].inf();
  }
  return true;
}
// The point where the segment from p to q crosses a plane, given the plane's exact values at p and
// q (of opposite signs): (v(p) q - v(q) p) / (v(p) - v(q)), summed in Mpzf (binary floats of any
// length: no gcds, no expression DAG) with one rational division per coordinate. Its exact value
// is known at once, so comparing it costs no re-evaluation.
Point crossing_point(const std::array<double, 3>& p, const std::array<double, 3>& q, const CGAL::Mpzf& value_p,
                     const CGAL::Mpzf& value_q);
// Rounds one coordinate: the nearest double when the filtered approximation already pins it down,
// otherwise from the exact value.
double round_coordinate(const Kernel::FT& x);

// Signed volumes summed exactly, per shell: six times the volume of the tetrahedron (0, a, b, c) of
// each triangle, in CGAL's Mpzf where its corners are doubles (products and sums exact without a
// rational's gcds, and no lazy-number expression tree, which over a million faces overflows the
// stack when destroyed), in rationals otherwise (exact/volume.cpp).
struct ExactVolumeSums {
  explicit ExactVolumeSums(size_t shells);
  void add(Index shell, const Vec3& a, const Vec3& b, const Vec3& c);
  void add(Index shell, const Point& a, const Point& b, const Point& c);
  std::vector<Rational> volumes() const;  // per shell
  std::vector<CGAL::Mpzf> of_doubles;
  std::vector<Rational> of_others;
};

// The sign of the volume the (triangular) faces enclose, from doubles when their error bound
// decides it, exactly otherwise.
int volume_sign(const SurfaceMesh& mesh);
// The same for a double mesh, its polygons fanned.
int volume_sign(const Mesh& mesh);
// The same per group of faces: group_of_face (indexed by face) names each face's group, below
// `groups`.
std::vector<int> volume_signs(const SurfaceMesh& mesh, const std::vector<Index>& group_of_face, size_t groups);
std::vector<int> volume_signs(const Mesh& mesh, const std::vector<Index>& group_of_face, size_t groups);

// Numbers the mesh's shells (faces joined across their edges) in face order, into shell_of_face
// (indexed by face); returns how many there are (exact/boolean.cpp).
size_t label_shells(const SurfaceMesh& mesh, std::vector<Index>& shell_of_face);
// Groups the mesh's shells where their bounding boxes overlap or touch (a shell with those nested
// in it and those crossing or touching it) and turns each group whose volume is negative outwards
// (an inside-out shell beside the others, a hollow ball inside out); a shell nested in an outward
// one keeps its meaning (a reversed one is a cavity). Returns how many shells it turned.
size_t orient_shell_groups(SurfaceMesh& mesh);

// Removes zero-area triangles exactly (collapses and flips that reuse existing points); returns
// how many zero-area triangles are left.
size_t remove_degenerate_triangles(SurfaceMesh& mesh);

// Whether any two faces (fanned into triangles) meet other than where they share corners, exactly.
bool self_intersects(SurfaceMesh mesh);

// Self-intersection removal on an exact triangle mesh (see self_intersection_removal.cpp): returns
// whether every intersection was removed.
bool remove_self_intersections(SurfaceMesh& mesh);

// The order of directions about `axis`, counter-clockwise seen from its tip, starting at `start`;
// only the components perpendicular to the axis count.
struct AboutAxis {
  using Vector = Kernel::Vector_3;
  Vector axis, start;
  // 0: along start; 1: the half-turn counter-clockwise of it; 2: opposite start; 3: the rest.
  int half(const Vector& d) const {
    const CGAL::Sign turn = CGAL::sign(CGAL::determinant(start, d, axis));
    if (turn == CGAL::POSITIVE) return 1;
    if (turn == CGAL::NEGATIVE) return 3;
    return CGAL::sign((start * d) * (axis * axis) - (start * axis) * (d * axis)) == CGAL::POSITIVE ? 0 : 2;
  }
  // -1, 0 or 1 as a comes before, with or after b.
  int compare(const Vector& a, const Vector& b) const { return compare(a, half(a), b, half(b)); }
  // The same with their halves known (the start's is 0: testing it would need its exact value,
  // since its turn is exactly zero).
  int compare(const Vector& a, int ha, const Vector& b, int hb) const {
    if (ha != hb) return ha < hb ? -1 : 1;
    if (ha == 0 || ha == 2) return 0;
    return -static_cast<int>(CGAL::sign(CGAL::determinant(a, b, axis)));
  }
};

}  // namespace meshpro::exact
