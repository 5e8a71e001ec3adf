#include "approx/remeshing/edge_split_collapse.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "approx/common/errors.h"

namespace meshpro {

namespace {

struct QueuedEdge {
  double length;
  Index a, b;
};

double length(const Mesh& mesh, Index a, Index b) { return distance(mesh.position(a), mesh.position(b)); }

// Newell normal of face f with the ends of the collapsing edge placed at `target` (or as they are).
Vec3 face_normal_with(const Mesh& mesh, Index f, Index a, Index b, const Vec3* target) {
  Vec3 n;
  mesh.for_each_face_halfedge(f, [&](Index h) {
    auto at = [&](Index v) { return target && (v == a || v == b) ? *target : mesh.position(v); };
    n += cross(at(mesh.from_vertex(h)), at(mesh.to_vertex(h)));
  });
  return n;
}

}  // namespace

std::vector<Index> sorted_neighbours(const Mesh& mesh, Index v) {
  std::vector<Index> out;
  mesh.for_each_outgoing(v, [&](Index h) { out.push_back(mesh.to_vertex(h)); });
  std::sort(out.begin(), out.end());
  return out;
}

CollapseVerdict check_collapse(const Mesh& mesh, Index h, const Vec3& target) {
  if (!mesh.is_collapse_ok(h)) return CollapseVerdict::BreaksManifold;
  const Index a = mesh.to_vertex(h), b = mesh.from_vertex(h);
  const Index on_edge[2] = {mesh.face(h), mesh.face(Mesh::opposite(h))};
  // No surviving face may turn over or collapse to zero area.
  bool flips = false;
  for (Index v : {a, b})
    mesh.for_each_outgoing(v, [&](Index g) {
      const Index f = mesh.face(g);
      if (flips || f == kInvalid || f == on_edge[0] || f == on_edge[1]) return;
      const Vec3 before = face_normal_with(mesh, f, a, b, nullptr);
      const Vec3 after = face_normal_with(mesh, f, a, b, &target);
      flips = !(dot(before, after) > 0);
    });
  return flips ? CollapseVerdict::FlipsFace : CollapseVerdict::Ok;
}

size_t split_long_edges(Mesh& mesh, double max_length) {
  // A bound of 0 would split for ever.
  if (!(max_length > 0) || !std::isfinite(max_length))
    throw std::invalid_argument("split_long_edges: the length must be positive and finite");
  auto longer = [](const QueuedEdge& x, const QueuedEdge& y) { return x.length < y.length; };
  std::priority_queue<QueuedEdge, std::vector<QueuedEdge>, decltype(longer)> queue(longer);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index a = mesh.from_vertex(h), b = mesh.to_vertex(h);
    if (length(mesh, a, b) > max_length) queue.push({length(mesh, a, b), a, b});
  }
  size_t splits = 0;
  while (!queue.empty()) {
    const QueuedEdge top = queue.top();
    queue.pop();
    const Index h = mesh.find_halfedge(top.a, top.b);
    if (h == kInvalid || length(mesh, top.a, top.b) != top.length) continue;  // stale entry
    const Index m = mesh.split_edge(h, (mesh.position(top.a) + mesh.position(top.b)) * 0.5);
    ++splits;
    // h now runs a -> m, and the halfedge of the other side m -> a. A side that was a triangle is
    // a quad with m as a corner: the new edge from m to the opposite corner makes it two triangles.
    for (const Index into_m : {h, mesh.prev(Mesh::opposite(h))}) {
      if (mesh.is_boundary_halfedge(into_m) || mesh.face_degree(mesh.face(into_m)) != 4) continue;
      const Index to_opposite_corner = mesh.next(mesh.next(into_m));
      const Index c = mesh.to_vertex(to_opposite_corner);
      mesh.insert_edge(into_m, to_opposite_corner);
      if (length(mesh, m, c) > max_length) queue.push({length(mesh, m, c), m, c});
    }
    const double half = length(mesh, top.a, m);
    if (half > max_length) {
      queue.push({half, top.a, m});
      queue.push({length(mesh, m, top.b), m, top.b});
    }
  }
  return splits;
}

CollapseReport collapse_short_edges(Mesh& mesh, double min_length) {
  CollapseReport report;
  auto shorter = [](const QueuedEdge& x, const QueuedEdge& y) { return x.length > y.length; };
  std::priority_queue<QueuedEdge, std::vector<QueuedEdge>, decltype(shorter)> queue(shorter);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index a = mesh.from_vertex(h), b = mesh.to_vertex(h);
    if (length(mesh, a, b) < min_length) queue.push({length(mesh, a, b), a, b});
  }
  // A skipped edge is queued again only when a later collapse next to it re-queues its vertex's
  // short edges.
  while (!queue.empty()) {
    const QueuedEdge top = queue.top();
    queue.pop();
    const Index a = top.a, b = top.b;
    if (mesh.is_deleted_vertex(a) || mesh.is_deleted_vertex(b) || length(mesh, a, b) != top.length) continue;
    const Index h = mesh.find_halfedge(b, a);  // b is collapsed into a
    if (h == kInvalid) continue;
    const Vec3 mid = (mesh.position(a) + mesh.position(b)) * 0.5;
    const CollapseVerdict verdict = check_collapse(mesh, h, mid);
    if (verdict == CollapseVerdict::BreaksManifold) {
      ++report.skipped_nonmanifold;
      continue;
    }
    if (verdict == CollapseVerdict::FlipsFace) {
      ++report.skipped_flip;
      continue;
    }
    mesh.collapse_edge(h);
    mesh.set_position(a, mid);
    ++report.collapsed;
    for (Index n : sorted_neighbours(mesh, a))
      if (length(mesh, a, n) < min_length) queue.push({length(mesh, a, n), a, n});
  }
  mesh.garbage_collection();
  return report;
}

}  // namespace meshpro
