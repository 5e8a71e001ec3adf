#include "approx/filters/smooth_sharpen_bilateral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "approx/analysis/normals_curvature.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/noise_inflate_twist.h"
#include "test_support.h"

namespace meshpro {
namespace {

constexpr double kPi = 3.14159265358979323846;

double variance(const std::vector<double>& v) {
  double mean = 0, sq = 0;
  for (double x : v) mean += x, sq += x * x;
  mean /= v.size();
  return sq / v.size() - mean * mean;
}

TEST(Smooth, MatchesTheGaussianFormulaAtOneVertex) {
  // A pyramid apex over a square: its neighbours are at distance sqrt(2); sigma = sqrt(2) too.
  PolygonSoup s;
  s.points = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (auto f : {std::array<uint32_t, 3>{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}) {
    s.face_vertices.insert(s.face_vertices.end(), f.begin(), f.end());
    s.close_face();
  }
  Mesh m = Mesh::from_soup(s);
  smooth(m);
  const double w = std::exp(-2.0 / (2 * 2.0));  // d^2 = 2, sigma^2 = 2
  EXPECT_NEAR(m.position(0).z, 1.0 / (1 + 4 * w), 1e-15);
  EXPECT_NEAR(m.position(0).x, 0.0, 1e-15);
}

TEST(Smooth, ShrinksANoisySphereAndLowersItsCurvatureVariance) {
  Mesh m = geodesic_sphere(20);
  std::mt19937_64 rng(5);
  add_noise(m, 0.5, rng);
  const double before_radius = bounding_box(m).radius();
  const double before_variance = variance(vertex_gaussian_curvature(m));
  smooth(m);
  EXPECT_LT(bounding_box(m).radius(), before_radius);
  EXPECT_LT(variance(vertex_gaussian_curvature(m)), 0.5 * before_variance);
}

TEST(Sharpen, IsExactlyTheOppositeDisplacement) {
  Mesh base = geodesic_sphere(8);
  std::mt19937_64 rng(3);
  add_noise(base, 0.4, rng);
  Mesh smoothed = base, sharpened = base;
  smooth(smoothed);
  sharpen(sharpened);
  for (Index v = 0; v < base.num_vertices(); ++v)
    EXPECT_LT(norm(smoothed.position(v) + sharpened.position(v) - base.position(v) * 2), 1e-12);
}

TEST(Sharpen, UndoesSmoothWhereBothDisplacementsAreEqual) {
  // Every vertex of a regular planar grid's interior has a symmetric ring: smoothing moves no
  // interior vertex, so smooth then sharpen must give back the exact interior.
  std::vector<std::array<int, 3>> cells;
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y) cells.push_back({x, y, 0});
  Mesh slab = voxel_surface(cells);
  const Mesh original = slab;
  smooth(slab);
  sharpen(slab);
  size_t interior = 0;
  for (Index v = 0; v < slab.num_vertices(); ++v) {
    const Vec3& p = original.position(v);
    if (p.x > 1 && p.x < 5 && p.y > 1 && p.y < 5) {
      ++interior;
      EXPECT_LT(distance(slab.position(v), p), 1e-12);
    }
  }
  EXPECT_GT(interior, 10u);
}

// The dihedral angles at the cube's 12 edges, found on the noise-free `cube` (same connectivity):
// how far from 90 degrees they are on average.
double cube_edge_rounding(const Mesh& m, const Mesh& cube) {
  const std::vector<Vec3> n = face_normals(m);
  double sum = 0;
  size_t count = 0;
  for (Index e = 0; e < m.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Vec3 mid = (cube.position(cube.from_vertex(h)) + cube.position(cube.to_vertex(h))) * 0.5;
    // Edges along the cube's 12 edges: two coordinates at 0 or 1.
    int extreme = 0;
    for (int i = 0; i < 3; ++i) extreme += std::abs(mid[i]) < 0.02 || std::abs(mid[i] - 1) < 0.02;
    if (extreme < 2) continue;
    const double angle = std::acos(std::max(-1.0, std::min(1.0, dot(n[m.face(h)], n[m.face(Mesh::opposite(h))]))));
    sum += std::abs(angle - kPi / 2);
    ++count;
  }
  return sum / count;
}

TEST(SmoothBilateral, KeepsACubesEdgesSharperThanSmooth) {
  const Mesh cube = box_grid(16);
  Mesh noisy = cube;
  std::mt19937_64 rng(11);
  add_noise(noisy, 0.3, rng);
  Mesh gaussian = noisy, bilateral = noisy;
  for (int i = 0; i < 5; ++i) smooth(gaussian), smooth_bilateral(bilateral);
  const double g = cube_edge_rounding(gaussian, cube), b = cube_edge_rounding(bilateral, cube);
  // Both filters must leave the edges squarer than the noise did, bilateral by far the more.
  const double noise = cube_edge_rounding(noisy, cube);
  EXPECT_LT(b, noise) << "bilateral " << b << " rad from square, the noise " << noise;
  EXPECT_LT(b, 0.5 * g) << "bilateral " << b << " rad from square, gaussian " << g;
}

TEST(SmoothBilateral, DenoisesAFlatRegion) {
  Mesh noisy = box_grid(16);
  std::mt19937_64 rng(12);
  add_noise(noisy, 0.05, rng);
  auto roughness = [](const Mesh& m) {  // distance of face-centre vertices from the z = 1 plane
    double sum = 0;
    size_t n = 0;
    for (const Vec3& p : m.positions())
      if (p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8 && p.z > 0.5) sum += std::abs(p.z - 1), ++n;
    return sum / n;
  };
  Mesh smoothed = noisy;
  for (int i = 0; i < 3; ++i) smooth_bilateral(smoothed);
  // Measured: 42% less after three passes (feature preservation costs some denoising strength).
  EXPECT_LT(roughness(smoothed), 0.7 * roughness(noisy));
}

}  // namespace
}  // namespace meshpro
