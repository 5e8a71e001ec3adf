#pragma once
// Meshes made in code that only the tests use.
#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

// The axis-aligned box [lo, hi], six outward quads.
inline Mesh axis_box(const Vec3& lo, const Vec3& hi) {
  PolygonSoup soup;
  soup.points = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                 {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  for (const auto& quad : std::vector<std::array<uint32_t, 4>>{
           {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}) {
    for (uint32_t v : quad) soup.face_vertices.push_back(v);
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

// Torus around the z axis: major radius R, minor radius r, u x v quads (or 2 u v triangles).
inline Mesh torus(int u_segments, int v_segments, double major_radius, double minor_radius, bool triangulate) {
  PolygonSoup soup;
  for (int i = 0; i < u_segments; ++i)
    for (int j = 0; j < v_segments; ++j) {
      const double u = 2 * M_PI * i / u_segments, v = 2 * M_PI * j / v_segments;
      const double ring = major_radius + minor_radius * std::cos(v);
      soup.points.push_back({ring * std::cos(u), ring * std::sin(u), minor_radius * std::sin(v)});
    }
  auto id = [&](int i, int j) {
    return static_cast<uint32_t>(((i + u_segments) % u_segments) * v_segments + (j + v_segments) % v_segments);
  };
  for (int i = 0; i < u_segments; ++i)
    for (int j = 0; j < v_segments; ++j) {
      const uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (triangulate) {
        for (uint32_t x : {a, b, c}) soup.face_vertices.push_back(x);
        soup.close_face();
        for (uint32_t x : {a, c, d}) soup.face_vertices.push_back(x);
        soup.close_face();
      } else {
        for (uint32_t x : {a, b, c, d}) soup.face_vertices.push_back(x);
        soup.close_face();
      }
    }
  return Mesh::from_soup(soup);
}

// The surface of unit voxels at the given integer cells: quads, closed, manifold as long as no two
// cells touch only along an edge or at a corner. A slab with k holes has genus k.
inline Mesh voxel_surface(const std::vector<std::array<int, 3>>& cells) {
  const std::set<std::array<int, 3>> filled(cells.begin(), cells.end());
  PolygonSoup soup;
  // Corner points are integers, so equal corners are equal doubles and the builder welds them.
  for (const auto& c : filled) {
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        std::array<int, 3> n = c;
        n[axis] += side ? 1 : -1;
        if (filled.count(n)) continue;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        std::array<std::array<int, 3>, 4> q;
        for (int k = 0; k < 4; ++k) {
          q[k] = c;
          q[k][axis] += side;
        }
        q[1][u] += 1;
        q[2][u] += 1, q[2][w] += 1;
        q[3][w] += 1;
        if (!side) std::swap(q[1], q[3]);  // outward orientation on the negative side
        for (const auto& p : q) {
          soup.face_vertices.push_back(static_cast<uint32_t>(soup.points.size()));
          soup.points.push_back({double(p[0]), double(p[1]), double(p[2])});
        }
        soup.close_face();
      }
  }
  return Mesh::from_soup(soup);
}

}  // namespace meshpro
