#include "approx/subdivision.h"

#include <cmath>
#include <string>

#include "approx/errors.h"

namespace meshpro {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The two boundary neighbours of a boundary vertex.
void boundary_neighbours(const Mesh& m, Index v, Vec3& before, Vec3& after) {
  const Index out = m.vertex_halfedge(v);  // the boundary halfedge leaving v
  after = m.position(m.to_vertex(out));
  before = m.position(m.from_vertex(m.prev(out)));
}
}  // namespace

void loop_subdivision(Mesh& mesh) {
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_degree(f) != 3)
      throw PreconditionError("-loop: needs a triangle mesh, but face " + std::to_string(f) + " has " +
                              std::to_string(mesh.face_degree(f)) + " vertices (use -catmullclark for polygon meshes)");
  const size_t nv = mesh.num_vertices(), ne = mesh.num_edges();
  PolygonSoup soup;
  soup.points.resize(nv + ne);
  for (Index v = 0; v < nv; ++v) {
    const Vec3& p = mesh.position(v);
    if (mesh.is_isolated(v)) {
      soup.points[v] = p;
    } else if (mesh.is_boundary_vertex(v)) {
      Vec3 a, b;
      boundary_neighbours(mesh, v, a, b);
      soup.points[v] = p * 0.75 + (a + b) * 0.125;
    } else {
      Vec3 sum;
      size_t n = 0;
      mesh.for_each_outgoing(v, [&](Index h) { sum += mesh.position(mesh.to_vertex(h)); ++n; });
      const double r = 3.0 / 8.0 + std::cos(2 * kPi / n) / 4.0;
      const double beta = (5.0 / 8.0 - r * r) / n;
      soup.points[v] = p * (1 - n * beta) + sum * beta;
    }
  }
  for (Index e = 0; e < ne; ++e) {
    const Index h = Mesh::edge_halfedge(e), o = Mesh::opposite(h);
    const Vec3& a = mesh.position(mesh.to_vertex(h));
    const Vec3& b = mesh.position(mesh.to_vertex(o));
    if (mesh.is_boundary_halfedge(h) || mesh.is_boundary_halfedge(o)) {
      soup.points[nv + e] = (a + b) * 0.5;
    } else {
      const Vec3& c = mesh.position(mesh.to_vertex(mesh.next(h)));
      const Vec3& d = mesh.position(mesh.to_vertex(mesh.next(o)));
      soup.points[nv + e] = (a + b) * 0.375 + (c + d) * 0.125;
    }
  }
  soup.face_vertices.reserve(12 * mesh.num_faces());
  soup.face_offsets.reserve(4 * mesh.num_faces() + 1);
  auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    soup.face_vertices.push_back(a), soup.face_vertices.push_back(b), soup.face_vertices.push_back(c);
    soup.close_face();
  };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    // Corner i is to_vertex(h_i); the edge point of h_i sits on the edge ending there.
    const uint32_t v0 = mesh.to_vertex(h0), v1 = mesh.to_vertex(h1), v2 = mesh.to_vertex(h2);
    const uint32_t e0 = static_cast<uint32_t>(nv + Mesh::edge(h0)), e1 = static_cast<uint32_t>(nv + Mesh::edge(h1)),
                   e2 = static_cast<uint32_t>(nv + Mesh::edge(h2));
    // h1 runs v0 -> v1, h2 runs v1 -> v2, h0 runs v2 -> v0.
    add(v0, e1, e0);
    add(v1, e2, e1);
    add(v2, e0, e2);
    add(e0, e1, e2);
  }
  mesh = Mesh::from_soup(soup);
}

void catmull_clark_subdivision(Mesh& mesh) {
  const size_t nv = mesh.num_vertices(), ne = mesh.num_edges(), nf = mesh.num_faces();
  PolygonSoup soup;
  soup.points.resize(nv + ne + nf);
  std::vector<Vec3> face_point(nf);
  for (Index f = 0; f < nf; ++f) {
    Vec3 sum;
    size_t n = 0;
    mesh.for_each_face_halfedge(f, [&](Index h) { sum += mesh.position(mesh.to_vertex(h)); ++n; });
    face_point[f] = sum / static_cast<double>(n);
    soup.points[nv + ne + f] = face_point[f];
  }
  for (Index e = 0; e < ne; ++e) {
    const Index h = Mesh::edge_halfedge(e), o = Mesh::opposite(h);
    const Vec3 mid = (mesh.position(mesh.to_vertex(h)) + mesh.position(mesh.to_vertex(o))) * 0.5;
    if (mesh.is_boundary_halfedge(h) || mesh.is_boundary_halfedge(o)) soup.points[nv + e] = mid;
    else soup.points[nv + e] = (mid * 2 + face_point[mesh.face(h)] + face_point[mesh.face(o)]) * 0.25;
  }
  for (Index v = 0; v < nv; ++v) {
    const Vec3& p = mesh.position(v);
    if (mesh.is_isolated(v)) {
      soup.points[v] = p;
    } else if (mesh.is_boundary_vertex(v)) {
      Vec3 a, b;
      boundary_neighbours(mesh, v, a, b);
      soup.points[v] = p * 0.75 + (a + b) * 0.125;
    } else {
      Vec3 faces, mids;
      size_t n = 0;
      mesh.for_each_outgoing(v, [&](Index h) {
        faces += face_point[mesh.face(h)];
        mids += (p + mesh.position(mesh.to_vertex(h))) * 0.5;
        ++n;
      });
      const double k = static_cast<double>(n);
      soup.points[v] = (faces / k + mids / k * 2 + p * (k - 3)) / k;
    }
  }
  soup.face_vertices.reserve(4 * mesh.num_halfedges());
  soup.face_offsets.reserve(mesh.num_halfedges() + 1);
  for (Index f = 0; f < nf; ++f) {
    const uint32_t centre = static_cast<uint32_t>(nv + ne + f);
    mesh.for_each_face_halfedge(f, [&](Index h) {
      // The quad at corner to_vertex(h): between the edge points of h and next(h).
      const uint32_t corner = mesh.to_vertex(h);
      soup.face_vertices.push_back(corner);
      soup.face_vertices.push_back(static_cast<uint32_t>(nv + Mesh::edge(mesh.next(h))));
      soup.face_vertices.push_back(centre);
      soup.face_vertices.push_back(static_cast<uint32_t>(nv + Mesh::edge(h)));
      soup.close_face();
    });
  }
  mesh = Mesh::from_soup(soup);
}

}  // namespace meshpro
