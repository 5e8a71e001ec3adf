#include "exact/mesh_arrangement.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "approx/common/errors.h"
#include "approx/mesh/disjoint_sets.h"
#include "exact/arrangement_pieces.h"
#include "exact/point_table.h"
#include "exact/triangle_contact.h"

namespace meshpro::exact {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Vector = Kernel::Vector_3;
constexpr Id kNone = kNoPoint;

// Gives back the containers' memory (clear() would keep it).
template <class... Containers>
void release(Containers&... containers) {
  ((containers = Containers()), ...);
}

// Calls visit(corners, operand) for each triangle of the operands with three distinct corners,
// its points welded into `table` (a triangle with two equal corners has no area, and its uses of
// an edge cancel). A double form's polygons are fanned from their first corner, as everywhere. The
// table reads the operands' double points where they are: it must not outlive them.
template <class Visit>
void for_each_welded_triangle(const std::vector<ArrangementOperand>& operands, PointTable& table, Visit visit) {
  auto visit_proper = [&](const Corners& c, size_t o) {
    if (c[0] != c[1] && c[1] != c[2] && c[2] != c[0]) visit(c, static_cast<uint8_t>(o));
  };
  for (size_t o = 0; o < operands.size(); ++o) {
    if (operands[o].mesh) {
      const Mesh& mesh = *operands[o].mesh;
      static const std::vector<std::pair<Index, Point>> none;
      const auto& exact_points = operands[o].exact_points ? *operands[o].exact_points : none;
      std::vector<Id> id(mesh.num_vertices(), kNone);
      for_each_vertex_point(mesh.num_vertices(), exact_points, [&](Index v, const Point* exact) {
        id[v] = exact ? table.index_of(*exact) : table.index_of_lasting(mesh.position(v));
      });
      for (Index f = 0; f < mesh.num_faces(); ++f)
        if (!mesh.is_deleted_face(f))
          mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) { visit_proper({id[a], id[b], id[c]}, o); });
      continue;
    }
    const SurfaceMesh& mesh = *operands[o].surface;
    std::vector<Id> id(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), kNone);
    for (auto v : mesh.vertices()) id[v] = table.index_of(mesh.point(v));
    for (auto f : mesh.faces()) {
      const auto h = mesh.halfedge(f);
      visit_proper({id[mesh.source(h)], id[mesh.target(h)], id[mesh.target(mesh.next(h))]}, o);
    }
  }
}

// Where a triangle meets the plane of another: its corners on the plane and the crossings of its
// edges with the plane. A crossing is made for each face of its edge that asks, and kept only when
// it ends a constraint (then the point table holds it): most crossings only decide where the cuts
// overlap, and keeping them all for the other face would hold an exact point for each.
struct PlaneCut {
  Point ends[2];
  Id ids[2] = {kNoPoint, kNoPoint};  // a corner's id; a crossing gets its id when it ends a constraint
  int8_t edge[2] = {-1, -1};         // the edge k (corner k to k + 1) an end crosses at, or -1 at a corner
  int count = 0;                     // 0: all corners on one side; 1 or 2: the cut, a point or a segment
  bool in_plane = false;             // every corner on the plane: coplanar
};

// A segment or a point where another face meets a triangle: the pieces must have it as edges or
// corners.
struct Constraint {
  Point from, to;
  Id from_id, to_id;  // in the point table
  bool segment;
  // The triangle's edge an end lies on, when its construction says so (-1: not known), so that it
  // is put on that edge without locating it: locating a point on an edge needs its exact value.
  int8_t from_edge = -1, to_edge = -1;
};

// The vertex info of the triangulations: the arrangement's point id, once known.
struct VertexId {
  Id id = kNone;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexId, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Triangulation = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_intersections_tag>;

// Sorted corners as a hashable key (the points' hash reused on the ids' bits).
struct CornerKeyHash {
  size_t operator()(const std::array<Id, 3>& k) const { return hash_of({double(k[0]), double(k[1]), double(k[2])}); }
};
using CoincidentPieces = std::unordered_map<std::array<Id, 3>, Id, CornerKeyHash>;

class Arrangement {
 public:
  Arrangement(const std::vector<ArrangementOperand>& operands, ArrangementReport& report, bool stop_when_nothing_meets);
  ArrangementSolid select(CellSelection keep) const;

 private:
  void weld(const std::vector<ArrangementOperand>& operands);
  void find_contacts();
  void meet_triangles(Id a, Id b);
  PlaneCut cut_by_plane(Id cut_triangle, Id plane_triangle);
  void meet_degenerate(Id degenerate, Id t);
  void cut();
  // Appends the group's pieces to `out` and the plane of each (the group's first member) to `planes`.
  void triangulate_group(const std::vector<Id>& members, CoincidentPieces* coincident, std::vector<Piece>& out,
                         std::vector<Id>& planes);
  void label();

  // Input triangle t, until cut().
  const Corners& triangle(size_t t) const { return pieces_[t].v; }
  uint8_t operand_of(size_t t) const { return pieces_[t].delta[0] == 1 ? 0 : 1; }
  const std::array<const Point*, 3> corners_of(const Corners& c) const {
    return {&table_.point(c[0]), &table_.point(c[1]), &table_.point(c[2])};
  }
  FloatBox box_of(const Corners& c, const Vec3& origin) const {
    return float_box_of(table_.box(c[0]) + table_.box(c[1]) + table_.box(c[2]), origin);
  }
  // A point that is its doubles, for Epick's filtered predicates on input points.
  Epick::Point_3 epick_point(Id i) const {
    const Doubles& d = table_.doubles_of(i);
    return Epick::Point_3(d[0], d[1], d[2]);
  }
  Constraint point_constraint(const Point& p) {
    const Id id = table_.index_of(p);
    return {p, p, id, id, false};
  }
  Constraint segment_constraint(const Point& from, const Point& to) {
    return {from, to, table_.index_of(from), table_.index_of(to), true};
  }

  ArrangementReport& report_;
  PointTable table_;
  size_t input_points_ = 0;
  std::vector<Corners> degenerate_;  // collinear input triangles: they add no area, only corners on edges
  std::vector<uint8_t> degenerate_operand_;
  std::unordered_map<Id, std::vector<Constraint>> constraints_;
  // Pairs of overlapping coplanar triangles: their sets are triangulated together.
  std::vector<std::pair<Id, Id>> coplanar_pairs_;
  // The proper input triangles as pieces, each with its operand's winding change, until cut()
  // replaces the cut ones by their pieces: one array serves both, so the input's triangles are not
  // held twice while they are cut.
  std::vector<Piece> pieces_;
  PiecePlanes planes_;          // for the labelling
  std::vector<Winding> front_;  // winding numbers in front of each piece
};

Arrangement::Arrangement(const std::vector<ArrangementOperand>& operands, ArrangementReport& report,
                         bool stop_when_nothing_meets)
    : report_(report) {
  weld(operands);
  find_contacts();
  if (stop_when_nothing_meets && report_.meeting_pairs == 0) {
    release(pieces_);  // no pieces: selects nothing
    return;
  }
  cut();
  // Only the pieces and their points are needed from here on.
  release(degenerate_, degenerate_operand_, constraints_, coplanar_pairs_);
  label();
}

void Arrangement::weld(const std::vector<ArrangementOperand>& operands) {
  size_t points = 0, faces = 0;
  for (const ArrangementOperand& operand : operands) {
    points += operand.mesh ? operand.mesh->num_vertices() : operand.surface->number_of_vertices();
    faces += operand.mesh ? operand.mesh->num_faces() : operand.surface->number_of_faces();
  }
  table_.reserve(points + points / 8);  // and room for the constructed points
  // With room for an eighth more pieces than triangles: a large input has few cut triangles.
  pieces_.reserve(faces + faces / 8);
  auto collinear = [&](const Corners& c) {
    if (table_.is_double(c[0]) && table_.is_double(c[1]) && table_.is_double(c[2]))
      return CGAL::collinear(epick_point(c[0]), epick_point(c[1]), epick_point(c[2]));
    const auto p = corners_of(c);
    return CGAL::collinear(*p[0], *p[1], *p[2]);
  };
  for_each_welded_triangle(operands, table_, [&](const Corners& c, uint8_t o) {
    if (collinear(c)) {
      degenerate_.push_back(c);
      degenerate_operand_.push_back(o);
    } else {
      pieces_.push_back({c, unit_winding(o)});
    }
  });
  input_points_ = table_.size();
}

void Arrangement::find_contacts() {
  const size_t proper = pieces_.size();
  if (table_.size() == 0) return;
  // Float boxes about one input point: precise to a float's step over the inputs' extent.
  const Doubles first = table_.doubles_of(0);
  const Vec3 origin{first[0], first[1], first[2]};
  // Pairs that meet (decided on doubles) or may (points not doubles, or a degenerate triangle),
  // one list per thread of the box search.
  struct Found {
    std::vector<std::pair<size_t, size_t>> meeting, undecided;
  };
  std::vector<Found> found;
  found.reserve(2);
  // The box search needs no point index: it is freed, so that the search's tree can take its
  // memory, and rebuilt for the first point the contacts construct.
  table_.release_index();
  auto box = [&](size_t t) { return box_of(t < proper ? triangle(t) : degenerate_[t - proper], origin); };
  for_each_overlapping_box_pair(proper + degenerate_.size(), box, [&] {
    Found* out = &found.emplace_back();
    return [&, out](size_t a, size_t b) {
      if (a > b) std::swap(a, b);
      if (a >= proper) return;  // two degenerate triangles: neither has area to cut
      if (b >= proper) return out->undecided.push_back({a, b});
      const Corners& ca = triangle(a);
      const Corners& cb = triangle(b);
      const bool all_doubles = table_.is_double(ca[0]) && table_.is_double(ca[1]) && table_.is_double(ca[2]) &&
                               table_.is_double(cb[0]) && table_.is_double(cb[1]) && table_.is_double(cb[2]);
      if (!all_doubles) return out->undecided.push_back({a, b});
      const Epick::Point_3 pa[3] = {epick_point(ca[0]), epick_point(ca[1]), epick_point(ca[2])};
      const Epick::Point_3 pb[3] = {epick_point(cb[0]), epick_point(cb[1]), epick_point(cb[2])};
      if (triangles_meet<Epick>(ca, cb, {&pa[0], &pa[1], &pa[2]}, {&pb[0], &pb[1], &pb[2]}))
        out->meeting.push_back({a, b});
    };
  });
  std::vector<std::pair<size_t, size_t>> meeting, undecided;
  for (const Found& f : found) {
    meeting.insert(meeting.end(), f.meeting.begin(), f.meeting.end());
    undecided.insert(undecided.end(), f.undecided.begin(), f.undecided.end());
  }
  // Each pair is met once, by either thread: sorted, they are handled in the same order every run.
  for (auto* list : {&meeting, &undecided}) std::sort(list->begin(), list->end());
  for (const auto& [a, b] : undecided) {
    if (b >= proper) {
      meet_degenerate(static_cast<Id>(b - proper), static_cast<Id>(a));
      continue;
    }
    if (triangles_meet<Kernel>(triangle(a), triangle(b), corners_of(triangle(a)), corners_of(triangle(b))))
      meeting.push_back({a, b});
  }
  report_.meeting_pairs = meeting.size();
  for (const auto& [a, b] : meeting) meet_triangles(static_cast<Id>(a), static_cast<Id>(b));
}

PlaneCut Arrangement::cut_by_plane(Id cut_triangle, Id plane_triangle) {
  const Corners& corners = triangle(cut_triangle);
  const auto t = corners_of(corners);
  const Corners& plane_corners = triangle(plane_triangle);
  const auto plane = corners_of(plane_corners);
  PlaneCut cut;
  int side[3];
  for (int k = 0; k < 3; ++k) side[k] = static_cast<int>(CGAL::orientation(*plane[0], *plane[1], *plane[2], *t[k]));
  if (side[0] == 0 && side[1] == 0 && side[2] == 0) {
    cut.in_plane = true;
    return cut;
  }
  if (side[0] == side[1] && side[1] == side[2]) return cut;
  // On doubles (input points) a crossing is made in Mpzf with its exact value known; the plane is
  // set up when first needed.
  std::array<double, 3> td[3], pd[3];
  bool doubles = true, plane_ready = false;
  CGAL::Mpzf normal_of_doubles[3];
  Vector normal;
  auto make_plane = [&] {
    plane_ready = true;
    for (int k = 0; k < 3 && doubles; ++k) {
      doubles = table_.is_double(corners[k]) && table_.is_double(plane_corners[k]);
      td[k] = table_.doubles_of(corners[k]), pd[k] = table_.doubles_of(plane_corners[k]);
    }
    if (!doubles) {
      normal = CGAL::cross_product(*plane[1] - *plane[0], *plane[2] - *plane[0]);
      return;
    }
    CGAL::Mpzf u[3], w[3];
    for (int i = 0; i < 3; ++i) u[i] = CGAL::Mpzf(pd[1][i]) - pd[0][i], w[i] = CGAL::Mpzf(pd[2][i]) - pd[0][i];
    for (int i = 0; i < 3; ++i)
      normal_of_doubles[i] = u[(i + 1) % 3] * w[(i + 2) % 3] - u[(i + 2) % 3] * w[(i + 1) % 3];
  };
  auto value_of_doubles = [&](const std::array<double, 3>& x) {
    CGAL::Mpzf v = 0;
    for (int i = 0; i < 3; ++i) v = v + normal_of_doubles[i] * (CGAL::Mpzf(x[i]) - pd[0][i]);
    return v;
  };
  for (int k = 0; k < 3; ++k) {
    const int l = (k + 1) % 3;
    if (side[k] == 0) {
      cut.ids[cut.count] = corners[k];
      cut.ends[cut.count++] = *t[k];
    }
    if (side[k] * side[l] < 0) {
      if (!plane_ready) make_plane();
      if (doubles) {
        cut.ends[cut.count] = crossing_point(td[k], td[l], value_of_doubles(td[k]), value_of_doubles(td[l]));
      } else {
        const Kernel::FT dk = normal * (*t[k] - *plane[0]), dl = normal * (*t[l] - *plane[0]);
        cut.ends[cut.count] = *t[k] + (*t[l] - *t[k]) * (dk / (dk - dl));
      }
      cut.edge[cut.count++] = static_cast<int8_t>(k);
    }
  }
  return cut;
}

void Arrangement::meet_triangles(Id a, Id b) {
  auto group = [&] { coplanar_pairs_.push_back({a, b}); };
  if (shared_corners(triangle(a), triangle(b)).count == 3) return group();
  const auto pa = corners_of(triangle(a));
  const auto pb = corners_of(triangle(b));
  const PlaneCut cut_a = cut_by_plane(a, b);
  if (!cut_a.in_plane) {
    // Not coplanar: both cuts lie on the line where the planes meet, and the triangles meet where
    // the cuts overlap along it.
    const PlaneCut cut_b = cut_by_plane(b, a);
    if (cut_a.count == 0 || cut_b.count == 0) return;
    const Vector along = CGAL::cross_product(CGAL::cross_product(*pa[1] - *pa[0], *pa[2] - *pa[0]),
                                             CGAL::cross_product(*pb[1] - *pb[0], *pb[2] - *pb[0]));
    auto order = [&](const Point& p, const Point& q) { return CGAL::sign(along * (p - q)); };  // p after q: +1
    struct End {
      const Point* point;
      int8_t edge;
      Id id;
    };
    auto end_of = [](const PlaneCut& c, int k) { return End{&c.ends[k], c.edge[k], c.ids[k]}; };
    auto sorted = [&](const PlaneCut& c) {
      std::pair<End, End> ends{end_of(c, 0), end_of(c, c.count - 1)};
      if (order(*ends.first.point, *ends.second.point) > 0) std::swap(ends.first, ends.second);
      return ends;
    };
    const auto [a_first, a_last] = sorted(cut_a);
    const auto [b_first, b_last] = sorted(cut_b);
    // Each end is the later start and the earlier finish; it lies on the edge it was cut at in
    // its own triangle, and on both triangles' edges when the two coincide.
    const int starts = order(*a_first.point, *b_first.point), finishes = order(*a_last.point, *b_last.point);
    const End& first_end = starts >= 0 ? a_first : b_first;
    const End& last_end = finishes <= 0 ? a_last : b_last;
    const Point &first = *first_end.point, &last = *last_end.point;
    const int length = order(last, first);
    if (length < 0) return;
    auto id_of = [&](const End& end) { return end.id != kNone ? end.id : table_.index_of(*end.point); };
    const Id first_id = id_of(first_end), last_id = length > 0 ? id_of(last_end) : first_id;
    auto edge_in = [](int comparison, int when_a, const End& end) { return comparison * when_a >= 0 ? end.edge : -1; };
    Constraint in_a{first, last, first_id, last_id, length > 0, -1, -1};
    in_a.from_edge = static_cast<int8_t>(edge_in(starts, 1, a_first));
    in_a.to_edge = static_cast<int8_t>(edge_in(finishes, -1, a_last));
    Constraint in_b = in_a;
    in_b.from_edge = static_cast<int8_t>(edge_in(starts, -1, b_first));
    in_b.to_edge = static_cast<int8_t>(edge_in(finishes, 1, b_last));
    constraints_[a].push_back(in_a);
    constraints_[b].push_back(in_b);
    return;
  }
  const Kernel::Triangle_3 ta(*pa[0], *pa[1], *pa[2]), tb(*pb[0], *pb[1], *pb[2]);
  const auto meet = CGAL::intersection(ta, tb);
  if (!meet) return;
  if (const Point* p = boost::get<Point>(&*meet)) {
    const Constraint c = point_constraint(*p);
    constraints_[a].push_back(c);
    constraints_[b].push_back(c);
  } else if (const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&*meet)) {
    const Constraint c = segment_constraint(s->source(), s->target());
    constraints_[a].push_back(c);
    constraints_[b].push_back(c);
  } else {
    group();  // coplanar, overlapping with area
  }
}

void Arrangement::meet_degenerate(Id degenerate, Id t) {
  const auto pd = corners_of(degenerate_[degenerate]);
  const auto pt = corners_of(triangle(t));
  const Kernel::Triangle_3 triangle(*pt[0], *pt[1], *pt[2]);
  // The collinear corners' hull: the two outer ones.
  int middle = 0;
  for (int k = 0; k < 3; ++k)
    if (CGAL::collinear_are_ordered_along_line(*pd[(k + 1) % 3], *pd[k], *pd[(k + 2) % 3])) middle = k;
  const Kernel::Segment_3 hull(*pd[(middle + 1) % 3], *pd[(middle + 2) % 3]);
  std::vector<Constraint>& c = constraints_[t];
  if (const auto meet = CGAL::intersection(hull, triangle)) {
    if (const Point* p = boost::get<Point>(&*meet))
      c.push_back(point_constraint(*p));
    else if (const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&*meet))
      c.push_back(segment_constraint(s->source(), s->target()));
  }
  for (int k = 0; k < 3; ++k)
    if (triangle.has_on(*pd[k])) c.push_back(point_constraint(*pd[k]));
  if (c.empty()) constraints_.erase(t);
}

void Arrangement::cut() {
  // The triangles to cut, in order: those with constraints and those overlapping a coplanar one.
  std::vector<Id> cut;
  cut.reserve(constraints_.size() + 2 * coplanar_pairs_.size());
  for (const auto& entry : constraints_) cut.push_back(entry.first);
  for (const auto& [a, b] : coplanar_pairs_) cut.insert(cut.end(), {a, b});
  std::sort(cut.begin(), cut.end());
  cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
  report_.cut_faces = cut.size();
  // Sets of overlapping coplanar triangles, over their positions in `cut`: a set's smallest
  // position is its representative, so the groups come in the order of their smallest member
  // (the output does not depend on hashing) with their members in increasing order.
  auto position = [&](Id t) { return static_cast<Id>(std::lower_bound(cut.begin(), cut.end(), t) - cut.begin()); };
  DisjointSets coplanar(cut.size());
  for (const auto& [a, b] : coplanar_pairs_) coplanar.unite(position(a), position(b));
  std::vector<std::vector<Id>> groups;
  {
    std::vector<Id> group_of(cut.size(), kNone);
    for (Id k = 0; k < cut.size(); ++k) {
      Id& group = group_of[coplanar.find(k)];
      if (group == kNone) {
        group = static_cast<Id>(groups.size());
        groups.emplace_back();
      }
      groups[group].push_back(cut[k]);
    }
  }
  // Pieces of coplanar groups can coincide (one per overlapping face): merged into one piece with
  // the sum of their winding changes.
  CoincidentPieces coincident;
  std::vector<Piece> cut_pieces;
  std::vector<Id> cut_planes;
  for (const std::vector<Id>& members : groups) {
    if (members.size() > 1) ++report_.coplanar_groups;
    triangulate_group(members, members.size() > 1 ? &coincident : nullptr, cut_pieces, cut_planes);
  }
  report_.constructed_points = table_.size() - input_points_;
  // The points are all made: their index is freed before the pieces are.
  table_.release_index();
  // Coincident copies that cancel (back-to-back faces) bound nothing.
  size_t bounding = 0;
  for (size_t k = 0; k < cut_pieces.size(); ++k) {
    if (cut_pieces[k].delta[0] == 0 && cut_pieces[k].delta[1] == 0) continue;
    cut_pieces[bounding] = cut_pieces[k];
    cut_planes[bounding++] = cut_planes[k];
  }
  cut_pieces.resize(bounding);
  cut_planes.resize(bounding);
  // Every other triangle is a piece as it is, ahead of the cut ones.
  size_t next_cut = 0, kept = 0;
  for (Id t = 0; t < pieces_.size(); ++t) {
    if (next_cut < cut.size() && cut[next_cut] == t) {
      ++next_cut;
      continue;
    }
    pieces_[kept++] = pieces_[t];
  }
  pieces_.resize(kept);
  pieces_.insert(pieces_.end(), cut_pieces.begin(), cut_pieces.end());
  planes_ = {kept, std::move(cut_planes)};
}

void Arrangement::triangulate_group(const std::vector<Id>& members, CoincidentPieces* coincident,
                                    std::vector<Piece>& out, std::vector<Id>& planes) {
  // Projected along the axis the plane's normal is largest on (exactly non-zero there), with the
  // other two axes in cyclic order, so that a triangle's 2D orientation is its normal's sign there.
  const auto p = corners_of(triangle(members.front()));
  const Vector normal = CGAL::cross_product(*p[1] - *p[0], *p[2] - *p[0]);
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(CGAL::to_double(normal[k])) > std::fabs(CGAL::to_double(normal[axis]))) axis = k;
  if (CGAL::sign(normal[axis]) == CGAL::ZERO)
    for (int k = 0; k < 3; ++k)
      if (CGAL::sign(normal[k]) != CGAL::ZERO) axis = k;
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  auto project = [&](const Point& q) { return Point2(q[i], q[j]); };
  const Kernel::FT offset = normal * (*p[0] - CGAL::ORIGIN);
  auto lift = [&](const Point2& q) {
    Kernel::FT xyz[3];
    xyz[i] = q.x(), xyz[j] = q.y();
    xyz[axis] = (offset - normal[i] * q.x() - normal[j] * q.y()) / normal[axis];
    return Point(xyz[0], xyz[1], xyz[2]);
  };

  Triangulation cdt;
  auto insert = [&](const Point& q, Id id) {
    const auto vertex = cdt.insert(project(q));
    if (vertex->info().id == kNone) vertex->info().id = id;
    return vertex;
  };
  // Points already in the triangulation, by id: found again without locating them. One face
  // holds a few, scanned; a coplanar group can hold many, hashed.
  std::vector<std::pair<Id, Triangulation::Vertex_handle>> placed;
  std::unordered_map<Id, Triangulation::Vertex_handle> placed_by_id;
  auto remember = [&](Id id, Triangulation::Vertex_handle vertex) {
    if (members.size() > 1)
      placed_by_id.emplace(id, vertex);
    else
      placed.push_back({id, vertex});
  };
  std::vector<std::array<Point2, 3>> projected;
  for (Id t : members) {
    const Corners& c = triangle(t);
    const auto q = corners_of(c);
    Triangulation::Vertex_handle v[3];
    for (int k = 0; k < 3; ++k) remember(c[k], v[k] = insert(*q[k], c[k]));
    for (int k = 0; k < 3; ++k) cdt.insert_constraint(v[k], v[(k + 1) % 3]);
    projected.push_back({v[0]->point(), v[1]->point(), v[2]->point()});
  }
  auto placed_vertex = [&](Id id) {
    if (members.size() > 1) {
      const auto found = placed_by_id.find(id);
      return found == placed_by_id.end() ? Triangulation::Vertex_handle() : found->second;
    }
    for (const auto& [placed_id, vertex] : placed)
      if (placed_id == id) return vertex;
    return Triangulation::Vertex_handle();
  };
  auto place = [&](const Point& q, Id id) {
    Triangulation::Vertex_handle vertex = placed_vertex(id);
    if (vertex == Triangulation::Vertex_handle()) {
      vertex = insert(q, id);
      remember(id, vertex);
    }
    return vertex;
  };
  if (members.size() == 1) {
    // The points known to lie on the triangle's edges, in order along each edge, are put on the
    // edge directly (each splits the piece of the edge it lies on).
    const Id t = members.front();
    const auto found = constraints_.find(t);
    const Corners& c = triangle(t);
    std::vector<std::pair<Id, const Point*>> on_edge[3];
    if (found != constraints_.end())
      for (const Constraint& k : found->second) {
        if (k.from_edge >= 0) on_edge[k.from_edge].push_back({k.from_id, &k.from});
        if (k.segment && k.to_edge >= 0) on_edge[k.to_edge].push_back({k.to_id, &k.to});
      }
    for (int e = 0; e < 3; ++e) {
      if (on_edge[e].empty()) continue;
      const Triangulation::Vertex_handle end = placed_vertex(c[(e + 1) % 3]);
      // Along the edge's largest coordinate, in its direction.
      const Doubles from = table_.doubles_of(c[e]), to = table_.doubles_of(c[(e + 1) % 3]);
      int along = 0;
      for (int k = 1; k < 3; ++k)
        if (std::fabs(to[k] - from[k]) > std::fabs(to[along] - from[along])) along = k;
      const bool ascending = to[along] > from[along];
      std::sort(on_edge[e].begin(), on_edge[e].end(), [&](const auto& x, const auto& y) {
        const CGAL::Comparison_result r = CGAL::compare(x.second->cartesian(along), y.second->cartesian(along));
        return ascending ? r == CGAL::SMALLER : r == CGAL::LARGER;
      });
      Triangulation::Vertex_handle previous = placed_vertex(c[e]);
      for (const auto& [id, q] : on_edge[e]) {
        if (Triangulation::Vertex_handle v = placed_vertex(id); v != Triangulation::Vertex_handle()) {
          previous = v;
          continue;
        }
        Triangulation::Face_handle face;
        int index;
        if (!cdt.is_edge(previous, end, face, index)) break;  // not as expected: the rest are located
        if (cdt.is_infinite(face)) {
          const Triangulation::Face_handle other = face->neighbor(index);
          index = other->index(face);
          face = other;
        }
        const Triangulation::Vertex_handle v = cdt.insert(project(*q), Triangulation::EDGE, face, index);
        v->info().id = id;
        remember(id, v);
        previous = v;
      }
    }
  }
  for (Id t : members) {
    const auto found = constraints_.find(t);
    if (found == constraints_.end()) continue;
    for (const Constraint& c : found->second) {
      const auto from = place(c.from, c.from_id);
      if (!c.segment) continue;
      const auto to = place(c.to, c.to_id);
      if (from != to) cdt.insert_constraint(from, to);
    }
  }
  // Where constraints cross, the triangulation made the crossing point: lifted to the plane.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().id == kNone) v->info().id = table_.index_of(lift(v->point()));

  std::vector<CGAL::Orientation> facing_of;
  for (const auto& tri : projected) facing_of.push_back(CGAL::orientation(tri[0], tri[1], tri[2]));
  // A piece and the plane it came from go in together: the labelling reads them side by side.
  auto add_piece = [&](const Corners& v, int o) {
    out.push_back({v, unit_winding(o)});
    planes.push_back(members.front());
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const Corners ccw{f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id};
    const Point2 centroid =
        coincident ? CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) : Point2();
    for (size_t m = 0; m < members.size(); ++m) {
      const auto& tri = projected[m];
      const CGAL::Orientation facing = facing_of[m];
      if (coincident) {
        // Every member's edges are constraints, so a face is inside a member or outside it.
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) inside = CGAL::orientation(tri[k], tri[(k + 1) % 3], centroid) == facing;
        if (!inside) continue;
      }
      const Corners v = facing == CGAL::POSITIVE ? ccw : Corners{ccw[0], ccw[2], ccw[1]};
      const int o = operand_of(members[m]);
      if (!coincident) {
        add_piece(v, o);
        continue;
      }
      std::array<Id, 3> key = v;
      std::sort(key.begin(), key.end());
      const auto [it, inserted] = coincident->emplace(key, static_cast<Id>(out.size()));
      if (inserted) {
        add_piece(v, o);
        continue;
      }
      // The same corners: the same orientation if v is a rotation of the piece's corners.
      const Corners& w = out[it->second].v;
      const int at = w[0] == v[0] ? 0 : w[1] == v[0] ? 1 : 2;
      Winding& delta = out[it->second].delta;
      delta[o] = checked_winding(delta[o] + (w[(at + 1) % 3] == v[1] ? 1 : -1));
    }
  }
}

void Arrangement::label() {
  front_ = label_cells(pieces_, planes_, table_, report_.components);
  release(planes_.of_cut);
}

ArrangementSolid Arrangement::select(CellSelection keep) const {
  return selected_surface(pieces_, front_, table_, keep);
}

}  // namespace

ArrangementOperand operand_of(const ExactMesh& mesh) {
  if (const auto& form = mesh.impl().doubles) return &*form;
  return &mesh.impl().surface();
}

bool find_open_edge(const std::vector<ArrangementOperand>& operands, OpenEdge& open) {
  // A halfedge mesh without border edges uses each edge once each way: closed already.
  bool any_border = false;
  for (const ArrangementOperand& operand : operands) {
    if (operand.mesh) {
      any_border = any_border || !operand.mesh->is_closed();
      continue;
    }
    for (auto h : operand.surface->halfedges())
      if (operand.surface->is_border(h)) {
        any_border = true;
        break;
      }
  }
  if (!any_border) return false;
  PointTable table;
  std::vector<Corners> triangles;
  std::vector<uint8_t> operand;
  for_each_welded_triangle(operands, table, [&](const Corners& c, uint8_t o) {
    triangles.push_back(c);
    operand.push_back(o);
  });
  Id from, to;
  auto unit = [&](Id t) { return unit_winding(operand[t]); };
  auto corners_of = [&](size_t t) -> const Corners& { return triangles[t]; };
  if (!find_unbalanced_edge(triangles.size(), table.size(), corners_of, unit, from, to, open.operand, open.excess))
    return false;
  open.from = table.point(from);
  open.to = table.point(to);
  return true;
}

ArrangementSolid select_cells(const std::vector<ArrangementOperand>& operands, CellSelection keep,
                              ArrangementReport* report, bool stop_when_nothing_meets) {
  if (operands.empty() || operands.size() > 2) throw std::invalid_argument("select_cells takes one or two operands");
  ArrangementReport r;
  const Arrangement arrangement(operands, r, stop_when_nothing_meets);
  ArrangementSolid solid = arrangement.select(keep);
  if (report) *report = r;
  return solid;
}

}  // namespace meshpro::exact
