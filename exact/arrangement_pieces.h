#pragma once
// The pieces of a mesh arrangement and the cells between them, for the translation units of
// exact/ only: mesh_arrangement.cpp cuts the operands' faces into pieces, label_cells gives each
// piece the winding numbers of the cell in front of it, and selected_surface keeps the pieces
// between the cells a selection keeps and the others.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "approx/common/errors.h"
#include "exact/mesh_arrangement.h"
#include "exact/point_table.h"

namespace meshpro::exact {

using Id = PointId;
using Corners = std::array<Id, 3>;
// Winding numbers, and how crossing a piece changes them, per operand (at most two), in 16 bits so
// that a piece holds 16 bytes: only more than 32767 layers of surface at one place exceed them,
// which is refused rather than wrapped.
using Winding = std::array<int16_t, 2>;

inline int16_t checked_winding(int w) {
  if (w < INT16_MIN || w > INT16_MAX)
    throw PreconditionError("the surfaces overlap in more than 32767 layers, more than winding numbers are kept for");
  return static_cast<int16_t>(w);
}
inline Winding operator+(const Winding& a, const Winding& b) {
  return {checked_winding(a[0] + b[0]), checked_winding(a[1] + b[1])};
}
inline Winding operator-(const Winding& a, const Winding& b) {
  return {checked_winding(a[0] - b[0]), checked_winding(a[1] - b[1])};
}
inline Winding times(int s, const Winding& w) { return {checked_winding(s * w[0]), checked_winding(s * w[1])}; }
// The change across one face of operand o, as it faces.
inline Winding unit_winding(size_t o) { return o == 0 ? Winding{1, 0} : Winding{0, 1}; }

// A triangle of the arrangement, with how crossing it from front to back changes each operand's
// winding number (+1 for one copy of the operand's face with this orientation, -1 reversed).
struct Piece {
  Corners v;
  Winding delta;
};

// The pieces known to be coplanar: the pieces of one cut triangle, or of one set of overlapping
// coplanar triangles, share the plane of that triangle (of the set's first). The pieces before
// `first_cut` are input triangles as they were, each the only piece from its plane, so only the
// cut ones' planes are kept.
struct PiecePlanes {
  size_t first_cut = 0;
  std::vector<Id> of_cut;  // the input triangle whose plane holds piece first_cut + k
  bool same(size_t p, size_t q) const {
    return p >= first_cut && q >= first_cut && of_cut[p - first_cut] == of_cut[q - first_cut];
  }
};

// One triangle's use of an edge, found at the edge's lower end.
struct EdgeUse {
  Id other;      // the edge's upper end
  Id edge;       // 3 * triangle + e: edge e runs from corner e to the next
  bool forward;  // whether the triangle runs it from the lower end to the upper
};

// Calls visit(lower, uses, count) for each edge of the triangles corners_of(0 .. n - 1), with
// every triangle's use of it, until a visit returns false; returns whether none did. A triangle is
// listed at its two lower corners only (compressed rows), so each edge is found once, at its lower
// end, from two entries a triangle.
template <class CornersOf, class Visit>
bool for_each_edge(size_t num_triangles, size_t num_points, CornersOf corners_of, Visit visit) {
  auto lower_corners = [&](size_t t) {
    const Corners& c = corners_of(t);
    const int top = c[0] > c[1] ? (c[0] > c[2] ? 0 : 2) : (c[1] > c[2] ? 1 : 2);
    return std::array<Id, 2>{c[(top + 1) % 3], c[(top + 2) % 3]};
  };
  std::vector<Id> offset(num_points + 1, 0), listed(2 * num_triangles);
  for (size_t t = 0; t < num_triangles; ++t)
    for (Id v : lower_corners(t)) ++offset[v + 1];
  for (size_t v = 0; v < num_points; ++v) offset[v + 1] += offset[v];
  {
    std::vector<Id> fill(offset.begin(), offset.end() - 1);
    for (size_t t = 0; t < num_triangles; ++t)
      for (Id v : lower_corners(t)) listed[fill[v]++] = static_cast<Id>(t);
  }
  std::vector<EdgeUse> uses;
  for (Id a = 0; a < num_points; ++a) {
    uses.clear();
    for (Id k = offset[a]; k < offset[a + 1]; ++k) {
      const Id t = listed[k];
      const Corners& c = corners_of(t);
      const int at = c[0] == a ? 0 : c[1] == a ? 1 : 2;
      const Id next = c[(at + 1) % 3], previous = c[(at + 2) % 3];
      if (next > a) uses.push_back({next, 3 * t + at, true});
      if (previous > a) uses.push_back({previous, 3 * t + (at + 2) % 3, false});
    }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) { return x.other < y.other; });
    for (size_t i = 0, j = 0; i < uses.size(); i = j) {
      while (j < uses.size() && uses[j].other == uses[i].other) ++j;
      if (!visit(a, &uses[i], j - i)) return false;
    }
  }
  return true;
}

// An edge's uses weighted by each triangle's winding change: zero at every edge of a closed surface,
// which uses its edges as often one way as the other.
template <class DeltaOf>
Winding excess_of(const EdgeUse* uses, size_t count, DeltaOf delta_of) {
  Winding sum{0, 0};
  for (size_t k = 0; k < count; ++k) sum = sum + times(uses[k].forward ? 1 : -1, delta_of(uses[k].edge / 3));
  return sum;
}

// The first edge whose uses, weighted by each triangle's winding change, do not cancel.
template <class CornersOf, class DeltaOf>
bool find_unbalanced_edge(size_t num_triangles, size_t num_points, CornersOf corners_of, DeltaOf delta_of, Id& from,
                          Id& to, size_t& operand, int& excess) {
  return !for_each_edge(num_triangles, num_points, corners_of, [&](Id lower, const EdgeUse* uses, size_t count) {
    const Winding sum = excess_of(uses, count, delta_of);
    for (size_t o = 0; o < 2; ++o)
      if (sum[o] != 0) {
        from = lower, to = uses[0].other, operand = o, excess = sum[o];
        return false;
      }
    return true;
  });
}

// The winding numbers in front of each piece: propagated across the pieces around each edge, sorted
// exactly about it where more than two meet, and placed for each connected component by one exact
// ray. The pieces must bound closed cells (at each edge, its uses weighted by the winding changes
// cancel); throws std::logic_error when they do not or when two pieces overlap at an edge, which
// would be a bug in the cutting. `components` gets how many connected components there are.
std::vector<Winding> label_cells(const std::vector<Piece>& pieces, const PiecePlanes& planes, const PointTable& table,
                                 size_t& components);

// The surface between the cells `keep` selects and the others: the pieces with a kept cell on one
// side only, facing out of it, given the winding numbers in front of each piece.
ArrangementSolid selected_surface(const std::vector<Piece>& pieces, const std::vector<Winding>& front,
                                  const PointTable& table, CellSelection keep);

}  // namespace meshpro::exact
