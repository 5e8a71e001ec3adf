// The Euler operations of Mesh (split_edge, insert_edge, collapse_edge), garbage collection, and
// closing border loops with given faces in place (close_borders).
#include <algorithm>
#include <unordered_map>

#include "approx/mesh/mesh.h"

namespace meshpro {

Index Mesh::new_edge(Index from, Index to) {
  const Index h = static_cast<Index>(to_vertex_.size());
  to_vertex_.push_back(to);
  to_vertex_.push_back(from);
  next_.resize(h + 2, kInvalid);
  prev_.resize(h + 2, kInvalid);
  face_.resize(h + 2, kInvalid);
  if (!edge_deleted_.empty()) edge_deleted_.resize(to_vertex_.size() / 2, 0);
  return h;
}

void Mesh::mark_deleted(std::vector<char>& marks, size_t size, Index element) {
  if (marks.empty()) marks.assign(size, 0);
  marks[element] = 1;
  has_garbage_ = true;
}

void Mesh::prefer_boundary_halfedge(Index v) {
  const Index h0 = vertex_halfedge_[v];
  if (h0 == kInvalid) return;
  Index h = h0;
  do {
    if (face_[h] == kInvalid) {
      vertex_halfedge_[v] = h;
      return;
    }
    h = next_[h ^ 1u];
  } while (h != h0);
}

Index Mesh::find_halfedge(Index a, Index b) const {
  const Index h0 = vertex_halfedge_[a];
  if (h0 == kInvalid) return kInvalid;
  Index h = h0;
  do {
    if (to_vertex_[h] == b) return h;
    h = next_[h ^ 1u];
  } while (h != h0);
  return kInvalid;
}

Index Mesh::split_edge(Index h0, const Vec3& p) {
  const Index g0 = h0 ^ 1u;
  const Index end = to_vertex_[h0];
  const Index fh = face_[h0], fg = face_[g0];
  const Index m = static_cast<Index>(positions_.size());
  positions_.push_back(p);
  vertex_halfedge_.push_back(kInvalid);
  if (!vertex_deleted_.empty()) vertex_deleted_.push_back(0);
  const Index h1 = new_edge(m, end);  // m -> end, beside h0
  const Index o1 = h1 ^ 1u;           // end -> m, beside g0
  next_[h1] = next_[h0];
  prev_[next_[h0]] = h1;
  next_[h0] = h1;
  prev_[h1] = h0;
  to_vertex_[h0] = m;
  face_[h1] = fh;
  const Index before_g0 = prev_[g0];
  next_[before_g0] = o1;
  prev_[o1] = before_g0;
  next_[o1] = g0;
  prev_[g0] = o1;
  face_[o1] = fg;
  if (vertex_halfedge_[end] == g0) vertex_halfedge_[end] = o1;
  vertex_halfedge_[m] = fg == kInvalid ? g0 : h1;
  // A face listed from `end` still is.
  if (fh != kInvalid && face_halfedge_[fh] == h0) face_halfedge_[fh] = h1;
  ++version_;
  return m;
}

Index Mesh::insert_edge(Index h0, Index h1) {
  const Index f0 = face_[h0];
  const Index after_h0 = next_[h0], after_h1 = next_[h1];
  const Index h4 = new_edge(to_vertex_[h0], to_vertex_[h1]);
  const Index h5 = h4 ^ 1u;
  const Index f1 = static_cast<Index>(face_halfedge_.size());
  face_halfedge_.push_back(h1);
  if (!face_deleted_.empty()) face_deleted_.push_back(0);
  next_[h0] = h4;
  prev_[h4] = h0;
  next_[h4] = after_h1;
  prev_[after_h1] = h4;
  face_[h4] = f0;
  next_[h1] = h5;
  prev_[h5] = h1;
  next_[h5] = after_h0;
  prev_[after_h0] = h5;
  for (Index h = h5;; h = next_[h]) {
    face_[h] = f1;
    if (h == h1) break;
  }
  if (face_[face_halfedge_[f0]] != f0) face_halfedge_[f0] = h0;
  ++version_;
  return h4;
}

namespace {

bool contains(const std::vector<Index>& list, Index x) { return std::find(list.begin(), list.end(), x) != list.end(); }

}  // namespace

bool Mesh::is_collapse_ok(Index h) const {
  const Index kept = to_vertex_[h], removed = to_vertex_[h ^ 1u];
  const Index on_edge[2] = {face_[h], face_[h ^ 1u]};
  auto on_the_edge = [&](Index f) { return f == on_edge[0] || f == on_edge[1]; };
  // Link condition: the common neighbours are exactly the third corners of the edge's triangles.
  std::vector<Index> allowed;
  for (Index f : on_edge)
    if (f != kInvalid && face_degree(f) == 3)
      for_each_face_halfedge(f, [&](Index g) {
        if (to_vertex_[g] != kept && to_vertex_[g] != removed) allowed.push_back(to_vertex_[g]);
      });
  std::sort(allowed.begin(), allowed.end());
  auto neighbours = [&](Index v) {
    std::vector<Index> out;
    for_each_outgoing(v, [&](Index g) { out.push_back(to_vertex_[g]); });
    std::sort(out.begin(), out.end());
    return out;
  };
  const std::vector<Index> near_kept = neighbours(kept), near_removed = neighbours(removed);
  std::vector<Index> common;
  std::set_intersection(near_kept.begin(), near_kept.end(), near_removed.begin(), near_removed.end(),
                        std::back_inserter(common));
  if (common != allowed) return false;
  const bool boundary_edge = on_edge[0] == kInvalid || on_edge[1] == kInvalid;
  if (!boundary_edge && is_boundary_vertex(kept) && is_boundary_vertex(removed)) return false;
  // Faces that would become copies of each other (the last collapse of a tetrahedron), or a face
  // holding both ends without the edge (it would visit the vertex twice).
  auto corners = [&](Index f, Index replace) {
    std::vector<Index> out;
    for_each_face_halfedge(f, [&](Index g) { out.push_back(to_vertex_[g] == replace ? kept : to_vertex_[g]); });
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<std::vector<Index>> around_kept;
  bool pinches = false;
  for_each_outgoing(kept, [&](Index g) {
    const Index f = face_[g];
    if (f == kInvalid || on_the_edge(f)) return;
    std::vector<Index> key = corners(f, kInvalid);
    if (contains(key, removed)) pinches = true;
    around_kept.push_back(std::move(key));
  });
  if (pinches) return false;
  bool duplicates = false;
  for_each_outgoing(removed, [&](Index g) {
    const Index f = face_[g];
    if (f == kInvalid || on_the_edge(f) || duplicates) return;
    duplicates = std::find(around_kept.begin(), around_kept.end(), corners(f, removed)) != around_kept.end();
  });
  return !duplicates;
}

void Mesh::remove_edge_keeping_faces(Index h) {
  const Index o = h ^ 1u;
  const Index hn = next_[h], hp = prev_[h], on = next_[o], op = prev_[o];
  const Index fh = face_[h], fo = face_[o];
  const Index kept = to_vertex_[h], removed = to_vertex_[o];
  for_each_outgoing(removed, [&](Index g) { to_vertex_[g ^ 1u] = kept; });
  next_[hp] = hn;
  prev_[hn] = hp;
  next_[op] = on;
  prev_[on] = op;
  // A face listed from `kept` (or from the removed vertex) is listed from `kept`.
  if (fh != kInvalid && face_halfedge_[fh] == h) face_halfedge_[fh] = hp;
  if (fo != kInvalid && face_halfedge_[fo] == o) face_halfedge_[fo] = op;
  if (vertex_halfedge_[kept] == o) vertex_halfedge_[kept] = hn;
  prefer_boundary_halfedge(kept);
  vertex_halfedge_[removed] = kInvalid;
  mark_deleted(vertex_deleted_, positions_.size(), removed);
  mark_deleted(edge_deleted_, num_edges(), edge(h));
}

void Mesh::remove_two_edge_loop(Index h0) {
  const Index h1 = next_[h0], o0 = h0 ^ 1u, o1 = h1 ^ 1u;
  const Index v0 = to_vertex_[h0], v1 = to_vertex_[h1];
  const Index fh = face_[h0], fo = face_[o0];
  if (fh != kInvalid) {
    mark_deleted(face_deleted_, face_halfedge_.size(), fh);
    face_halfedge_[fh] = kInvalid;
  }
  mark_deleted(edge_deleted_, num_edges(), edge(h0));
  // h1 takes o0's place in the face (or boundary loop) beyond it.
  next_[h1] = next_[o0];
  prev_[next_[o0]] = h1;
  next_[prev_[o0]] = h1;
  prev_[h1] = prev_[o0];
  face_[h1] = fo;
  if (fo != kInvalid && face_halfedge_[fo] == o0) face_halfedge_[fo] = h1;
  vertex_halfedge_[v0] = h1;
  prefer_boundary_halfedge(v0);
  vertex_halfedge_[v1] = o1;
  prefer_boundary_halfedge(v1);
}

void Mesh::collapse_edge(Index h) {
  const Index o = h ^ 1u;
  const Index before_h = prev_[h], after_o = next_[o];
  remove_edge_keeping_faces(h);
  const bool h_side_loop = next_[next_[before_h]] == before_h;
  const bool o_side_loop = next_[next_[after_o]] == after_o;
  if (h_side_loop && o_side_loop && (edge(before_h) == edge(after_o) || edge(before_h) == edge(next_[after_o]))) {
    // The two loops are the two sides of the same two edges: the edge was the last triangle of a
    // sheet, which goes, leaving its two remaining vertices alone.
    for (Index g : {before_h, next_[before_h]}) {
      for (Index side : {g, g ^ 1u}) {
        const Index f = face_[side];
        if (f != kInvalid && !is_deleted_face(f)) {
          mark_deleted(face_deleted_, face_halfedge_.size(), f);
          face_halfedge_[f] = kInvalid;
        }
        vertex_halfedge_[to_vertex_[side]] = kInvalid;
      }
      mark_deleted(edge_deleted_, num_edges(), edge(g));
    }
  } else {
    if (h_side_loop) remove_two_edge_loop(before_h);
    if (o_side_loop) remove_two_edge_loop(after_o);
  }
  ++version_;
}

void Mesh::garbage_collection() {
  if (!has_garbage_) return;
  // Each survivor's new index (kept in order), kInvalid for the deleted; and how many survive.
  auto renumber = [](const std::vector<char>& deleted, size_t size, Index& survivors) {
    std::vector<Index> map(size, kInvalid);
    survivors = 0;
    for (size_t i = 0; i < size; ++i)
      if (deleted.empty() || !deleted[i]) map[i] = survivors++;
    return map;
  };
  Index nv = 0, ne = 0, nf = 0;
  const std::vector<Index> vertex_map = renumber(vertex_deleted_, positions_.size(), nv);
  const std::vector<Index> edge_map = renumber(edge_deleted_, num_edges(), ne);
  const std::vector<Index> face_map = renumber(face_deleted_, face_halfedge_.size(), nf);
  auto halfedge = [&](Index h) { return h == kInvalid ? kInvalid : 2 * edge_map[h >> 1] + (h & 1u); };
  auto face_of = [&](Index f) { return f == kInvalid ? kInvalid : face_map[f]; };
  for (size_t v = 0; v < positions_.size(); ++v)
    if (vertex_map[v] != kInvalid) {
      positions_[vertex_map[v]] = positions_[v];
      vertex_halfedge_[vertex_map[v]] = halfedge(vertex_halfedge_[v]);
    }
  positions_.resize(nv);
  vertex_halfedge_.resize(nv);
  for (size_t h = 0; h < to_vertex_.size(); ++h) {
    const Index e = edge_map[h >> 1];
    if (e == kInvalid) continue;
    const Index to = 2 * e + (h & 1u);
    to_vertex_[to] = vertex_map[to_vertex_[h]];
    next_[to] = halfedge(next_[h]);
    prev_[to] = halfedge(prev_[h]);
    face_[to] = face_of(face_[h]);
  }
  for (auto* array : {&to_vertex_, &next_, &prev_, &face_}) array->resize(2 * size_t{ne});
  for (size_t f = 0; f < face_halfedge_.size(); ++f)
    if (face_map[f] != kInvalid) face_halfedge_[face_map[f]] = halfedge(face_halfedge_[f]);
  face_halfedge_.resize(nf);
  vertex_deleted_.clear();
  face_deleted_.clear();
  edge_deleted_.clear();
  has_garbage_ = false;
  ++version_;
}

namespace {
uint64_t directed_key(Index from, Index to) { return (uint64_t{from} << 32) | to; }
}  // namespace

std::optional<Mesh::BorderClosing> Mesh::close_borders(const std::vector<Vec3>& points,
                                                       const std::vector<std::array<Index, 3>>& triangles) {
  if (has_garbage_) return std::nullopt;
  const size_t old_vertices = num_vertices(), old_halfedges = num_halfedges();
  const size_t all_vertices = old_vertices + points.size();
  // The plan, checked in full before anything changes: the halfedge of each triangle side, and the
  // halfedge that will follow each taken or new one.
  std::vector<Index> side(3 * triangles.size());
  std::unordered_map<Index, Index> claimed_next;  // border halfedge taken -> its next in the new face
  std::unordered_map<uint64_t, Index> new_halfedge;
  std::vector<Index> new_to, new_next;  // per new halfedge (index - old_halfedges)
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& c = triangles[t];
    for (int k = 0; k < 3; ++k)
      if (c[k] >= all_vertices || c[k] == c[(k + 1) % 3]) return std::nullopt;
    for (int k = 0; k < 3; ++k) {
      const Index from = c[k], to = c[(k + 1) % 3];
      Index h = from < old_vertices && to < old_vertices ? find_halfedge(from, to) : kInvalid;
      if (h != kInvalid) {
        if (face_[h] != kInvalid || !claimed_next.emplace(h, kInvalid).second) return std::nullopt;
      } else if (const auto it = new_halfedge.find(directed_key(from, to)); it != new_halfedge.end()) {
        h = it->second;
        if (new_next[h - old_halfedges] != kInvalid) return std::nullopt;  // used twice one way
      } else {
        h = static_cast<Index>(old_halfedges + new_to.size());
        new_to.push_back(to), new_to.push_back(from);
        new_next.resize(new_to.size(), kInvalid);
        new_halfedge.emplace(directed_key(from, to), h);
        new_halfedge.emplace(directed_key(to, from), h ^ 1u);
      }
      side[3 * t + k] = h;
      // Marks the side used; the real next is filled in below.
      if (h >= old_halfedges) new_next[h - old_halfedges] = h;
    }
  }
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index h = side[3 * t + k], following = side[3 * t + (k + 1) % 3];
      (h >= old_halfedges ? new_next[h - old_halfedges] : claimed_next[h]) = following;
    }
  const auto next_after = [&](Index h) {
    if (h >= old_halfedges) return new_next[h - old_halfedges];
    const auto it = claimed_next.find(h);
    return it == claimed_next.end() ? next_[h] : it->second;
  };
  const auto to_after = [&](Index h) { return h >= old_halfedges ? new_to[h - old_halfedges] : to_vertex_[h]; };
  for (const Index next : new_next)
    if (next == kInvalid) return std::nullopt;  // a new edge with one side open
  std::unordered_map<Index, size_t> new_outgoing;
  std::unordered_map<Index, Index> first_outgoing;
  for (size_t i = 0; i < new_to.size(); ++i) {
    const Index h = static_cast<Index>(old_halfedges + i), from = to_after(h ^ 1u);
    ++new_outgoing[from];
    first_outgoing.emplace(from, h);
  }
  for (const auto& [h, following] : claimed_next) {
    if (!claimed_next.count(next_[h])) return std::nullopt;  // a loop taken only in part
    // A triangle on three taken sides whose other sides are one triangle would double it.
    const Index last = following < old_halfedges ? next_after(following) : kInvalid;
    if (last < old_halfedges && face_[h ^ 1u] != kInvalid && face_[following ^ 1u] == face_[h ^ 1u] &&
        face_[last ^ 1u] == face_[h ^ 1u] && face_degree(face_[h ^ 1u]) == 3)
      return std::nullopt;
    new_outgoing.emplace(to_vertex_[h ^ 1u], 0);
  }
  // Every vertex touched stays one fan: walking around it after the change meets all its
  // outgoing halfedges, old and new.
  for (const auto& [v, added] : new_outgoing) {
    size_t expected = added;
    const Index start = v < old_vertices ? vertex_halfedge_[v] : first_outgoing.at(v);
    if (start == kInvalid) return std::nullopt;  // an isolated vertex: which fan is unknown
    if (v < old_vertices) {
      Index h = start;
      do ++expected, h = next_[h ^ 1u];
      while (h != start);
    }
    size_t met = 0;
    Index h = start;
    do ++met, h = next_after(h ^ 1u);
    while (h != start && met <= expected);
    if (met != expected) return std::nullopt;
  }
  for (Index v = static_cast<Index>(old_vertices); v < all_vertices; ++v)
    if (!first_outgoing.count(v)) return std::nullopt;  // a point no triangle uses

  BorderClosing closing{old_vertices, old_halfedges, num_faces(), {}};
  for (const auto& entry : claimed_next)
    closing.claimed.push_back({entry.first, next_[entry.first], prev_[entry.first]});
  positions_.insert(positions_.end(), points.begin(), points.end());
  for (Index v = static_cast<Index>(old_vertices); v < all_vertices; ++v) vertex_halfedge_.push_back(first_outgoing[v]);
  to_vertex_.insert(to_vertex_.end(), new_to.begin(), new_to.end());
  next_.resize(to_vertex_.size());
  prev_.resize(to_vertex_.size());
  face_.resize(to_vertex_.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Index f = static_cast<Index>(face_halfedge_.size());
    face_halfedge_.push_back(side[3 * t]);
    for (int k = 0; k < 3; ++k) {
      const Index h = side[3 * t + k], following = side[3 * t + (k + 1) % 3];
      face_[h] = f;
      next_[h] = following;
      prev_[following] = h;
    }
  }
  if (!vertex_deleted_.empty()) vertex_deleted_.resize(num_vertices(), 0);
  if (!face_deleted_.empty()) face_deleted_.resize(num_faces(), 0);
  if (!edge_deleted_.empty()) edge_deleted_.resize(num_edges(), 0);
  ++version_;
  return closing;
}

void Mesh::reopen_borders(const BorderClosing& closing) {
  positions_.resize(closing.vertices);
  vertex_halfedge_.resize(closing.vertices);
  to_vertex_.resize(closing.halfedges);
  next_.resize(closing.halfedges);
  prev_.resize(closing.halfedges);
  face_.resize(closing.halfedges);
  face_halfedge_.resize(closing.faces);
  for (const auto& [h, old_next, old_prev] : closing.claimed)
    face_[h] = kInvalid, next_[h] = old_next, prev_[h] = old_prev;
  if (!vertex_deleted_.empty()) vertex_deleted_.resize(num_vertices());
  if (!face_deleted_.empty()) face_deleted_.resize(num_faces());
  if (!edge_deleted_.empty()) edge_deleted_.resize(num_edges());
  ++version_;
}

}  // namespace meshpro
