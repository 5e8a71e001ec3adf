#include "exact/crop.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "approx/common/errors.h"
#include "exact/exact_mesh_impl.h"
#include "exact/self_intersections.h"

namespace meshpro::exact {

namespace {
using FT = Kernel::FT;
using Vector = Kernel::Vector_3;
using VertexIndex = SurfaceMesh::Vertex_index;

// Newell's normal: exact, and the plane's normal for a planar polygon of any shape.
Vector polygon_normal(const std::vector<const Point*>& p) {
  FT x = 0, y = 0, z = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point& u = *p[i];
    const Point& w = *p[(i + 1) % p.size()];
    x += (u.y() - w.y()) * (u.z() + w.z());
    y += (u.z() - w.z()) * (u.x() + w.x());
    z += (u.x() - w.x()) * (u.y() + w.y());
  }
  return Vector(x, y, z);
}

// Planar and strictly convex, so that clipping it against a half-space gives one convex polygon.
bool is_planar_convex(const std::vector<const Point*>& p) {
  if (p.size() == 3) return true;
  const Vector n = polygon_normal(p);
  if (n == CGAL::NULL_VECTOR) return false;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point& u = *p[i];
    const Point& v = *p[(i + 1) % p.size()];
    const Point& w = *p[(i + 2) % p.size()];
    if (CGAL::sign((v - *p[0]) * n) != CGAL::ZERO) return false;
    if (CGAL::sign(CGAL::cross_product(v - u, w - v) * n) != CGAL::POSITIVE) return false;
  }
  return true;
}

struct PairHash {
  size_t operator()(const std::pair<uint32_t, uint32_t>& k) const {
    return (uint64_t(k.first) << 32 | k.second) * 0x9E3779B97F4A7C15ull;
  }
};

// The side of a point given by doubles: the sign of a double sum whenever it exceeds the sum's
// rounding error by far; CGAL::ZERO when that does not decide it, for the exact test.
CGAL::Sign side_from_doubles(double a, double b, double c, double d, double x, double y, double z) {
  const double terms[4] = {a * x, b * y, c * z, d};
  const double sum = terms[0] + terms[1] + terms[2] + terms[3];
  const double magnitude = std::fabs(terms[0]) + std::fabs(terms[1]) + std::fabs(terms[2]) + std::fabs(terms[3]);
  if (magnitude > 1e-280 && magnitude < 1e280 && std::fabs(sum) > 1e-14 * magnitude)
    return sum > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  return CGAL::ZERO;
}

class Cropper {
 public:
  Cropper(const SurfaceMesh& mesh, double a, double b, double c, double d) : mesh_(mesh), a_(a), b_(b), c_(c), d_(d) {
    const size_t n = mesh.number_of_vertices() + mesh.number_of_removed_vertices();
    sign_.resize(n);
    out_index_.assign(n, kNone);
    for (auto v : mesh.vertices()) {
      // Only points near the plane (or constructed ones) are decided exactly.
      std::array<double, 3> x;
      if (known_doubles(mesh.point(v), x)) {
        sign_[v] = side_from_doubles(a, b, c, d, x[0], x[1], x[2]);
        if (sign_[v] != CGAL::ZERO) continue;
      }
      sign_[v] = CGAL::sign(value_of(v));
    }
  }

  void run(CropReport& report) {
    std::vector<VertexIndex> polygon;
    std::vector<const Point*> points;
    for (auto f : mesh_.faces()) {
      polygon.clear();
      points.clear();
      bool any_positive = false, any_negative = false;
      for (auto v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) {
        polygon.push_back(v);
        points.push_back(&mesh_.point(v));
        any_positive |= sign_[v] == CGAL::POSITIVE;
        any_negative |= sign_[v] == CGAL::NEGATIVE;
      }
      if (!any_negative && any_positive) {
        keep(polygon);
      } else if (!any_negative && !any_positive) {
        // In the plane: it bounds the kept part only when it faces the negative side.
        const CGAL::Sign facing = CGAL::sign(polygon_normal(points) * Vector(a_, b_, c_));
        if (facing == CGAL::NEGATIVE)
          keep(polygon), ++report.in_plane_kept;
        else
          ++report.in_plane_dropped;
      } else if (any_positive) {
        ++report.clipped_faces;
        if (is_planar_convex(points)) {
          clip(polygon);
        } else {
          for (size_t i = 1; i + 1 < polygon.size(); ++i) clip({polygon[0], polygon[i], polygon[i + 1]});
        }
      }
    }
  }

  std::vector<Point> points;
  std::vector<std::vector<size_t>> faces;

 private:
  static constexpr size_t kNone = ~size_t(0);

  size_t vertex(VertexIndex v) {
    if (out_index_[v] == kNone) {
      out_index_[v] = points.size();
      points.push_back(mesh_.point(v));
    }
    return out_index_[v];
  }

  // The point where the segment between u (positive) and w (negative) meets the plane, computed
  // once per pair so that the faces on both sides share it.
  size_t crossing(VertexIndex u, VertexIndex w) {
    const std::pair<uint32_t, uint32_t> key(std::min<uint32_t>(u, w), std::max<uint32_t>(u, w));
    const auto [it, inserted] = crossing_index_.emplace(key, points.size());
    if (inserted) {
      const Point& p = mesh_.point(u);
      const Point& q = mesh_.point(w);
      const FT value_u = value_of(u), value_w = value_of(w);
      const FT t = value_u / (value_u - value_w);
      Point x = p + t * (q - p);
      CGAL::exact(x);  // evaluate now: prunes the expression DAG the next operation would inherit
      points.push_back(x);
    }
    return it->second;
  }

  void keep(const std::vector<VertexIndex>& polygon) {
    std::vector<size_t> face;
    for (auto v : polygon) face.push_back(vertex(v));
    faces.push_back(std::move(face));
  }

  // Sutherland-Hodgman against one half-space: exact for a convex polygon.
  void clip(const std::vector<VertexIndex>& polygon) {
    std::vector<size_t> face;
    for (size_t i = 0; i < polygon.size(); ++i) {
      const VertexIndex u = polygon[i], w = polygon[(i + 1) % polygon.size()];
      if (sign_[u] != CGAL::NEGATIVE) face.push_back(vertex(u));
      if (sign_[u] * sign_[w] == CGAL::NEGATIVE)
        face.push_back(sign_[u] == CGAL::POSITIVE ? crossing(u, w) : crossing(w, u));
    }
    if (face.size() >= 3) faces.push_back(std::move(face));
  }

  // Where the point is from the plane, scaled: exactly.
  FT value_of(VertexIndex v) const {
    const Point& p = mesh_.point(v);
    return a_ * p.x() + b_ * p.y() + c_ * p.z() + d_;
  }

  const SurfaceMesh& mesh_;
  const FT a_, b_, c_, d_;
  std::vector<CGAL::Sign> sign_;
  std::vector<size_t> out_index_;
  std::unordered_map<std::pair<uint32_t, uint32_t>, size_t, PairHash> crossing_index_;
};

// --- the cap: a constrained Delaunay triangulation of the cut's loops, projected to 2D ---
using CapVertexBase = CGAL::Triangulation_vertex_base_with_info_2<size_t, Kernel>;
struct CapFaceInfo {
  int depth = -1;  // how many constraints separate the face from the infinite face
};
using CapFaceBase =
    CGAL::Constrained_triangulation_face_base_2<Kernel, CGAL::Triangulation_face_base_with_info_2<CapFaceInfo, Kernel>>;
using CapTds = CGAL::Triangulation_data_structure_2<CapVertexBase, CapFaceBase>;
using CapTriangulation = CGAL::Constrained_Delaunay_triangulation_2<Kernel, CapTds, CGAL::Exact_predicates_tag>;

// Depth of every face: how many constraints separate it from the infinite face. Odd depth is inside
// the cut (the solid's cross-section), even depth outside it or in a hole of it.
template <class Triangulation>
void mark_depths(Triangulation& cdt) {
  std::queue<typename Triangulation::Edge> crossings;  // constrained edges leading to unmarked faces
  auto flood = [&](typename Triangulation::Face_handle start, int depth) {
    std::queue<typename Triangulation::Face_handle> queue;
    start->info().depth = depth;
    queue.push(start);
    while (!queue.empty()) {
      const auto f = queue.front();
      queue.pop();
      for (int i = 0; i < 3; ++i) {
        const auto g = f->neighbor(i);
        if (g->info().depth != -1) continue;
        if (cdt.is_constrained({f, i})) {
          crossings.push({f, i});
        } else {
          g->info().depth = depth;
          queue.push(g);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!crossings.empty()) {
    const auto [f, i] = crossings.front();
    crossings.pop();
    const auto g = f->neighbor(i);
    if (g->info().depth == -1) flood(g, f->info().depth + 1);
  }
}

// Adds the cap triangles to `faces`, facing the negative side of the plane.
// The cut's points in the plane's 2D view: along its dominant axis, which keeps orientation
// questions exact and the loops simple.
struct CapProjection {
  int dropped;
  CapProjection(double a, double b, double c) {
    const double n[3] = {std::fabs(a), std::fabs(b), std::fabs(c)};
    dropped = static_cast<int>(std::max_element(n, n + 3) - n);
  }
  Kernel::Point_2 operator()(const Point& p) const {
    if (dropped == 0) return Kernel::Point_2(p.y(), p.z());
    if (dropped == 1) return Kernel::Point_2(p.z(), p.x());
    return Kernel::Point_2(p.x(), p.y());
  }
};

void add_cap(const SurfaceMesh& mesh, const std::vector<Point>& points, std::vector<std::vector<size_t>>& faces,
             const std::vector<size_t>& out_index_of_vertex, double a, double b, double c, CropReport& report) {
  const CapProjection project(a, b, c);
  CapTriangulation cdt;
  std::map<size_t, CapTriangulation::Vertex_handle> inserted;
  auto insert = [&](size_t index) {
    auto it = inserted.find(index);
    if (it != inserted.end()) return it->second;
    auto handle = cdt.insert(project(points[index]));
    handle->info() = index;  // equal points (copies of a split vertex) keep the first index
    return inserted.emplace(index, handle).first->second;
  };
  std::vector<std::pair<size_t, size_t>> border;
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h))
      border.emplace_back(out_index_of_vertex[mesh.source(h)], out_index_of_vertex[mesh.target(h)]);
  // Every point first, so that constraints are inserted into a two-dimensional triangulation.
  for (const auto& [u, w] : border) insert(u), insert(w);
  for (const auto& [u, w] : border) {
    const auto hu = insert(u), hw = insert(w);
    if (hu != hw) cdt.insert_constraint(hu, hw);
  }
  const size_t border_edges = border.size();
  if (border_edges == 0) return;
  mark_depths(cdt);
  const Vector normal(a, b, c);
  for (auto f : cdt.finite_face_handles()) {
    if (f->info().depth % 2 != 1) continue;
    size_t t[3] = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    const Vector face_normal = CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    if (CGAL::sign(face_normal * normal) == CGAL::POSITIVE) std::swap(t[1], t[2]);
    faces.push_back({t[0], t[1], t[2]});
    ++report.cap_faces;
  }
}

// Merges exactly equal points (the cap refers to the first of equal copies).
void weld_equal_points(std::vector<Point>& points, std::vector<std::vector<size_t>>& faces) {
  PointMap<size_t> first;
  std::vector<size_t> remap(points.size());
  std::vector<Point> unique;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto [it, inserted] = first.emplace(points[i], unique.size());
    if (inserted) unique.push_back(points[i]);
    remap[i] = it->second;
  }
  for (auto& face : faces)
    for (auto& v : face) v = remap[v];
  points.swap(unique);
}

size_t count_border_loops(const SurfaceMesh& mesh) {
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  size_t loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen[h]) continue;
    ++loops;
    for (auto g = h; !seen[g]; g = mesh.next(g)) seen[g] = true;
  }
  return loops;
}
// --- the double form: exact points only where the plane crosses an edge ---

// Crops the double form: sides decided on the doubles (exactly), constructed points only on the
// crossed edges, the kept faces passed through as indices. Returns nullopt where this path does not
// apply, for the surface path, which handles every case: a result that is not one fan per vertex,
// and, with a cap, a point on the plane or loops that touch or cross.
class DoubleFormCropper {
 public:
  DoubleFormCropper(const DoubleForm& form, double a, double b, double c, double d)
      : mesh_(form.mesh),
        a_plane_(a),
        b_plane_(b),
        c_plane_(c),
        d_plane_(d),
        a_(a),
        b_(b),
        c_(c),
        d_(d),
        constructed_(form.exact_points.empty() ? 0 : mesh_.num_vertices(), nullptr),
        sign_(mesh_.num_vertices()),
        out_index_(mesh_.num_vertices(), kInvalid) {
    for (const auto& [v, p] : form.exact_points) constructed_[v] = &p;
    size_t positive_points = 0;
    for (Index v = 0; v < mesh_.num_vertices(); ++v) {
      const Vec3& p = mesh_.position(v);
      CGAL::Sign side = is_constructed(v) ? CGAL::ZERO : side_from_doubles(a, b, c, d, p.x, p.y, p.z);
      if (side == CGAL::ZERO) side = CGAL::sign(value_of(v));
      sign_[v] = static_cast<int8_t>(side);
      positive_points += side == CGAL::POSITIVE;
    }
    // Room for the kept part, as the share of points kept suggests, so that the lists do not
    // double past it.
    const double kept = double(positive_points) / std::max<size_t>(1, mesh_.num_vertices());
    points_.reserve(size_t(kept * mesh_.num_vertices() * 1.02) + 64);
    offsets_.reserve(size_t(kept * mesh_.num_faces() * 1.02) + 64);
    corners_.reserve(size_t(kept * (mesh_.num_halfedges() - border_halfedges()) * 1.02) + 64);
  }

  std::optional<DoubleForm> run(bool cap, CropReport& report) {
    if (cap && std::find(sign_.begin(), sign_.end(), int8_t(CGAL::ZERO)) != sign_.end()) return std::nullopt;
    offsets_.push_back(0);
    std::vector<Index> polygon;
    std::vector<Point> points;
    for (Index f = 0; f < mesh_.num_faces(); ++f) {
      polygon.clear();
      bool any_positive = false, any_negative = false;
      mesh_.for_each_face_halfedge(f, [&](Index h) {
        const Index v = mesh_.to_vertex(h);
        polygon.push_back(v);
        any_positive |= sign_[v] == CGAL::POSITIVE;
        any_negative |= sign_[v] == CGAL::NEGATIVE;
      });
      if (!any_negative && any_positive) {
        keep(polygon);
        continue;
      }
      if (any_negative && !any_positive) continue;
      points.clear();
      for (Index v : polygon) points.push_back(point(v));
      std::vector<const Point*> corners;
      for (const Point& p : points) corners.push_back(&p);
      if (!any_negative) {
        // In the plane: it bounds the kept part only when it faces the negative side.
        if (CGAL::sign(polygon_normal(corners) * Vector(a_, b_, c_)) == CGAL::NEGATIVE)
          keep(polygon), ++report.in_plane_kept;
        else
          ++report.in_plane_dropped;
        continue;
      }
      ++report.clipped_faces;
      if (is_planar_convex(corners)) {
        clip(polygon);
      } else {
        for (size_t i = 1; i + 1 < polygon.size(); ++i) clip({polygon[0], polygon[i], polygon[i + 1]});
      }
    }
    if (cap && !add_cap(report)) return std::nullopt;
    DoubleForm result;
    result.exact_points = std::move(exact_);
    if (corners_.empty()) return result;
    std::optional<Mesh> built = Mesh::build_oriented_manifold(points_, offsets_, corners_, /*closed=*/cap);
    if (!built) return std::nullopt;
    result.mesh = std::move(*built);
    return result;
  }

 private:
  bool is_constructed(Index v) const { return !constructed_.empty() && constructed_[v]; }
  size_t border_halfedges() const {
    size_t n = 0;
    for (Index h = 0; h < mesh_.num_halfedges(); ++h) n += mesh_.is_boundary_halfedge(h);
    return n;
  }
  Point point(Index v) const {
    const Vec3& p = mesh_.position(v);
    return is_constructed(v) ? *constructed_[v] : Point(p.x, p.y, p.z);
  }
  FT value_of(Index v) const {
    const Point p = point(v);
    return a_ * p.x() + b_ * p.y() + c_ * p.z() + d_;
  }

  Index vertex(Index v) {
    if (out_index_[v] == kInvalid) {
      out_index_[v] = static_cast<Index>(points_.size());
      points_.push_back(mesh_.position(v));
      if (is_constructed(v)) exact_.emplace_back(out_index_[v], *constructed_[v]);
    }
    return out_index_[v];
  }

  // Where the segment from u (positive) to w (negative) meets the plane, once per edge.
  Index crossing(Index u, Index w) {
    const std::pair<uint32_t, uint32_t> key(std::min(u, w), std::max(u, w));
    const auto [it, inserted] = crossing_index_.emplace(key, static_cast<Index>(points_.size()));
    if (inserted) {
      Point x;
      if (!is_constructed(u) && !is_constructed(w)) {
        x = crossing_of_doubles(mesh_.position(u), mesh_.position(w));
      } else {
        const Point p = point(u), q = point(w);
        const FT value_u = value_of(u), value_w = value_of(w);
        x = p + (value_u / (value_u - value_w)) * (q - p);
        CGAL::exact(x);  // evaluate now: prunes the expression DAG the next operation would inherit
      }
      points_.push_back({round_coordinate(x.x()), round_coordinate(x.y()), round_coordinate(x.z())});
      exact_.emplace_back(it->second, std::move(x));
    }
    return it->second;
  }

  // The same point from doubles p and q, without the exact kernel's expression DAG.
  Point crossing_of_doubles(const Vec3& p, const Vec3& q) const {
    using CGAL::Mpzf;
    const Mpzf a(a_plane_), b(b_plane_), c(c_plane_), d(d_plane_);
    auto value = [&](const Vec3& x) { return a * Mpzf(x.x) + b * Mpzf(x.y) + c * Mpzf(x.z) + d; };
    return crossing_point({p.x, p.y, p.z}, {q.x, q.y, q.z}, value(p), value(q));
  }

  void close_face() { offsets_.push_back(static_cast<uint32_t>(corners_.size())); }
  void keep(const std::vector<Index>& polygon) {
    for (Index v : polygon) corners_.push_back(vertex(v));
    close_face();
  }
  // Sutherland-Hodgman against one half-space: exact for a convex polygon.
  // The piece's edge from where it leaves the positive side to where it comes back lies in the
  // plane: with no corner on the plane, one per piece, and together they make the cut's loops.
  void clip(const std::vector<Index>& polygon) {
    const size_t begin = corners_.size();
    Index leaves = kInvalid, returns = kInvalid;
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Index u = polygon[i], w = polygon[(i + 1) % polygon.size()];
      if (sign_[u] != CGAL::NEGATIVE) corners_.push_back(vertex(u));
      if (sign_[u] * sign_[w] == CGAL::NEGATIVE) {
        const bool leaving = sign_[u] == CGAL::POSITIVE;
        corners_.push_back(leaving ? crossing(u, w) : crossing(w, u));
        (leaving ? leaves : returns) = corners_.back();
      }
    }
    if (corners_.size() - begin < 3) {
      corners_.resize(begin);
      return;
    }
    close_face();
    cut_edges_.emplace_back(leaves, returns);
  }

  // The cap of the cut: a constrained Delaunay triangulation of its loops that refuses any contact
  // between them, its triangles added to the faces so that the result builds closed. The loops are
  // the pieces' in-plane edges, made of constructed points only (no input point is on the plane).
  bool add_cap(CropReport& report) {
    using Triangulation =
        CGAL::Constrained_Delaunay_triangulation_2<Kernel, CapTds, CGAL::No_constraint_intersection_tag>;
    // The cap runs along each in-plane edge the other way; a point starting two such edges is where
    // loops touch.
    std::unordered_map<Index, Index> cap_next;
    for (const auto& [from, to] : cut_edges_)
      if (from == kInvalid || to == kInvalid || !cap_next.emplace(to, from).second) return false;
    std::unordered_map<Index, bool> visited;
    for (const auto& [start, unused] : cap_next) {
      if (visited[start]) continue;
      ++report.cap_loops;
      for (Index v = start; !visited[v]; v = cap_next.at(v)) {
        visited[v] = true;
        if (!cap_next.count(cap_next.at(v))) return false;  // a loop that does not close
      }
    }
    if (cut_edges_.empty()) return true;
    std::vector<const Point*> exact(points_.size(), nullptr);
    for (const auto& [v, p] : exact_) exact[v] = &p;
    const CapProjection project(a_plane_, b_plane_, c_plane_);
    Triangulation cdt;
    std::unordered_map<Index, Triangulation::Vertex_handle> handle;
    try {
      for (const auto& [v, unused] : cap_next) {
        const size_t before = cdt.number_of_vertices();
        const auto inserted = cdt.insert(project(*exact[v]));
        if (cdt.number_of_vertices() == before) return false;  // two loop points project onto one
        inserted->info() = v;
        handle.emplace(v, inserted);
      }
      for (const auto& [from, to] : cut_edges_) cdt.insert_constraint(handle.at(from), handle.at(to));
    } catch (const Triangulation::Intersection_of_constraints_exception&) {
      return false;
    }
    mark_depths(cdt);
    const Vector normal(a_, b_, c_);
    for (auto f : cdt.finite_face_handles()) {
      if (f->info().depth % 2 != 1) continue;
      std::array<Index, 3> t = {Index(f->vertex(0)->info()), Index(f->vertex(1)->info()), Index(f->vertex(2)->info())};
      const Vector face_normal = CGAL::cross_product(*exact[t[1]] - *exact[t[0]], *exact[t[2]] - *exact[t[0]]);
      if (CGAL::sign(face_normal * normal) == CGAL::POSITIVE) std::swap(t[1], t[2]);
      corners_.insert(corners_.end(), t.begin(), t.end());
      close_face();
      ++report.cap_faces;
    }
    return true;
  }

  const Mesh& mesh_;
  const double a_plane_, b_plane_, c_plane_, d_plane_;
  const FT a_, b_, c_, d_;
  std::vector<const Point*> constructed_;  // by vertex; empty when none is
  std::vector<int8_t> sign_;               // CGAL::Sign, in a byte
  std::vector<Index> out_index_;
  std::unordered_map<std::pair<uint32_t, uint32_t>, Index, PairHash> crossing_index_;
  std::vector<Vec3> points_;
  std::vector<std::pair<Index, Point>> exact_;
  std::vector<uint32_t> offsets_, corners_;
  std::vector<std::pair<Index, Index>> cut_edges_;  // each piece's in-plane edge, in its direction
};

}  // namespace

void crop(ExactMesh& exact_mesh, double a, double b, double c, double d, bool cap, CropReport* report) {
  const char* op = cap ? "-cropcap" : "-crop";
  if (a == 0 && b == 0 && c == 0)
    throw std::invalid_argument(std::string(op) + ": the plane's normal (a, b, c) must not be zero");
  if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d))
    throw std::invalid_argument(std::string(op) + ": a, b, c, d must be finite");
  if (cap && !exact_mesh.is_closed())
    throw PreconditionError(std::string(op) +
                            ": the mesh must be closed for its cut to be capped (it has boundary edges; "
                            "-fixcracks or -fixholes can close it, or use -crop)");
  CropReport r;
  ExactMesh::Impl& impl = exact_mesh.impl();
  if (impl.doubles) {
    if (std::optional<DoubleForm> cropped = DoubleFormCropper(*impl.doubles, a, b, c, d).run(cap, r)) {
      impl.set_doubles(std::move(*cropped));
      if (report) *report = r;
      return;
    }
    r = CropReport();
  }
  // The surface path rounds its result checked for crossings only on a mesh known to have none
  // (the double form's input tested here, as the fast path needs no such knowledge), and caps only
  // such a mesh, whose cut's loops cannot cross.
  size_t crossings = 0;
  if (!exact_mesh.free_of_self_intersections && (impl.doubles || cap))
    exact_mesh.free_of_self_intersections = impl.doubles && impl.doubles->exact_points.empty()
                                                ? (crossings = count_self_intersections(impl.doubles->mesh)) == 0
                                                : !self_intersects(impl.surface());
  if (cap && !exact_mesh.free_of_self_intersections)
    throw PreconditionError(std::string(op) + ": the mesh intersects itself" +
                            (crossings ? " (" + std::to_string(crossings) + " crossing face pairs)" : std::string()) +
                            ", so the cut's loops can cross and no cap closes them; remove the crossings with "
                            "-fixintersections first, or use -crop");
  Cropper cropper(impl.surface(), a, b, c, d);
  cropper.run(r);
  SurfaceMesh result;
  if (!build_manifold_mesh(cropper.points, cropper.faces, result))
    build_from_soup(cropper.points, cropper.faces, result);
  if (cap) {
    // The cut's loops are the border of the cropped mesh; they lie in the plane because the
    // input was closed.
    r.cap_loops = count_border_loops(result);
    std::vector<size_t> index_of_vertex(result.number_of_vertices());
    std::vector<Point> points;
    std::vector<std::vector<size_t>> faces;
    for (auto v : result.vertices()) index_of_vertex[v] = points.size(), points.push_back(result.point(v));
    for (auto f : result.faces()) {
      faces.emplace_back();
      for (auto v : CGAL::vertices_around_face(result.halfedge(f), result)) faces.back().push_back(index_of_vertex[v]);
    }
    try {
      add_cap(result, points, faces, index_of_vertex, a, b, c, r);
    } catch (const CapTriangulation::Intersection_of_constraints_exception&) {
      throw PreconditionError(std::string(op) +
                              ": the cut's boundary loops cross one another (the input intersects itself "
                              "in the plane; try -fixintersections first)");
    }
    weld_equal_points(points, faces);
    if (!build_manifold_mesh(points, faces, result)) build_from_soup(points, faces, result);
    // The promise: a closed solid. Loops that are not simple in the plane (the input touching
    // itself there) can leave the cap short of its rim.
    size_t open_edges = 0;
    for (auto h : result.halfedges()) open_edges += result.is_border(h);
    if (open_edges > 0)
      throw PreconditionError(std::string(op) + ": the capped result would have " + std::to_string(open_edges) +
                              " boundary edges (the cut's loops touch one another in the plane); try "
                              "-fixintersections first, or use -crop");
  }
  impl.set_surface(std::move(result));
  if (report) *report = r;
}

}  // namespace meshpro::exact
