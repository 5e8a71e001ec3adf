// Mesh::build_oriented_manifold and Mesh::from_closed_manifold_soup: the direct build of faces that
// need no repair (consistently oriented, each edge in at most two faces, one fan per vertex), in a
// few linear passes; from_soup tries it first and repairs when it refuses.
#include <cstdint>
#include <optional>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

std::optional<Mesh> Mesh::from_closed_manifold_soup(const PolygonSoup& soup) {
  for (const Vec3& p : soup.points)
    if (!is_finite(p)) return std::nullopt;
  std::vector<Vec3> points = soup.points;
  return build_oriented_manifold(points, soup.face_offsets, soup.face_vertices, /*closed=*/true);
}

std::optional<Mesh> Mesh::build_oriented_manifold(std::vector<Vec3>& points, const std::vector<uint32_t>& offsets,
                                                  const std::vector<uint32_t>& corners, bool closed) {
  return build_oriented_manifold(points, offsets, corners, closed, nullptr);
}

std::optional<Mesh> Mesh::build_oriented_manifold(std::vector<Vec3>& points, const std::vector<uint32_t>& offsets,
                                                  std::vector<uint32_t>&& corners, bool closed) {
  return build_oriented_manifold(points, offsets, corners, closed, &corners);
}

std::optional<Mesh> Mesh::build_oriented_manifold(std::vector<Vec3>& points, const std::vector<uint32_t>& offsets,
                                                  const std::vector<uint32_t>& corners, bool closed,
                                                  std::vector<uint32_t>* release_corners) {
  // Few arrays a corner are held at once (a build this large holds the mesh it makes and little
  // more): triangles' next corners follow from their position, each corner's mate becomes its
  // halfedge in place, and what the links no longer need is freed before they are made.
  const bool triangles = offsets.empty();
  const size_t nv = points.size(), nc = corners.size(), nf = triangles ? nc / 3 : offsets.size() - 1;
  if (nf == 0 || nc >= kInvalid / 4 || (triangles && nc % 3 != 0)) return std::nullopt;
  auto first_corner = [&](size_t f) -> uint32_t { return triangles ? static_cast<uint32_t>(3 * f) : offsets[f]; };
  std::vector<Index> next_corner;  // of polygons' corners
  if (!triangles) next_corner.resize(nc);
  for (size_t f = 0; f < nf; ++f) {
    const uint32_t b = first_corner(f), e = first_corner(f + 1);
    if (e - b < 3) return std::nullopt;
    for (uint32_t c = b; c < e; ++c) {
      if (corners[c] >= nv) return std::nullopt;
      for (uint32_t d = b; d < c; ++d)
        if (corners[d] == corners[c]) return std::nullopt;  // degenerate or pinched face
      if (!triangles) next_corner[c] = c + 1 == e ? b : c + 1;
    }
  }
  // The corner following each corner in its face (its edge runs from corners[c] to corners[next]).
  auto next_of = [&](Index c) -> Index { return triangles ? (c % 3 == 2 ? c - 2 : c + 1) : next_corner[c]; };
  // Corners grouped by the vertex they leave (counting sort).
  std::vector<Index> first_out(nv + 1, 0);
  for (size_t c = 0; c < nc; ++c) ++first_out[corners[c] + 1];
  for (size_t v = 0; v < nv; ++v) first_out[v + 1] += first_out[v];
  std::vector<Index> outgoing(nc);
  {
    std::vector<Index> fill(first_out.begin(), first_out.end() - 1);
    for (size_t c = 0; c < nc; ++c) outgoing[fill[corners[c]]++] = static_cast<Index>(c);
  }
  // Each corner u -> v meets at most one corner v -> u (exactly one when closed); a second corner
  // u -> v finds its mate taken, or, on a border, shares the edge's direction.
  constexpr Index kNoMate = kInvalid / 2, kNumbered = kInvalid / 2 + 1;  // below both: a corner
  std::vector<Index> mate(nc, kNoMate);
  std::vector<Index> border_leaving;  // per vertex: the border corner leaving it, if any
  for (size_t c = 0; c < nc; ++c) {
    if (mate[c] != kNoMate) continue;
    const Index u = corners[c], v = corners[next_of(c)];
    Index found = kNoMate;
    for (Index k = first_out[v]; k < first_out[v + 1]; ++k) {
      const Index d = outgoing[k];
      if (corners[next_of(d)] != u) continue;
      if (found != kNoMate) return std::nullopt;  // an edge of more than two faces
      found = d;
    }
    if (found == kNoMate) {
      if (closed) return std::nullopt;
      for (Index k = first_out[u]; k < first_out[u + 1]; ++k)
        if (outgoing[k] != c && corners[next_of(outgoing[k])] == v) return std::nullopt;  // one way twice
      if (border_leaving.empty()) border_leaving.assign(nv, kInvalid);
      if (border_leaving[u] != kInvalid) return std::nullopt;  // two borders through one vertex: several fans
      border_leaving[u] = static_cast<Index>(c);
      continue;
    }
    if (mate[found] != kNoMate) return std::nullopt;  // inconsistently oriented
    mate[c] = found;
    mate[found] = static_cast<Index>(c);
  }
  // A face and its reversed copy close each other up: the repairing build drops the copy as a
  // duplicate face, so such a soup is not one this build makes. A face is one when every corner of
  // it is mated into the face across its first edge, and that face is as long.
  for (size_t f = 0; f < nf; ++f) {
    const uint32_t b = first_corner(f), e = first_corner(f + 1);
    const Index across = mate[b];
    if (across == kNoMate) continue;
    Index first = across - across % 3, last = first + 2;
    if (!triangles) {
      for (last = across; next_corner[last] == last + 1;) ++last;
      first = next_corner[last];
    }
    if (last + 1 - first != e - b) continue;
    bool reversed_copy = true;
    for (uint32_t c = b; c < e && reversed_copy; ++c) reversed_copy = mate[c] >= first && mate[c] <= last;
    if (reversed_copy) return std::nullopt;
  }
  // One fan per vertex: turning about v from a corner leaving it (the border's, if any), across
  // the edge arriving before it to the corner leaving v in the next face, must meet every corner
  // leaving v.
  auto previous_of = [&](Index c) -> Index {
    if (triangles) return c % 3 == 0 ? c + 2 : c - 1;
    if (c > 0 && next_corner[c - 1] == c) return c - 1;
    // c opens its face: the face's last corner leads back to it. Only a face's first corner scans,
    // so a large polygon costs its degree, not its degree squared.
    Index last = c;
    while (next_corner[last] != c) ++last;
    return last;
  };
  for (size_t v = 0; v < nv; ++v) {
    const Index degree = first_out[v + 1] - first_out[v];
    if (degree == 0) continue;
    const bool on_border = !border_leaving.empty() && border_leaving[v] != kInvalid;
    const Index start = on_border ? border_leaving[v] : outgoing[first_out[v]];
    Index c = start, steps = 1;
    for (Index across; (across = mate[previous_of(c)]) != kNoMate && across != start; c = across)
      if (++steps > degree) return std::nullopt;
    if (steps != degree) return std::nullopt;                              // a pinched vertex: several fans
    if (!on_border && mate[previous_of(c)] != start) return std::nullopt;  // open without a border corner
  }
  for (auto* done : {&outgoing, &first_out}) std::vector<Index>().swap(*done);
  // The mesh is sure to be built from here. Halfedges come in opposite pairs h, h^1, numbered in
  // corner order; a corner on the border gets the even one, and its twin is the border's. Each
  // corner's mate is replaced by its halfedge (marked numbered until all are), so that one array
  // serves both.
  std::vector<Index>& halfedge_of = mate;
  Index pairs = 0;
  for (size_t c = 0; c < nc; ++c) {
    if (halfedge_of[c] >= kNumbered) continue;
    const Index m = halfedge_of[c];
    halfedge_of[c] = kNumbered + 2 * pairs;
    if (m != kNoMate) halfedge_of[m] = kNumbered + 2 * pairs + 1;
    ++pairs;
  }
  for (Index& h : halfedge_of) h -= kNumbered;
  const size_t nh = 2 * size_t{pairs};
  // The links in turn, so that given-up corners go before the last two are made.
  std::vector<Index> to_vertex(nh);
  const bool has_border = !border_leaving.empty();
  for (size_t c = 0; c < nc; ++c) {
    const Index h = halfedge_of[c];
    to_vertex[h] = corners[next_of(c)];
    if (has_border && border_leaving[corners[c]] == c) to_vertex[h ^ 1u] = corners[c];
  }
  if (release_corners) std::vector<uint32_t>().swap(*release_corners);
  std::vector<Index> next(nh), face(nh, kInvalid);
  for (size_t f = 0; f < nf; ++f)
    for (uint32_t c = first_corner(f); c < first_corner(f + 1); ++c) {
      const Index h = halfedge_of[c];
      next[h] = halfedge_of[next_of(c)];
      face[h] = static_cast<Index>(f);
    }
  if (has_border) {
    // A border halfedge runs on to the border halfedge leaving the vertex it reaches: the twin of
    // the border corner arriving there.
    std::vector<Index>& border_out = border_leaving;  // now per vertex: the border halfedge leaving it
    std::fill(border_out.begin(), border_out.end(), kInvalid);
    for (size_t h = 1; h < nh; h += 2)
      if (face[h] == kInvalid) border_out[to_vertex[h ^ 1u]] = static_cast<Index>(h);
    for (size_t h = 1; h < nh; h += 2)
      if (face[h] == kInvalid) next[h] = border_out[to_vertex[h]];
  }
  // Faces start at the halfedge ending in their first listed vertex, as from_soup does: the one
  // of their last corner.
  std::vector<Index> face_start(nf);
  for (size_t f = 0; f < nf; ++f) face_start[f] = halfedge_of[first_corner(f + 1) - 1];
  for (auto* done : {&halfedge_of, &border_leaving, &next_corner}) std::vector<Index>().swap(*done);
  Mesh mesh = from_halfedges(std::move(points), std::move(to_vertex), std::move(next), std::move(face), nf);
  mesh.face_halfedge_ = std::move(face_start);
  return mesh;
}

}  // namespace meshpro
