// The contact test of pairs of triangles (exact/triangle_contact.h) against CGAL's own exact
// do_intersect, on the pairs that decide its speed and its correctness: nearly coplanar triangles of
// a rotated flat part, exactly coplanar ones on a coarse grid (edges along edges, corners on edges),
// and generic ones. The shadow test that settles most of them must never call a touching pair apart.
#include "exact/triangle_contact.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace meshpro::exact {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;

// A point of the plane z = 0 turned by one generic rotation (about the axis (1, 2, 3)), rounded:
// what a flat part of a rotated model is made of.
Point turned(double x, double y) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double k[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)};
  const double v[3] = {x, y, 0};
  const double dot = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const double cross[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  double r[3];
  for (int i = 0; i < 3; ++i) r[i] = v[i] * c + cross[i] * s + k[i] * dot * (1 - c);
  return {r[0], r[1], r[2]};
}

struct Tally {
  size_t meeting = 0, apart = 0, shadows_apart = 0, planes_apart = 0;
};

// Every pair of `count` random triangles, the corners drawn by `corner`, compared with CGAL.
template <class Corner>
Tally compare_with_cgal(Corner corner, size_t count) {
  std::vector<std::array<Point, 3>> triangles;
  while (triangles.size() < count) {
    const std::array<Point, 3> t = {corner(), corner(), corner()};
    if (!CGAL::collinear(t[0], t[1], t[2])) triangles.push_back(t);
  }
  Tally tally;
  for (size_t i = 0; i < triangles.size(); ++i)
    for (size_t j = i + 1; j < triangles.size(); ++j) {
      const auto &a = triangles[i], &b = triangles[j];
      const bool expected = CGAL::do_intersect(Triangle(a[0], a[1], a[2]), Triangle(b[0], b[1], b[2]));
      const bool meet = triangles_meet<Kernel, int>({0, 1, 2}, {3, 4, 5}, {&a[0], &a[1], &a[2]}, {&b[0], &b[1], &b[2]});
      EXPECT_EQ(meet, expected) << "pair " << i << ", " << j;
      (expected ? tally.meeting : tally.apart)++;
      DoubleTriangle da, db;
      for (int k = 0; k < 3; ++k) da[k] = {a[k].x(), a[k].y(), a[k].z()}, db[k] = {b[k].x(), b[k].y(), b[k].z()};
      if (shadows_apart(da, db)) {
        ++tally.shadows_apart;
        EXPECT_FALSE(expected) << "pair " << i << ", " << j << " touch, and their shadows were called apart";
      }
      if (planes_apart(da, db)) {
        ++tally.planes_apart;
        EXPECT_FALSE(expected) << "pair " << i << ", " << j << " touch, and a plane was said to separate them";
        // A plane separates them: CGAL's exact orientations agree, every corner strictly beyond.
        const auto side = [](const std::array<Point, 3>& t, const std::array<Point, 3>& o) {
          const auto first = CGAL::orientation(t[0], t[1], t[2], o[0]);
          return first != CGAL::COPLANAR && CGAL::orientation(t[0], t[1], t[2], o[1]) == first &&
                 CGAL::orientation(t[0], t[1], t[2], o[2]) == first;
        };
        EXPECT_TRUE(side(a, b) || side(b, a)) << "pair " << i << ", " << j;
      }
    }
  return tally;
}

TEST(TriangleContact, NearlyCoplanarTrianglesOfARotatedFlatPartAgreeWithCgal) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  const Tally t = compare_with_cgal([&] { return turned(unit(random), unit(random)); }, 150);
  // Both outcomes occur, and the shadows settle most of the pairs that are apart.
  EXPECT_GT(t.meeting, 1000u);
  EXPECT_GT(t.apart, 1000u);
  EXPECT_GT(t.shadows_apart, t.apart / 2);
}

TEST(TriangleContact, ExactlyCoplanarTrianglesOnACoarseGridAgreeWithCgal) {
  // Corners on a 4 x 4 grid of the plane z = 1/2 and of the plane x + y + z = 2: edges lie along
  // edges and corners on edges, the touching cases a wrong bound would call apart.
  std::mt19937 random(11);
  std::uniform_int_distribution<int> grid(0, 3);
  const Tally flat = compare_with_cgal([&] { return Point(grid(random), grid(random), 0.5); }, 120);
  const Tally slanted = compare_with_cgal(
      [&] {
        const double x = grid(random), y = grid(random);
        return Point(x, y, 2 - x - y);
      },
      120);
  EXPECT_GT(flat.meeting, 1000u);
  EXPECT_GT(flat.shadows_apart, 100u);
  EXPECT_GT(slanted.meeting, 1000u);
  EXPECT_GT(slanted.shadows_apart, 100u);
}

TEST(TriangleContact, GenericTrianglesAgreeWithCgal) {
  std::mt19937 random(13);
  std::uniform_real_distribution<double> unit(0, 1);
  const Tally t = compare_with_cgal([&] { return Point(unit(random), unit(random), unit(random)); }, 120);
  EXPECT_GT(t.meeting, 500u);
  EXPECT_GT(t.apart, 500u);
  // Most generic pairs that are apart are settled by a plane, in doubles.
  EXPECT_GT(t.planes_apart, t.apart / 2);
}

TEST(TriangleContact, APlaneNeverSeparatesTrianglesThatTouchAtACornerOnTheirPlanes) {
  // b's corner lies exactly on a's plane (coordinates chosen so that doubles hold it): not apart.
  const DoubleTriangle a = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
  const DoubleTriangle touching = {{{0.25, 0.25, 0}, {0.25, 0.25, 1}, {1, 1, 1}}};
  const DoubleTriangle above = {{{0.25, 0.25, 0x1p-40}, {0.25, 0.25, 1}, {1, 1, 1}}};
  EXPECT_FALSE(planes_apart(a, touching));
  EXPECT_TRUE(planes_apart(a, above));
}

}  // namespace
}  // namespace meshpro::exact
