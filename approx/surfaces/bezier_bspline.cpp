#include "approx/surfaces/bezier_bspline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "approx/common/errors.h"

namespace meshpro {

namespace {
void check_grid(const char* op, const std::vector<Vec3>& control, int m, int n, int minimum) {
  if (m < minimum || n < minimum)
    throw PreconditionError(std::string(op) + ": the control grid must be at least " + std::to_string(minimum) + " x " +
                            std::to_string(minimum) + ", got " + std::to_string(m) + " x " + std::to_string(n));
  if (control.size() != static_cast<size_t>(m) * static_cast<size_t>(n))
    throw PreconditionError(std::string(op) + ": the control mesh has " + std::to_string(control.size()) +
                            " vertices, but a " + std::to_string(m) + " x " + std::to_string(n) + " grid needs " +
                            std::to_string(m * n));
}

// A (rows x cols) grid of points as two triangles per cell, counter-clockwise seen along
// (d/du x d/dv).
Mesh triangulate_grid(const std::vector<Vec3>& points, int rows, int cols) {
  PolygonSoup soup;
  soup.points = points;
  auto id = [&](int r, int c) { return static_cast<uint32_t>(r * cols + c); };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      for (uint32_t v : {id(r, c), id(r + 1, c), id(r + 1, c + 1)}) soup.face_vertices.push_back(v);
      soup.close_face();
      for (uint32_t v : {id(r, c), id(r + 1, c + 1), id(r, c + 1)}) soup.face_vertices.push_back(v);
      soup.close_face();
    }
  return Mesh::from_soup(soup);
}

// Bernstein basis of degree d at t, by de Casteljau-stable recurrence.
std::vector<double> bernstein(int d, double t) {
  std::vector<double> b(d + 1, 0.0);
  b[0] = 1.0;
  for (int j = 1; j <= d; ++j) {
    double saved = 0.0;
    for (int k = 0; k < j; ++k) {
      const double tmp = b[k];
      b[k] = saved + (1 - t) * tmp;
      saved = t * tmp;
    }
    b[j] = saved;
  }
  return b;
}

// The four uniform cubic B-spline weights at local parameter s in [0, 1].
std::array<double, 4> bspline_weights(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {(1 - 3 * s + 3 * s2 - s3) / 6, (4 - 6 * s2 + 3 * s3) / 6, (1 + 3 * s + 3 * s2 - 3 * s3) / 6, s3 / 6};
}
}  // namespace

Mesh bezier_surface(const std::vector<Vec3>& control, int m, int n) {
  check_grid("-bezier", control, m, n, 2);
  const int rows = 4 * m, cols = 4 * n;
  std::vector<Vec3> points;
  points.reserve(static_cast<size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    const std::vector<double> bu = bernstein(m - 1, double(r) / (rows - 1));
    for (int c = 0; c < cols; ++c) {
      const std::vector<double> bv = bernstein(n - 1, double(c) / (cols - 1));
      Vec3 p;
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < n; ++j) p += control[static_cast<size_t>(i) * n + j] * (bu[i] * bv[j]);
      points.push_back(p);
    }
  }
  return triangulate_grid(points, rows, cols);
}

Mesh bspline_surface(const std::vector<Vec3>& control, int m, int n) {
  check_grid("-bspline", control, m, n, 4);
  const int rows = 4 * m, cols = 4 * n;
  // Parameter u in [0, m - 3]: span floor(u), local s = u - span (the last sample ends span m - 4).
  auto locate = [](double u, int spans, int& span, double& s) {
    span = std::min(static_cast<int>(std::floor(u)), spans - 1);
    s = u - span;
  };
  std::vector<Vec3> points;
  points.reserve(static_cast<size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    int su;
    double lu;
    locate(double(r) / (rows - 1) * (m - 3), m - 3, su, lu);
    const auto wu = bspline_weights(lu);
    for (int c = 0; c < cols; ++c) {
      int sv;
      double lv;
      locate(double(c) / (cols - 1) * (n - 3), n - 3, sv, lv);
      const auto wv = bspline_weights(lv);
      Vec3 p;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) p += control[static_cast<size_t>(su + i) * n + (sv + j)] * (wu[i] * wv[j]);
      points.push_back(p);
    }
  }
  return triangulate_grid(points, rows, cols);
}

}  // namespace meshpro
