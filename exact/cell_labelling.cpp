#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "exact/arrangement_pieces.h"

namespace meshpro::exact {

namespace {

using Point2 = Kernel::Point_2;
using Vector = Kernel::Vector_3;

std::array<const Point*, 3> corners_of(const PointTable& table, const Corners& c) {
  return {&table.point(c[0]), &table.point(c[1]), &table.point(c[2])};
}
CGAL::Bbox_3 box_of(const PointTable& table, const Corners& c) {
  return table.box(c[0]) + table.box(c[1]) + table.box(c[2]);
}

// The winding numbers in front of a piece that nothing labelled yet reaches: counted exactly along
// a ray from its centroid parallel to an axis, the ray's start perturbed symbolically (by e along
// the next axis, e^2 along the one after) so that it meets no edge or corner.
Winding seed_winding(const std::vector<Piece>& pieces, const PointTable& table, Id seed) {
  const auto s = corners_of(table, pieces[seed].v);
  const Vector n = CGAL::cross_product(*s[1] - *s[0], *s[2] - *s[0]);
  int a = 0;  // the ray's axis: the one the normal is smallest on, so that it is not along the normal
  for (int k = 1; k < 3; ++k)
    if (std::fabs(CGAL::to_double(n[k])) < std::fabs(CGAL::to_double(n[a]))) a = k;
  const int i = (a + 1) % 3, j = (a + 2) % 3;
  const Point p = CGAL::centroid(*s[0], *s[1], *s[2]);
  const CGAL::Bbox_3 pb = p.bbox();
  const Point2 q(p[i], p[j]);
  // Perturbed, the start is off every line through two projected corners.
  auto turn = [&](const Point2& u, const Point2& v) {
    const CGAL::Orientation o = CGAL::orientation(u, v, q);
    if (o != CGAL::COLLINEAR) return static_cast<int>(o);
    const CGAL::Comparison_result y = CGAL::compare_y(u, v);
    return y != CGAL::EQUAL ? static_cast<int>(y) : static_cast<int>(CGAL::compare_x(v, u));
  };
  Winding w{0, 0};
  for (Id t = 0; t < pieces.size(); ++t) {
    if (t == seed) continue;
    const CGAL::Bbox_3 b = box_of(table, pieces[t].v);
    if (b.max(a) < pb.min(a) || b.max(i) < pb.min(i) || b.min(i) > pb.max(i) || b.max(j) < pb.min(j) ||
        b.min(j) > pb.max(j))
      continue;
    const auto c = corners_of(table, pieces[t].v);
    const Point2 u(c[0]->cartesian(i), c[0]->cartesian(j)), v(c[1]->cartesian(i), c[1]->cartesian(j)),
        x(c[2]->cartesian(i), c[2]->cartesian(j));
    const int facing = static_cast<int>(CGAL::orientation(u, v, x));  // the sign of the normal along the ray
    if (facing == 0 || turn(u, v) != facing || turn(v, x) != facing || turn(x, u) != facing) continue;
    const int side = static_cast<int>(
        CGAL::sign((p - *c[0]) * CGAL::cross_product(*c[1] - *c[0], *c[2] - *c[0])));  // where p is from its plane
    if (side == 0) throw std::logic_error("a piece's centroid lies on another piece (a bug in the arrangement)");
    // The ray meets the plane ahead of p when p is behind it along the ray's direction.
    if (side != facing) w = w + times(facing, pieces[t].delta);
  }
  const int along = static_cast<int>(CGAL::sign(n[a]));
  const int offside =
      CGAL::sign(n[i]) != CGAL::ZERO ? static_cast<int>(CGAL::sign(n[i])) : static_cast<int>(CGAL::sign(n[j]));
  // The perturbed start is off the seed's plane, on the side `offside` says; the ray crosses the
  // seed itself when it heads back through the plane.
  if (along != 0 && offside != along) w = w + times(along, pieces[seed].delta);
  return offside > 0 ? w : w - pieces[seed].delta;
}

// How the pieces meet at each edge (edge e of piece t runs from its corner e to the next, and
// 3 * t + e names it). Where exactly two pieces meet, running opposite ways with the same winding
// change, the cell in front does not change across the edge: across[3t+e] is the other piece's
// edge, and the labelling steps over it without sorting. Where more meet (where surfaces cross),
// across[3t+e] is crossing_base + g for the g-th such edge, whose pieces are listed to be sorted
// about it.
struct EdgeUses {
  Id crossing_base = 0;  // 3 * pieces
  std::vector<Id> across;
  std::vector<Id> crossing_offset{0};
  std::vector<std::pair<Id, bool>> crossing_pieces;  // a piece, and whether it runs from the lower end
};

// Throws when an edge's uses, weighted by the winding changes, do not cancel: the arrangement of
// closed surfaces would be open there.
EdgeUses edge_uses(const std::vector<Piece>& pieces, size_t num_points) {
  // across holds 3 * pieces edges and then at most one crossing edge for every two of them.
  if (3 * pieces.size() + 3 * pieces.size() / 2 >= kNoPoint)
    throw std::length_error("too many pieces in the arrangement");
  EdgeUses result;
  result.crossing_base = static_cast<Id>(3 * pieces.size());
  result.across.resize(3 * pieces.size());
  auto corners_of = [&](size_t t) -> const Corners& { return pieces[t].v; };
  auto delta_of = [&](Id t) { return pieces[t].delta; };
  for_each_edge(pieces.size(), num_points, corners_of, [&](Id, const EdgeUse* uses, size_t count) {
    const Winding excess = excess_of(uses, count, delta_of);
    if (excess[0] != 0 || excess[1] != 0)
      throw std::logic_error("the arrangement of closed surfaces is open at an edge (a bug in its cutting)");
    // Two uses that cancel running opposite ways have the same winding change (a merged piece's
    // change may be negative: two running the same way can cancel too, and are sorted).
    if (count == 2 && uses[0].forward != uses[1].forward) {
      result.across[uses[0].edge] = uses[1].edge;
      result.across[uses[1].edge] = uses[0].edge;
      return true;
    }
    const Id g = static_cast<Id>(result.crossing_offset.size() - 1);
    for (size_t k = 0; k < count; ++k) {
      result.across[uses[k].edge] = result.crossing_base + g;
      result.crossing_pieces.push_back({uses[k].edge / 3, uses[k].forward});
    }
    result.crossing_offset.push_back(static_cast<Id>(result.crossing_pieces.size()));
    return true;
  });
  return result;
}

}  // namespace

std::vector<Winding> label_cells(const std::vector<Piece>& pieces, const PiecePlanes& planes, const PointTable& table,
                                 size_t& components) {
  const EdgeUses edges = edge_uses(pieces, table.size());
  std::vector<Winding> in_front(pieces.size(), {0, 0});
  std::vector<char> known(pieces.size(), 0);

  std::deque<Id> queue;
  std::vector<std::pair<Id, bool>> around;  // pieces at an edge, and whether they run along it
  components = 0;
  for (Id seed = 0; seed < pieces.size(); ++seed) {
    if (known[seed]) continue;
    ++components;
    in_front[seed] = seed_winding(pieces, table, seed);
    known[seed] = 1;
    queue.push_back(seed);
    while (!queue.empty()) {
      const Id t = queue.front();
      queue.pop_front();
      for (int e = 0; e < 3; ++e) {
        const Id across = edges.across[3 * t + e];
        if (across < edges.crossing_base) {
          const Id q = across / 3;
          if (!known[q]) {
            in_front[q] = in_front[t];
            known[q] = 1;
            queue.push_back(q);
          } else if (in_front[q] != in_front[t]) {
            throw std::logic_error("the arrangement's winding numbers disagree (a bug)");
          }
          continue;
        }
        const Id a = pieces[t].v[e], b = pieces[t].v[(e + 1) % 3];
        around.clear();
        bool all_known = true;
        const Id g = across - edges.crossing_base;
        for (Id k = edges.crossing_offset[g]; k < edges.crossing_offset[g + 1]; ++k) {
          const auto [q, from_lower] = edges.crossing_pieces[k];
          around.push_back({q, from_lower == (a < b)});  // whether q runs a -> b
          all_known = all_known && known[q];
        }
        if (all_known) continue;
        if (around.size() > 2) {
          // Sorted counter-clockwise about a -> b from t, which comes first.
          const Point& pa = table.point(a);
          auto third = [&](Id q) {
            const Corners& c = pieces[q].v;
            for (Id v : c)
              if (v != a && v != b) return table.point(v) - pa;
            return Vector();
          };
          const AboutAxis order{table.point(b) - pa, third(t)};
          struct Keyed {
            Vector direction;
            int half;
            std::pair<Id, bool> piece;
          };
          std::vector<Keyed> keyed;
          for (const auto& x : around) {
            // A piece in t's plane at the edge lies opposite t (testing that would need exact values).
            const bool start = x.first == t, opposite = !start && planes.same(x.first, t);
            const Vector direction = start ? order.start : third(x.first);
            keyed.push_back({direction, start ? 0 : opposite ? 2 : order.half(direction), x});
          }
          std::sort(keyed.begin(), keyed.end(), [&](const Keyed& x, const Keyed& y) {
            if (x.piece.first == t) return y.piece.first != t;
            if (y.piece.first == t) return false;
            return order.compare(x.direction, x.half, y.direction, y.half) < 0;
          });
          for (size_t k = 0; k < keyed.size(); ++k) {
            around[k] = keyed[k].piece;
            if (k > 0 &&
                order.compare(keyed[k - 1].direction, keyed[k - 1].half, keyed[k].direction, keyed[k].half) == 0)
              throw std::logic_error("two pieces of the arrangement overlap at an edge (a bug in its cutting)");
          }
        } else if (around[0].first != t) {
          std::swap(around[0], around[1]);
        }
        // Walking counter-clockwise: a piece running along the axis has its front ahead.
        Winding wedge = in_front[t];
        for (size_t k = 1; k < around.size(); ++k) {
          const auto [q, forward] = around[k];
          const Winding front = forward ? wedge - pieces[q].delta : wedge;
          wedge = forward ? front : wedge + pieces[q].delta;
          if (known[q]) {
            if (in_front[q] != front) throw std::logic_error("the arrangement's winding numbers disagree (a bug)");
            continue;
          }
          in_front[q] = front;
          known[q] = 1;
          queue.push_back(q);
        }
      }
    }
  }
  return in_front;
}

ArrangementSolid selected_surface(const std::vector<Piece>& pieces, const std::vector<Winding>& front,
                                  const PointTable& table, CellSelection keep) {
  auto inside = [keep](const Winding& w) {
    switch (keep) {
      case CellSelection::Union:
        return w[0] > 0 || w[1] > 0;
      case CellSelection::Intersection:
        return w[0] > 0 && w[1] > 0;
      case CellSelection::Difference:
        return w[0] > 0 && w[1] <= 0;
      case CellSelection::Inside:
        return w[0] > 0;
    }
    return false;
  };
  // The kept pieces and their points first, so that the solid's arrays are made at their size.
  std::vector<int8_t> facing(pieces.size(), 0);  // +1 kept as it faces, -1 kept reversed, 0 dropped
  std::vector<Index> index(table.size(), kInvalid);
  size_t kept = 0, points = 0;
  ArrangementSolid solid;
  for (size_t t = 0; t < pieces.size(); ++t) {
    const Winding behind_winding = front[t] + pieces[t].delta;
    for (int k = 0; k < 2; ++k)
      if ((front[t][k] > 0) != (behind_winding[k] > 0)) solid.encloses_volume[k] = true;
    const bool in_front = inside(front[t]), behind = inside(behind_winding);
    if (in_front == behind) continue;
    facing[t] = behind ? 1 : -1;  // facing out: the kept side behind
    ++kept;
    for (Id v : pieces[t].v)
      if (index[v] == kInvalid) index[v] = static_cast<Index>(points++);
  }
  solid.positions.resize(points);
  solid.corners.reserve(3 * kept);
  for (Id v = 0; v < table.size(); ++v) {
    if (index[v] == kInvalid) continue;
    if (table.is_double(v)) {
      const Doubles& d = table.doubles_of(v);
      solid.positions[index[v]] = {d[0], d[1], d[2]};
    } else {
      const Point& p = table.point(v);
      solid.positions[index[v]] = {round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())};
      solid.exact_points.emplace_back(index[v], p);
    }
  }
  std::sort(solid.exact_points.begin(), solid.exact_points.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (size_t t = 0; t < pieces.size(); ++t) {
    const Corners& v = pieces[t].v;
    if (facing[t] == 0) continue;
    solid.corners.push_back(index[v[0]]);
    solid.corners.push_back(index[facing[t] > 0 ? v[1] : v[2]]);
    solid.corners.push_back(index[facing[t] > 0 ? v[2] : v[1]]);
  }
  return solid;
}

}  // namespace meshpro::exact
