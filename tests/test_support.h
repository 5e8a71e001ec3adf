#pragma once
// Helpers shared by the tests: paths to shipped data, a full structural check of a mesh, and
// small meshes built in code.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "approx/mesh/mesh.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "test_shapes.h"

namespace meshpro::testing {

inline std::string data_path(const std::string& relative) { return std::string(MESHPRO_TEST_DATA) + "/" + relative; }
inline std::string mesh_path(const std::string& relative) { return data_path("meshes/" + relative); }

// Both soups in one, b's points after a's.
inline PolygonSoup joined(PolygonSoup a, const PolygonSoup& b) {
  a.append(b);
  return a;
}

// Both meshes in one, b's vertices after a's.
inline Mesh joined(Mesh a, const Mesh& b) {
  append_mesh(a, b);
  return a;
}

// Every face's corners in the other order: each shell faces the other way.
inline PolygonSoup reversed(PolygonSoup s) {
  for (size_t f = 0; f < s.num_faces(); ++f)
    std::reverse(s.face_vertices.begin() + s.face_offsets[f], s.face_vertices.begin() + s.face_offsets[f + 1]);
  return s;
}
inline Mesh reversed(const Mesh& m) { return Mesh::from_soup(reversed(m.to_soup())); }

// A soup from points and faces written out as index lists.
inline PolygonSoup soup_of(std::vector<Vec3> points, std::vector<std::vector<uint32_t>> faces) {
  PolygonSoup s;
  s.points = std::move(points);
  for (const auto& f : faces) {
    s.face_vertices.insert(s.face_vertices.end(), f.begin(), f.end());
    s.close_face();
  }
  return s;
}

// Checks every invariant the mesh promises: halfedge pairing, next/prev cycles, one fan per
// vertex, boundary outgoing halfedges, consistent orientation.
inline ::testing::AssertionResult is_valid(const Mesh& m) {
  auto fail = [](const std::string& what) { return ::testing::AssertionFailure() << what; };
  const Index nh = static_cast<Index>(m.num_halfedges());
  for (Index h = 0; h < nh; ++h) {
    if (m.next(h) >= nh || m.prev(h) >= nh) return fail("halfedge " + std::to_string(h) + " has no next/prev");
    if (m.prev(m.next(h)) != h) return fail("prev(next(h)) != h at " + std::to_string(h));
    if (m.from_vertex(m.next(h)) != m.to_vertex(h))
      return fail("next(h) does not start where h ends at " + std::to_string(h));
    if (m.to_vertex(h) == m.from_vertex(h)) return fail("halfedge " + std::to_string(h) + " is a loop");
    if (m.is_boundary_halfedge(h) && m.is_boundary_halfedge(Mesh::opposite(h))) return fail("an edge with no face");
    if (m.face(h) != m.face(m.next(h))) return fail("next(h) in another face at " + std::to_string(h));
  }
  std::vector<size_t> outgoing(m.num_vertices(), 0);
  for (Index h = 0; h < nh; ++h) ++outgoing[m.from_vertex(h)];
  for (Index v = 0; v < m.num_vertices(); ++v) {
    if (m.is_isolated(v)) {
      if (outgoing[v] != 0) return fail("vertex " + std::to_string(v) + " has halfedges but none is recorded");
      continue;
    }
    if (m.from_vertex(m.vertex_halfedge(v)) != v) return fail("vertex halfedge does not leave the vertex");
    if (m.valence(v) != outgoing[v]) return fail("vertex " + std::to_string(v) + " has more than one fan");
    size_t boundary = 0;
    m.for_each_outgoing(v, [&](Index h) { boundary += m.is_boundary_halfedge(h); });
    if (boundary > 1) return fail("vertex " + std::to_string(v) + " is pinched");
    if (boundary == 1 && !m.is_boundary_vertex(v)) return fail("boundary vertex's halfedge is not the boundary one");
  }
  for (Index f = 0; f < m.num_faces(); ++f)
    if (m.face(m.face_halfedge(f)) != f) return fail("face halfedge in another face");
  return ::testing::AssertionSuccess();
}

// A geodesic sphere of radius 1 without the faces around its north pole: a hole about
// `hole_width` across.
inline Mesh sphere_with_hole(int frequency, double hole_width) {
  const PolygonSoup soup = geodesic_sphere(frequency).to_soup();
  PolygonSoup kept;
  kept.points = soup.points;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    Vec3 c{0, 0, 0};
    for (uint32_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) c += soup.points[soup.face_vertices[k]];
    c = c / soup.face_size(f);
    if (std::hypot(c.x, c.y) < hole_width / 2 && c.z > 0) continue;
    for (uint32_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k)
      kept.face_vertices.push_back(soup.face_vertices[k]);
    kept.close_face();
  }
  return Mesh::from_soup(kept);
}

// The six faces of the unit cube as separate quads, each shrunk towards its centre by `gap`, so no
// two share an edge and narrow slits run along every edge of the cube.
inline Mesh unstitched_cube(double gap) {
  PolygonSoup soup;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const double lo = gap, hi = 1 - gap;
      const double uv[4][2] = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
      const uint32_t base = static_cast<uint32_t>(soup.points.size());
      for (const auto& q : uv) {
        Vec3 p;
        p[axis] = side;
        p[u] = q[0];
        p[v] = q[1];
        soup.points.push_back(p);
      }
      // Outward: counter-clockwise seen from outside.
      const bool flip = side == 0;
      for (int k = 0; k < 4; ++k) soup.face_vertices.push_back(base + (flip ? 3 - k : k));
      soup.close_face();
    }
  return Mesh::from_soup(soup);
}

// Peak resident memory, in bytes, of meshpro run on these arguments in a child process; -1 when
// it fails. (Test programs that use it must depend on the meshpro target.)
inline double meshpro_peak_bytes(const std::vector<std::string>& args) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>("meshpro")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(MESHPRO_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (child <= 0 || ::wait4(child, &status, 0, &usage) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1;
  return static_cast<double>(usage.ru_maxrss) * 1024;
}

}  // namespace meshpro::testing
