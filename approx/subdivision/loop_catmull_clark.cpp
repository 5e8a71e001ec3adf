#include "approx/subdivision/loop_catmull_clark.h"

#include <cmath>
#include <string>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"

namespace meshpro {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The refined connectivity. Every old edge e splits at its edge point (vertex V + e) into two
// edges: the half next to from(h) of each old halfedge h becomes new edge h, with halfedges 2h
// (from(h) -> edge point) and 2h + 1 (edge point -> from(h)). Old halfedge h is then
// first_half(h) followed by second_half(h). New interior edges follow the 4E split halfedges.
struct Refined {
  std::vector<Index> to_vertex, next, face;
};
Index first_half(Index h) { return 2 * h; }
Index second_half(Index h) { return 2 * (h ^ 1u) + 1; }

Refined split_old_edges(const Mesh& m, size_t total_halfedges) {
  Refined r;
  r.to_vertex.resize(total_halfedges);
  r.next.assign(total_halfedges, kInvalid);
  r.face.assign(total_halfedges, kInvalid);
  const Index nv = static_cast<Index>(m.num_vertices());
  for (Index h = 0; h < m.num_halfedges(); ++h) {
    r.to_vertex[2 * h] = nv + Mesh::edge(h);
    r.to_vertex[2 * h + 1] = m.from_vertex(h);
  }
  // Boundary loops keep their order, each old boundary halfedge now two.
  for (Index h = 0; h < m.num_halfedges(); ++h) {
    if (!m.is_boundary_halfedge(h)) continue;
    r.next[first_half(h)] = second_half(h);
    r.next[second_half(h)] = first_half(m.next(h));
  }
  return r;
}

// The rules Loop and Catmull-Clark share: an isolated vertex stays, a boundary vertex follows the
// cubic B-spline curve rule 3/4 v + 1/8 (b1 + b2) along its boundary. False for interior vertices.
bool shared_vertex_rule(const Mesh& m, Index v, Vec3& out) {
  const Vec3& p = m.position(v);
  if (m.is_isolated(v)) {
    out = p;
    return true;
  }
  if (!m.is_boundary_vertex(v)) return false;
  const Index leaving = m.vertex_halfedge(v);  // the boundary halfedge leaving v
  out = p * 0.75 + (m.position(m.to_vertex(leaving)) + m.position(m.from_vertex(m.prev(leaving)))) * 0.125;
  return true;
}
}  // namespace

void loop_subdivision(Mesh& mesh) {
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (mesh.face_degree(f) != 3)
      throw PreconditionError("-loop: needs a triangle mesh, but face " + std::to_string(f) + " has " +
                              std::to_string(mesh.face_degree(f)) + " vertices (use -catmullclark for polygon meshes)");
  const size_t nv = mesh.num_vertices(), ne = mesh.num_edges();
  std::vector<Vec3> points;  // the connectivity is built directly, below
  points.resize(nv + ne);
  for (Index v = 0; v < nv; ++v) {
    const Vec3& p = mesh.position(v);
    if (!shared_vertex_rule(mesh, v, points[v])) {
      Vec3 sum;
      size_t n = 0;
      mesh.for_each_outgoing(v, [&](Index h) {
        sum += mesh.position(mesh.to_vertex(h));
        ++n;
      });
      const double r = 3.0 / 8.0 + std::cos(2 * kPi / n) / 4.0;
      const double beta = (5.0 / 8.0 - r * r) / n;
      points[v] = p * (1 - n * beta) + sum * beta;
    }
  }
  for (Index e = 0; e < ne; ++e) {
    const Index h = Mesh::edge_halfedge(e), o = Mesh::opposite(h);
    const Vec3& a = mesh.position(mesh.to_vertex(h));
    const Vec3& b = mesh.position(mesh.to_vertex(o));
    if (mesh.is_boundary_halfedge(h) || mesh.is_boundary_halfedge(o)) {
      points[nv + e] = (a + b) * 0.5;
    } else {
      const Vec3& c = mesh.position(mesh.to_vertex(mesh.next(h)));
      const Vec3& d = mesh.position(mesh.to_vertex(mesh.next(o)));
      points[nv + e] = (a + b) * 0.375 + (c + d) * 0.125;
    }
  }
  const size_t nf = mesh.num_faces();
  const Index base = static_cast<Index>(4 * ne);
  Refined r = split_old_edges(mesh, 4 * ne + 6 * nf);
  for (Index f = 0; f < nf; ++f) {
    const Index h0 = mesh.face_halfedge(f);
    const Index hs[3] = {h0, mesh.next(h0), mesh.next(mesh.next(h0))};
    Index centre[3];
    for (int i = 0; i < 3; ++i) {
      // Corner face at v_i = to(h_i): edge point of h_i -> v_i -> edge point of h_(i+1) -> back.
      const Index hi = hs[i], hn = hs[(i + 1) % 3];
      const Index a = second_half(hi), b = first_half(hn);
      const Index c = base + 2 * (3 * f + i);  // edge point of h_(i+1) -> edge point of h_i
      centre[i] = c + 1;                       // the same edge seen from the centre face
      r.to_vertex[c] = static_cast<Index>(nv + Mesh::edge(hi));
      r.to_vertex[c + 1] = static_cast<Index>(nv + Mesh::edge(hn));
      r.next[a] = b, r.next[b] = c, r.next[c] = a;
      r.face[a] = r.face[b] = r.face[c] = 4 * f + i;
    }
    for (int i = 0; i < 3; ++i) {
      r.next[centre[i]] = centre[(i + 1) % 3];
      r.face[centre[i]] = 4 * f + 3;
    }
  }
  mesh = Mesh::from_halfedges(std::move(points), std::move(r.to_vertex), std::move(r.next), std::move(r.face), 4 * nf);
}

void catmull_clark_subdivision(Mesh& mesh) {
  const size_t nv = mesh.num_vertices(), ne = mesh.num_edges(), nf = mesh.num_faces();
  std::vector<Vec3> points;
  points.resize(nv + ne + nf);
  std::vector<Vec3> face_point(nf);
  for (Index f = 0; f < nf; ++f) points[nv + ne + f] = face_point[f] = face_centroid(mesh, f);
  for (Index e = 0; e < ne; ++e) {
    const Index h = Mesh::edge_halfedge(e), o = Mesh::opposite(h);
    const Vec3 mid = (mesh.position(mesh.to_vertex(h)) + mesh.position(mesh.to_vertex(o))) * 0.5;
    if (mesh.is_boundary_halfedge(h) || mesh.is_boundary_halfedge(o))
      points[nv + e] = mid;
    else
      points[nv + e] = (mid * 2 + face_point[mesh.face(h)] + face_point[mesh.face(o)]) * 0.25;
  }
  for (Index v = 0; v < nv; ++v) {
    const Vec3& p = mesh.position(v);
    if (!shared_vertex_rule(mesh, v, points[v])) {
      Vec3 faces, mids;
      size_t n = 0;
      mesh.for_each_outgoing(v, [&](Index h) {
        faces += face_point[mesh.face(h)];
        mids += (p + mesh.position(mesh.to_vertex(h))) * 0.5;
        ++n;
      });
      const double k = static_cast<double>(n);
      points[v] = (faces / k + mids / k * 2 + p * (k - 3)) / k;
    }
  }
  // One new interior edge per face corner, from the corner's edge point to the face point.
  std::vector<Index> corner_of(mesh.num_halfedges(), kInvalid);
  Index corners = 0;
  for (Index f = 0; f < nf; ++f) mesh.for_each_face_halfedge(f, [&](Index h) { corner_of[h] = corners++; });
  const Index base = static_cast<Index>(4 * ne);
  Refined r = split_old_edges(mesh, 4 * ne + 2 * static_cast<size_t>(corners));
  auto inward = [&](Index h) { return base + 2 * corner_of[h]; };       // edge point of h -> face point
  auto outward = [&](Index h) { return base + 2 * corner_of[h] + 1; };  // face point -> edge point of h
  for (Index f = 0; f < nf; ++f) {
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Index hn = mesh.next(h);
      r.to_vertex[inward(h)] = static_cast<Index>(nv + ne + f);
      r.to_vertex[outward(h)] = static_cast<Index>(nv + Mesh::edge(h));
      // The quad at corner to(h): to(h) -> edge point of next(h) -> face point -> edge point of h.
      const Index q[4] = {first_half(hn), inward(hn), outward(h), second_half(h)};
      for (int k = 0; k < 4; ++k) {
        r.next[q[k]] = q[(k + 1) % 4];
        r.face[q[k]] = corner_of[h];
      }
    });
  }
  mesh = Mesh::from_halfedges(std::move(points), std::move(r.to_vertex), std::move(r.next), std::move(r.face), corners);
}

}  // namespace meshpro
