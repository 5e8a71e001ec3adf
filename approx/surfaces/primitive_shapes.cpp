#include "approx/surfaces/primitive_shapes.h"

#include <array>
#include <cmath>

namespace meshpro {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Mesh geodesic_sphere(int frequency, double radius, const Vec3& center) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const Vec3 ico[12] = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const int k = std::max(1, frequency);
  // Points on an icosahedron edge are computed from the edge's lower-numbered corner, so both faces
  // along the edge produce bit-identical points and the builder's exact weld joins them.
  auto edge_point = [&](int a, int b, int i) {  // i steps of k from a towards b
    if (a > b) std::swap(a, b), i = k - i;
    return ico[a] * (double(k - i) / k) + ico[b] * (double(i) / k);
  };
  PolygonSoup soup;
  for (const auto& f : faces) {
    const size_t base = soup.points.size();
    auto index = [&](int i, int j) { return base + static_cast<size_t>(i * (k + 1) - i * (i - 1) / 2 + j); };
    for (int i = 0; i <= k; ++i)
      for (int j = 0; j <= k - i; ++j) {
        const int w = k - i - j;  // weights: w on corner 0, i on corner 1, j on corner 2
        Vec3 p;
        if (j == 0)
          p = edge_point(f[0], f[1], i);
        else if (i == 0)
          p = edge_point(f[0], f[2], j);
        else if (w == 0)
          p = edge_point(f[1], f[2], j);
        else
          p = ico[f[0]] * (double(w) / k) + ico[f[1]] * (double(i) / k) + ico[f[2]] * (double(j) / k);
        soup.points.push_back(center + normalized(p) * radius);
      }
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k - i; ++j) {
        for (size_t v : {index(i, j), index(i + 1, j), index(i, j + 1)})
          soup.face_vertices.push_back(static_cast<uint32_t>(v));
        soup.close_face();
        if (j + 1 < k - i) {
          for (size_t v : {index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)})
            soup.face_vertices.push_back(static_cast<uint32_t>(v));
          soup.close_face();
        }
      }
  }
  return Mesh::from_soup(soup);
}

Mesh box_grid(int n, const Vec3& size) {
  PolygonSoup soup;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<std::array<int, 2>, 4> uv = {{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
          if (!side) std::swap(uv[1], uv[3]);
          for (const auto& c : uv) {
            Vec3 p;
            p[axis] = side * size[axis];
            // Corners shared by two sides must be bit-identical for the weld: no rounding at n / n.
            p[u] = c[0] == n ? size[u] : size[u] * c[0] / n;
            p[w] = c[1] == n ? size[w] : size[w] * c[1] / n;
            soup.face_vertices.push_back(static_cast<uint32_t>(soup.points.size()));
            soup.points.push_back(p);
          }
          soup.close_face();
        }
    }
  return Mesh::from_soup(soup);
}

}  // namespace meshpro
