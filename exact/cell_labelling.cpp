#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

#include "approx/mesh/disjoint_sets.h"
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
// The pieces a ray along axis `a` from a start in the box `start` can meet are among those whose
// boxes, projected along `a`, overlap the start's: a uniform grid over those projections answers
// that with the few pieces over the start, where a scan of every piece costs parts x pieces (10,000
// disjoint cubes: 10,000 rays, each over 120,000 pieces). Pieces covering more than kMostCells cells
// are listed apart and offered to every ray.
class RayCandidates {
 public:
  static constexpr size_t kMostCells = 64;

  RayCandidates(const std::vector<CGAL::Bbox_3>& boxes, int axis) : i_((axis + 1) % 3), j_((axis + 2) % 3) {
    CGAL::Bbox_3 all;
    for (const auto& b : boxes) all += b;
    lo_ = {all.min(i_), all.min(j_)};
    const double extent_i = std::max(all.max(i_) - lo_[0], 1e-300), extent_j = std::max(all.max(j_) - lo_[1], 1e-300);
    // About one cell per piece, square in the projection.
    const double n = static_cast<double>(std::max<size_t>(boxes.size(), 1));
    const double side = std::sqrt(extent_i * extent_j / n);
    cells_[0] = static_cast<size_t>(std::clamp(extent_i / std::max(side, 1e-300), 1.0, 4096.0));
    cells_[1] = static_cast<size_t>(std::clamp(extent_j / std::max(side, 1e-300), 1.0, 4096.0));
    size_[0] = extent_i / cells_[0];
    size_[1] = extent_j / cells_[1];
    // Counting sort of the gridded pieces by cell: counts, offsets, then the lists.
    std::vector<std::pair<Id, std::array<size_t, 4>>> gridded;  // a piece and the cells it spans
    offsets_.assign(cells_[0] * cells_[1] + 1, 0);
    for (size_t t = 0; t < boxes.size(); ++t) {
      const auto s = span(boxes[t].min(i_), boxes[t].max(i_), boxes[t].min(j_), boxes[t].max(j_));
      if ((s[1] - s[0] + 1) * (s[3] - s[2] + 1) > kMostCells) {
        wide_.push_back(static_cast<Id>(t));
        continue;
      }
      gridded.push_back({static_cast<Id>(t), s});
      for (size_t x = s[0]; x <= s[1]; ++x)
        for (size_t y = s[2]; y <= s[3]; ++y) ++offsets_[x * cells_[1] + y + 1];
    }
    for (size_t c = 1; c < offsets_.size(); ++c) offsets_[c] += offsets_[c - 1];
    ids_.resize(offsets_.back());
    std::vector<size_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (const auto& [t, s] : gridded) {
      for (size_t x = s[0]; x <= s[1]; ++x)
        for (size_t y = s[2]; y <= s[3]; ++y) ids_[fill[x * cells_[1] + y]++] = t;
    }
    seen_.assign(boxes.size(), 0);
  }

  // Calls fn(t) once for every piece t whose projected box may overlap the start's.
  template <class Fn>
  void for_each(const CGAL::Bbox_3& start, Fn&& fn) {
    ++stamp_;
    for (const Id t : wide_) fn(t);
    const auto s = span(start.min(i_), start.max(i_), start.min(j_), start.max(j_));
    for (size_t x = s[0]; x <= s[1]; ++x)
      for (size_t y = s[2]; y <= s[3]; ++y) {
        const size_t c = x * cells_[1] + y;
        for (size_t k = offsets_[c]; k < offsets_[c + 1]; ++k)
          if (const Id t = ids_[k]; seen_[t] != stamp_) seen_[t] = stamp_, fn(t);
      }
  }

 private:
  // The cells [x0, x1] x [y0, y1] a projected box covers, clamped to the grid (boxes beyond it
  // fall in its edge cells, which hold every piece that reaches there).
  std::array<size_t, 4> span(double min_i, double max_i, double min_j, double max_j) const {
    const auto cell = [&](double v, int k) {
      return static_cast<size_t>(std::clamp((v - lo_[k]) / size_[k], 0.0, static_cast<double>(cells_[k] - 1)));
    };
    return {cell(min_i, 0), cell(max_i, 0), cell(min_j, 1), cell(max_j, 1)};
  }

  int i_, j_;
  std::array<double, 2> lo_{}, size_{};
  std::array<size_t, 2> cells_{};
  std::vector<size_t> offsets_;
  std::vector<Id> ids_, wide_;
  std::vector<uint32_t> seen_;
  uint32_t stamp_ = 0;
};

// The seed rays' candidates, with their boxes: every piece for the first few seeds, then a grid
// per ray axis, built when a mesh turns out to have more parts than a scan of every piece affords.
// A connected part of the arrangement is closed in the winding sense by itself (all the pieces at
// an edge are of one part), so its winding number is zero outside its box: a ray counts only the
// pieces of the parts whose boxes hold its start (a row of 100 disjoint cubes: one, not 100).
class SeedRays {
 public:
  SeedRays(const std::vector<Piece>& pieces, const PointTable& table, std::vector<Id> part_of_piece)
      : part_(std::move(part_of_piece)) {
    boxes_.reserve(pieces.size());
    for (const Piece& piece : pieces) boxes_.push_back(box_of(table, piece.v));
    part_boxes_.resize(pieces.size());
    for (Id t = 0; t < pieces.size(); ++t) part_boxes_[part_[t]] += boxes_[t];
  }
  template <class Fn>
  void for_each_candidate(Id seed, int axis, const CGAL::Bbox_3& start, Fn&& fn) {
    const Id own = part_[seed];
    const auto with_box = [&](Id t) {
      if (part_[t] != own && !CGAL::do_overlap(part_boxes_[part_[t]], start)) return;
      fn(t, boxes_[t]);
    };
    if (++rays_ <= kScannedRays) {
      for (Id t = 0; t < boxes_.size(); ++t) with_box(t);
      return;
    }
    if (!grids_[axis]) grids_[axis].emplace(boxes_, axis);
    grids_[axis]->for_each(start, with_box);
  }

 private:
  static constexpr size_t kScannedRays = 8;
  size_t rays_ = 0;
  std::vector<Id> part_;                          // each piece's part, named by its smallest piece
  std::vector<CGAL::Bbox_3> boxes_, part_boxes_;  // per piece; per part (at its name)
  std::array<std::optional<RayCandidates>, 3> grids_;
};

Winding seed_winding(const std::vector<Piece>& pieces, const PointTable& table, Id seed, SeedRays& rays) {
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
  rays.for_each_candidate(seed, a, pb, [&](Id t, const CGAL::Bbox_3& b) {
    if (t == seed) return;
    if (b.max(a) < pb.min(a) || b.max(i) < pb.min(i) || b.min(i) > pb.max(i) || b.max(j) < pb.min(j) ||
        b.min(j) > pb.max(j))
      return;
    const auto c = corners_of(table, pieces[t].v);
    const Point2 u(c[0]->cartesian(i), c[0]->cartesian(j)), v(c[1]->cartesian(i), c[1]->cartesian(j)),
        x(c[2]->cartesian(i), c[2]->cartesian(j));
    const int facing = static_cast<int>(CGAL::orientation(u, v, x));  // the sign of the normal along the ray
    if (facing == 0 || turn(u, v) != facing || turn(v, x) != facing || turn(x, u) != facing) return;
    const int side = static_cast<int>(
        CGAL::sign((p - *c[0]) * CGAL::cross_product(*c[1] - *c[0], *c[2] - *c[0])));  // where p is from its plane
    if (side == 0) throw std::logic_error("a piece's centroid lies on another piece (a bug in the arrangement)");
    // The ray meets the plane ahead of p when p is behind it along the ray's direction.
    if (side != facing) w = w + times(facing, pieces[t].delta);
  });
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

// Each piece's connected part (pieces joined at their edges), named by its smallest piece.
std::vector<Id> parts_of(size_t num_pieces, const EdgeUses& edges) {
  DisjointSets sets(num_pieces);
  for (size_t e = 0; e < edges.across.size(); ++e)
    if (edges.across[e] < edges.crossing_base) sets.unite(static_cast<Index>(e / 3), edges.across[e] / 3);
  for (size_t g = 0; g + 1 < edges.crossing_offset.size(); ++g)
    for (Id k = edges.crossing_offset[g] + 1; k < edges.crossing_offset[g + 1]; ++k)
      sets.unite(edges.crossing_pieces[edges.crossing_offset[g]].first, edges.crossing_pieces[k].first);
  std::vector<Id> part(num_pieces);
  for (size_t t = 0; t < num_pieces; ++t) part[t] = sets.find(static_cast<Index>(t));
  return part;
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
  SeedRays rays(pieces, table, parts_of(pieces.size(), edges));
  for (Id seed = 0; seed < pieces.size(); ++seed) {
    if (known[seed]) continue;
    ++components;
    in_front[seed] = seed_winding(pieces, table, seed, rays);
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
