#pragma once
// The CGAL types behind ExactMesh, for the translation units of exact/ only: nothing outside
// exact/ includes CGAL's exact kernel.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <map>
#include <type_traits>
#include <vector>

#include "exact/exact_mesh.h"

namespace meshpro::exact {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Rational = std::decay_t<decltype(CGAL::exact(Kernel::FT()))>;  // GMP rational

// Exact points in lexicographic order (x, then y, then z): the key order of maps that merge
// exactly equal points.
struct PointLess {
  bool operator()(const Point& p, const Point& q) const { return CGAL::compare_xyz(p, q) == CGAL::SMALLER; }
};
template <class Value>
using PointMap = std::map<Point, Value, PointLess>;

struct ExactMesh::Impl {
  SurfaceMesh mesh;
};

struct ExactScalar::Impl {
  Rational value;
};

// Faces given as lists of indices into `points`, consistently oriented where they share edges;
// edges with more than two faces and vertices with several fans are duplicated, so any soup
// becomes a valid mesh. Returns whether anything had to be duplicated.
bool build_from_soup(const std::vector<Point>& points, std::vector<std::vector<size_t>>& faces, SurfaceMesh& out);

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
// Rounds one coordinate: the nearest double when the filtered approximation already pins it down,
// otherwise from the exact value.
double round_coordinate(const Kernel::FT& x);

// Removes zero-area triangles exactly (collapses and flips that reuse existing points); returns
// how many zero-area triangles are left.
size_t remove_degenerate_triangles(SurfaceMesh& mesh);

// Self-intersection removal on an exact triangle mesh (see self_intersection_removal.cpp): returns
// whether every intersection was removed.
bool remove_self_intersections(SurfaceMesh& mesh);

}  // namespace meshpro::exact
