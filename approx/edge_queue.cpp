#include "approx/edge_queue.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "approx/editable_mesh.h"
#include "approx/errors.h"

namespace meshpro {

using detail::apply_collapse;
using detail::check_collapse;
using detail::CollapseVerdict;
using detail::EditableMesh;

namespace {

struct QueuedEdge {
  double length;
  Index a, b;
};


}  // namespace

size_t split_long_edges(Mesh& mesh, double max_length) {
  if (!(max_length > 0) || !std::isfinite(max_length)) throw UsageError("-splitlongedges: len must be positive and finite");
  EditableMesh em(mesh);
  auto longer = [](const QueuedEdge& x, const QueuedEdge& y) { return x.length < y.length; };
  std::priority_queue<QueuedEdge, std::vector<QueuedEdge>, decltype(longer)> queue(longer);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index a = mesh.from_vertex(h), b = mesh.to_vertex(h);
    if (em.length(a, b) > max_length) queue.push({em.length(a, b), a, b});
  }
  size_t splits = 0;
  while (!queue.empty()) {
    const QueuedEdge top = queue.top();
    queue.pop();
    const std::vector<Index> faces = em.edge_faces(top.a, top.b);
    if (faces.empty() || em.length(top.a, top.b) != top.length) continue;  // stale entry
    const Index m = static_cast<Index>(em.points.size());
    em.points.push_back((em.points[top.a] + em.points[top.b]) * 0.5);
    em.alive.push_back(1);
    em.boundary.push_back(faces.size() < 2);
    em.vertex_faces.emplace_back();
    ++splits;
    for (Index f : faces) {
      auto& p = em.faces[f];
      const size_t n = p.size();
      size_t i = 0;
      while (!((p[i] == top.a && p[(i + 1) % n] == top.b) || (p[i] == top.b && p[(i + 1) % n] == top.a))) ++i;
      if (n == 3) {
        // p[i] -> p[i+1] is the edge; c is the opposite corner: (p[i], m, c) and (m, p[i+1], c).
        const Index x = p[i], y = p[(i + 1) % 3], c = p[(i + 2) % 3];
        p = {x, m, c};
        const Index g = static_cast<Index>(em.faces.size());
        em.faces.push_back({m, y, c});
        auto& yf = em.vertex_faces[y];
        std::replace(yf.begin(), yf.end(), f, g);
        em.vertex_faces[c].push_back(g);
        em.vertex_faces[m].push_back(f);
        em.vertex_faces[m].push_back(g);
        if (em.length(m, c) > max_length) queue.push({em.length(m, c), m, c});
      } else {
        p.insert(p.begin() + static_cast<std::ptrdiff_t>(i + 1), m);
        em.vertex_faces[m].push_back(f);
      }
    }
    const double half = em.length(top.a, m);
    if (half > max_length) {
      queue.push({half, top.a, m});
      queue.push({em.length(m, top.b), m, top.b});
    }
  }
  mesh = em.to_mesh();
  return splits;
}

CollapseReport collapse_short_edges(Mesh& mesh, double min_length) {
  if (!(min_length >= 0) || !std::isfinite(min_length)) throw UsageError("-collapseshortedges: len must be non-negative and finite");
  CollapseReport report;
  EditableMesh em(mesh);
  auto shorter = [](const QueuedEdge& x, const QueuedEdge& y) { return x.length > y.length; };
  std::priority_queue<QueuedEdge, std::vector<QueuedEdge>, decltype(shorter)> queue(shorter);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index a = mesh.from_vertex(h), b = mesh.to_vertex(h);
    if (em.length(a, b) < min_length) queue.push({em.length(a, b), a, b});
  }
  // A skipped edge is queued again only when a later collapse next to it re-queues its vertex's
  // short edges.
  while (!queue.empty()) {
    const QueuedEdge top = queue.top();
    queue.pop();
    const Index a = top.a, b = top.b;
    if (!em.alive[a] || !em.alive[b] || em.length(a, b) != top.length) continue;
    const std::vector<Index> shared = em.edge_faces(a, b);
    if (shared.empty()) continue;
    const Vec3 mid = (em.points[a] + em.points[b]) * 0.5;
    const CollapseVerdict verdict = check_collapse(em, a, b, shared, mid);
    if (verdict == CollapseVerdict::BreaksManifold) {
      ++report.skipped_nonmanifold;
      continue;
    }
    if (verdict == CollapseVerdict::FlipsFace) {
      ++report.skipped_flip;
      continue;
    }
    apply_collapse(em, a, b, shared, mid);
    ++report.collapsed;
    for (Index n : em.neighbours(a))
      if (em.length(a, n) < min_length) queue.push({em.length(a, n), a, n});
  }
  mesh = em.to_mesh();
  return report;
}

}  // namespace meshpro
