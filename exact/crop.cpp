#include "exact/crop.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "approx/common/errors.h"
#include "exact/exact_mesh_impl.h"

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

class Cropper {
 public:
  Cropper(const SurfaceMesh& mesh, double a, double b, double c, double d) : mesh_(mesh), a_(a), b_(b), c_(c), d_(d) {
    const size_t n = mesh.number_of_vertices() + mesh.number_of_removed_vertices();
    sign_.resize(n);
    out_index_.assign(n, kNone);
    for (auto v : mesh.vertices()) {
      // On doubles, the side is the sign of a double sum whenever it exceeds the sum's rounding
      // error by far; only points near the plane (or constructed ones) are decided exactly.
      std::array<double, 3> x;
      if (known_doubles(mesh.point(v), x)) {
        const double terms[4] = {a * x[0], b * x[1], c * x[2], d};
        const double sum = terms[0] + terms[1] + terms[2] + terms[3];
        const double magnitude = std::fabs(terms[0]) + std::fabs(terms[1]) + std::fabs(terms[2]) + std::fabs(terms[3]);
        if (magnitude > 1e-280 && magnitude < 1e280 && std::fabs(sum) > 1e-14 * magnitude) {
          sign_[v] = sum > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
          continue;
        }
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
void mark_depths(CapTriangulation& cdt) {
  std::queue<CapTriangulation::Edge> crossings;  // constrained edges leading to unmarked faces
  auto flood = [&](CapTriangulation::Face_handle start, int depth) {
    std::queue<CapTriangulation::Face_handle> queue;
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
void add_cap(const SurfaceMesh& mesh, const std::vector<Point>& points, std::vector<std::vector<size_t>>& faces,
             const std::vector<size_t>& out_index_of_vertex, double a, double b, double c, CropReport& report) {
  const double n[3] = {std::fabs(a), std::fabs(b), std::fabs(c)};
  const int dropped = static_cast<int>(std::max_element(n, n + 3) - n);  // project along the dominant axis
  auto project = [dropped](const Point& p) {
    if (dropped == 0) return Kernel::Point_2(p.y(), p.z());
    if (dropped == 1) return Kernel::Point_2(p.z(), p.x());
    return Kernel::Point_2(p.x(), p.y());
  };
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
  Cropper cropper(exact_mesh.impl().mesh, a, b, c, d);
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
  exact_mesh.impl().mesh = std::move(result);
  if (report) *report = r;
}

}  // namespace meshpro::exact
