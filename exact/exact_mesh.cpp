#include "exact/exact_mesh.h"

#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"
#include "approx/remeshing/edge_split_collapse.h"
#include "exact/exact_mesh_impl.h"
#include "exact/self_intersections.h"
#include "exact/triangle_contact.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

ExactMesh::ExactMesh() : impl_(std::make_unique<Impl>()) {}
ExactMesh::ExactMesh(const ExactMesh& other)
    : free_of_self_intersections(other.free_of_self_intersections), impl_(std::make_unique<Impl>(*other.impl_)) {}
ExactMesh::ExactMesh(ExactMesh&& other) noexcept = default;
ExactMesh& ExactMesh::operator=(const ExactMesh& other) {
  if (this != &other) {
    *impl_ = *other.impl_;
    free_of_self_intersections = other.free_of_self_intersections;
  }
  return *this;
}
ExactMesh& ExactMesh::operator=(ExactMesh&& other) noexcept = default;
ExactMesh::~ExactMesh() = default;

namespace {
// Both meshes are halfedge meshes with halfedges in opposite pairs (h, h ^ 1) and explicit
// border halfedges, so the connectivity is copied as it is, without rebuilding it face by face.
// The vertices listed in `exact_points` get those points instead of their doubles.
void copy_connectivity(const Mesh& mesh, const std::vector<std::pair<Index, Point>>& exact_points, SurfaceMesh& out) {
  using HalfedgeIndex = SurfaceMesh::Halfedge_index;
  out.reserve(mesh.num_vertices(), mesh.num_edges(), mesh.num_faces());
  std::vector<SurfaceMesh::Vertex_index> vertex(mesh.num_vertices());
  for_each_vertex_point(mesh.num_vertices(), exact_points, [&](Index v, const Point* exact) {
    if (mesh.is_isolated(v)) return;  // nothing exact operations could use
    const Vec3& p = mesh.position(v);
    vertex[v] = out.add_vertex(exact ? *exact : Point(p.x, p.y, p.z));
  });
  for (size_t e = 0; e < mesh.num_edges(); ++e) out.add_edge();
  for (size_t f = 0; f < mesh.num_faces(); ++f) out.add_face();
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    const HalfedgeIndex sh(h);
    out.set_target(sh, vertex[mesh.to_vertex(h)]);
    out.set_next(sh, HalfedgeIndex(mesh.next(h)));
    out.set_face(sh, mesh.face(h) == kInvalid ? SurfaceMesh::null_face() : SurfaceMesh::Face_index(mesh.face(h)));
  }
  for (Index f = 0; f < mesh.num_faces(); ++f)
    out.set_halfedge(SurfaceMesh::Face_index(f), HalfedgeIndex(mesh.face_halfedge(f)));
  // CGAL's vertex halfedge is an incoming one, a border one on the border.
  for (Index v = 0; v < mesh.num_vertices(); ++v)
    if (!mesh.is_isolated(v)) out.set_halfedge(vertex[v], HalfedgeIndex(Mesh::opposite(mesh.vertex_halfedge(v))));
  for (Index h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.is_boundary_halfedge(h)) out.set_halfedge(vertex[mesh.to_vertex(h)], HalfedgeIndex(h));
}
}  // namespace

void ExactMesh::Impl::make_surface() const {
  if (surface_made_) return;
  copy_connectivity(doubles->mesh, doubles->exact_points, surface_);
  surface_made_ = true;
}

namespace {
// Whether the mesh can be an exact mesh's double form as it is: as its surface would be (isolated
// vertices dropped, polygons fanned when asked), which it can then be made from.
bool fits_double_form(const Mesh& mesh, bool triangulate) {
  size_t face_halfedges = 0;
  for (Index h = 0; h < mesh.num_halfedges(); ++h) face_halfedges += !mesh.is_boundary_halfedge(h);
  if (triangulate && face_halfedges != 3 * mesh.num_faces()) return false;
  for (Index v = 0; v < mesh.num_vertices(); ++v)
    if (mesh.is_isolated(v)) return false;
  return !mesh.has_garbage();
}
}  // namespace

ExactMesh::ExactMesh(Mesh&& mesh) : impl_(std::make_unique<Impl>()) {
  if (!fits_double_form(mesh, false)) {
    *this = ExactMesh(static_cast<const Mesh&>(mesh));
    return;
  }
  impl_->set_doubles(DoubleForm{std::move(mesh), {}});
}

ExactMesh::ExactMesh(const Mesh& mesh, bool triangulate) : impl_(std::make_unique<Impl>()) {
  if (fits_double_form(mesh, triangulate)) {
    impl_->set_doubles(DoubleForm{mesh, {}});
    return;
  }
  size_t face_halfedges = 0;
  for (Index h = 0; h < mesh.num_halfedges(); ++h) face_halfedges += !mesh.is_boundary_halfedge(h);
  if (!triangulate || face_halfedges == 3 * mesh.num_faces()) {
    SurfaceMesh out;
    copy_connectivity(mesh, {}, out);
    impl_->set_surface(std::move(out));
    return;
  }
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> vertex(mesh.num_vertices());
  out.reserve(mesh.num_vertices(), mesh.num_edges() + mesh.num_faces(), mesh.num_faces());
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;  // nothing exact operations could use
    const Vec3& p = mesh.position(v);
    vertex[v] = out.add_vertex(Point(p.x, p.y, p.z));
  }
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) { out.add_face(vertex[a], vertex[b], vertex[c]); });
  impl_->set_surface(std::move(out));
}

ExactMesh exact_faces_as_given(const PolygonSoup& soup) {
  ExactMesh result;
  SurfaceMesh& out = result.impl().surface();
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    const uint32_t begin = soup.face_offsets[f], end = soup.face_offsets[f + 1];
    if (end - begin < 3) continue;
    std::vector<SurfaceMesh::Vertex_index> corners;
    for (uint32_t k = begin; k < end; ++k) {
      const Vec3& p = soup.points[soup.face_vertices[k]];
      corners.push_back(out.add_vertex(Point(p.x, p.y, p.z)));
    }
    for (size_t k = 1; k + 1 < corners.size(); ++k) out.add_face(corners[0], corners[k], corners[k + 1]);
  }
  return result;
}

size_t ExactMesh::num_vertices() const {
  return impl_->doubles ? impl_->doubles->mesh.num_vertices() : impl_->surface().number_of_vertices();
}
size_t ExactMesh::num_edges() const {
  return impl_->doubles ? impl_->doubles->mesh.num_edges() : impl_->surface().number_of_edges();
}
size_t ExactMesh::num_faces() const {
  return impl_->doubles ? impl_->doubles->mesh.num_faces() : impl_->surface().number_of_faces();
}

bool ExactMesh::is_closed() const {
  if (impl_->doubles) return impl_->doubles->mesh.is_closed();
  const SurfaceMesh& mesh = impl_->surface();
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h)) return false;
  return true;
}

bool ExactMesh::is_triangle_mesh() const {
  if (const auto& form = impl_->doubles) {
    for (Index f = 0; f < form->mesh.num_faces(); ++f)
      if (form->mesh.face_degree(f) != 3) return false;
    return true;
  }
  const SurfaceMesh& mesh = impl_->surface();
  for (auto f : mesh.faces())
    if (mesh.degree(f) != 3) return false;
  return true;
}

ExactScalar::ExactScalar() : impl_(std::make_shared<const Impl>(Impl{Rational(0)})) {}
ExactScalar::ExactScalar(double value) : impl_(std::make_shared<const Impl>(Impl{Rational(value)})) {}
ExactScalar ExactScalar::operator+(const ExactScalar& o) const {
  return ExactScalar(std::make_shared<const Impl>(Impl{Rational(impl_->value + o.impl_->value)}));
}
ExactScalar ExactScalar::operator-(const ExactScalar& o) const {
  return ExactScalar(std::make_shared<const Impl>(Impl{Rational(impl_->value - o.impl_->value)}));
}
bool ExactScalar::operator==(const ExactScalar& o) const { return impl_->value == o.impl_->value; }
double ExactScalar::to_double() const { return CGAL::to_double(impl_->value); }
int ExactScalar::sign() const { return static_cast<int>(CGAL::sign(impl_->value)); }

void fan_triangulate(SurfaceMesh& mesh) {
  bool any_polygon = false;
  for (auto f : mesh.faces()) any_polygon |= mesh.degree(f) > 3;
  if (!any_polygon) return;
  // Rebuilt rather than edited in place: removing a face would also remove vertices and edges
  // that only it used.
  SurfaceMesh fanned;
  std::vector<SurfaceMesh::Vertex_index> vertex(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (auto v : mesh.vertices()) vertex[v] = fanned.add_vertex(mesh.point(v));
  std::vector<SurfaceMesh::Vertex_index> corners;
  for (auto f : mesh.faces()) {
    corners.clear();
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(vertex[v]);
    for (size_t i = 1; i + 1 < corners.size(); ++i) fanned.add_face(corners[0], corners[i], corners[i + 1]);
  }
  mesh = std::move(fanned);
}

Point crossing_point(const std::array<double, 3>& p, const std::array<double, 3>& q, const CGAL::Mpzf& value_p,
                     const CGAL::Mpzf& value_q) {
  using CGAL::Mpzf;
  Rational denominator;
  (value_p - value_q).export_to_mpq_t(denominator.get_mpq_t());
  Kernel::FT coordinate[3];
  for (int i = 0; i < 3; ++i) {
    Rational numerator;
    (value_p * Mpzf(q[i]) - value_q * Mpzf(p[i])).export_to_mpq_t(numerator.get_mpq_t());
    coordinate[i] = Kernel::FT(Rational(numerator / denominator));
  }
  return Point(coordinate[0], coordinate[1], coordinate[2]);
}

double round_coordinate(const Kernel::FT& x) {
  const auto interval = x.approx();
  if (interval.inf() == interval.sup()) return interval.inf();
  const Rational& e = CGAL::exact(x);
  const double d = CGAL::to_double(e);
  // to_double may truncate; take whichever neighbour is nearest to the exact value.
  double best = d;
  Rational best_error = CGAL::abs(e - Rational(d));
  for (const double candidate : {std::nextafter(d, -std::numeric_limits<double>::infinity()),
                                 std::nextafter(d, std::numeric_limits<double>::infinity())}) {
    if (!std::isfinite(candidate)) continue;
    const Rational error = CGAL::abs(e - Rational(candidate));
    if (error < best_error) best = candidate, best_error = error;
  }
  return best;
}

namespace {
// The same connectivity with rounded coordinates: rounding never welds or splits anything, so
// vertex copies made for a non-manifold result stay apart, and what rounding breaks geometrically
// is left for the checks to see. `mesh` has no garbage. `moved`, when given, gets a flag per vertex
// of the result: whether rounding may have moved it (its exact point is not known to be a double);
// it is left empty when the connectivity had to be rebuilt and vertices renumbered.
Mesh rounded_mesh(const SurfaceMesh& mesh, std::vector<char>* moved = nullptr) {
  // What CGAL's repairs may leave that meshpro's mesh cannot hold (a vertex with two fans, an edge
  // with no face) goes through the repairing soup builder instead.
  bool representable = true;
  for (auto e : mesh.edges())
    representable &= !(mesh.is_border(mesh.halfedge(e, 0)) && mesh.is_border(mesh.halfedge(e, 1)));
  // A vertex with several fans has more incoming halfedges than its one recorded fan holds.
  std::vector<uint32_t> incoming(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (auto h : mesh.halfedges()) ++incoming[mesh.target(h)];
  for (auto v : mesh.vertices()) {
    if (!representable) break;
    if (mesh.halfedge(v) == SurfaceMesh::null_halfedge()) continue;
    uint32_t fan = 0;
    for (auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) (void)h, ++fan;
    representable = fan == incoming[v];
  }
  if (!representable) {
    PolygonSoup soup;
    std::vector<uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
    for (auto v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      index[v] = static_cast<uint32_t>(soup.points.size());
      soup.points.push_back({round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())});
    }
    for (auto f : mesh.faces()) {
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) soup.face_vertices.push_back(index[v]);
      soup.close_face();
    }
    return Mesh::from_soup(soup);
  }
  std::vector<Vec3> positions;
  positions.reserve(mesh.number_of_vertices());
  if (moved) moved->assign(mesh.number_of_vertices(), 0);
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    positions.push_back({round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())});
    std::array<double, 3> unused;
    if (moved) (*moved)[v] = !known_doubles(p, unused);  // anything not known to be a double may have been rounded
  }
  const size_t nh = mesh.number_of_halfedges();
  std::vector<Index> to_vertex(nh), next(nh), face(nh);
  for (auto h : mesh.halfedges()) {
    to_vertex[h] = static_cast<Index>(mesh.target(h));
    next[h] = static_cast<Index>(mesh.next(h));
    face[h] = mesh.is_border(h) ? kInvalid : static_cast<Index>(mesh.face(h));
  }
  return Mesh::from_halfedges(std::move(positions), std::move(to_vertex), std::move(next), std::move(face),
                              mesh.number_of_faces());
}

size_t count_exact_degenerate_triangles(const SurfaceMesh& mesh) {
  size_t count = 0;
  for (auto f : mesh.faces()) {
    const auto h0 = mesh.halfedge(f);
    const Point& a = mesh.point(mesh.target(h0));
    for (auto h = mesh.next(h0); mesh.next(h) != h0; h = mesh.next(h))
      if (CGAL::collinear(a, mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))))) ++count;
  }
  return count;
}

// Zero-area fan triangles of the double mesh, decided exactly (the doubles are exact rationals).
size_t count_degenerate_triangles(const Mesh& mesh) {
  size_t count = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const Vec3 &p = mesh.position(a), &q = mesh.position(b), &r = mesh.position(c);
      if (CGAL::collinear(Point(p.x, p.y, p.z), Point(q.x, q.y, q.z), Point(r.x, r.y, r.z))) ++count;
    });
  return count;
}
// The doubles just below and just above an exact coordinate (equal when it is a double).
std::array<double, 2> bracketing_doubles(const Kernel::FT& x) {
  const double nearest = round_coordinate(x);
  const Rational& e = CGAL::exact(x);
  const Rational n(nearest);
  if (e == n) return {nearest, nearest};
  if (e < n) return {std::nextafter(nearest, -std::numeric_limits<double>::infinity()), nearest};
  return {nearest, std::nextafter(nearest, std::numeric_limits<double>::infinity())};
}

// Re-rounds the vertices of crossing or zero-area faces: each coordinate may go to either double
// bracketing its exact value, and of the 8 choices per vertex the one leaving the fewest defects
// nearby wins. The connectivity is unchanged and every point stays within one ulp of the exact one.
// `mesh` is the nearest rounding of `source`, vertex for vertex.
size_t choose_roundings(const SurfaceMesh& source, Mesh& mesh,
                        const std::vector<std::pair<Index, Index>>& crossing_pairs,
                        const std::vector<Index>& degenerate_faces) {
  std::vector<Index> bad_faces = degenerate_faces;
  for (const auto& [f, g] : crossing_pairs) bad_faces.push_back(f), bad_faces.push_back(g);
  std::vector<Index> vertices;
  for (Index f : bad_faces) mesh.for_each_face_halfedge(f, [&](Index h) { vertices.push_back(mesh.to_vertex(h)); });
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  if (vertices.empty() || vertices.size() > 10000) return 0;
  std::vector<BoundingBox> face_box(mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_face_halfedge(f, [&](Index h) { face_box[f].add(mesh.position(mesh.to_vertex(h))); });
  auto grown = [](BoundingBox box, double ulps) {
    const double grow = ulps * std::numeric_limits<double>::epsilon() *
                        std::max({std::fabs(box.min.x), std::fabs(box.min.y), std::fabs(box.min.z),
                                  std::fabs(box.max.x), std::fabs(box.max.y), std::fabs(box.max.z), 1e-300});
    box.min = box.min - Vec3{grow, grow, grow};
    box.max = box.max + Vec3{grow, grow, grow};
    return box;
  };
  // The box of v's faces, grown by the few ulps a re-rounding moves it.
  auto ring_of = [&](Index v) {
    BoundingBox ring;
    mesh.for_each_outgoing(v, [&](Index h) {
      if (!mesh.is_boundary_halfedge(h))
        mesh.for_each_face_halfedge(mesh.face(h), [&](Index g) { ring.add(mesh.position(mesh.to_vertex(g))); });
    });
    return grown(ring, 4);
  };
  // The faces each candidate's ring can meet during the search, found once with CGAL's box
  // intersection instead of scanning every face per trial: every vertex stays within one ulp of
  // where it starts, so boxes grown by a few more ulps now hold all of them.
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, size_t>;
  auto as_box = [](const BoundingBox& b, size_t info) {
    return Box(CGAL::Bbox_3(b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z), info);
  };
  std::vector<Box> ring_boxes, face_boxes;
  for (size_t i = 0; i < vertices.size(); ++i) ring_boxes.push_back(as_box(grown(ring_of(vertices[i]), 8), i));
  for (Index f = 0; f < mesh.num_faces(); ++f) face_boxes.push_back(as_box(grown(face_box[f], 4), f));
  std::vector<std::vector<Index>> nearby_faces(vertices.size());
  CGAL::box_intersection_d(
      ring_boxes.begin(), ring_boxes.end(), face_boxes.begin(), face_boxes.end(),
      [&](const Box& ring, const Box& face) { nearby_faces[ring.info()].push_back(static_cast<Index>(face.info())); });
  for (auto& faces : nearby_faces) std::sort(faces.begin(), faces.end());  // the order a full scan visits them
  // Defects among the faces near the candidate: those whose boxes meet its ring.
  auto local_defects = [&](size_t candidate) {
    const BoundingBox ring = ring_of(vertices[candidate]);
    PolygonSoup soup;
    std::unordered_map<Index, uint32_t> index;
    for (Index f : nearby_faces[candidate]) {
      if (!face_box[f].intersects(ring)) continue;
      mesh.for_each_face_halfedge(f, [&](Index h) {
        const Index w = mesh.to_vertex(h);
        const auto [it, inserted] = index.emplace(w, static_cast<uint32_t>(soup.points.size()));
        if (inserted) soup.points.push_back(mesh.position(w));
        soup.face_vertices.push_back(it->second);
      });
      soup.close_face();
    }
    const Mesh local = Mesh::from_soup(soup);
    return count_self_intersections(local) + count_degenerate_triangles(local);
  };
  auto move = [&](Index v, const Vec3& p) {
    mesh.set_position(v, p);
    mesh.for_each_outgoing(v, [&](Index h) {
      if (mesh.is_boundary_halfedge(h)) return;
      const Index f = mesh.face(h);
      face_box[f] = BoundingBox();
      mesh.for_each_face_halfedge(f, [&](Index g) { face_box[f].add(mesh.position(mesh.to_vertex(g))); });
    });
  };
  size_t moved = 0;
  for (int round = 0; round < 3; ++round) {
    bool improved = false;
    for (size_t candidate = 0; candidate < vertices.size(); ++candidate) {
      const Index v = vertices[candidate];
      const Point& p = source.point(SurfaceMesh::Vertex_index(v));
      const auto xs = bracketing_doubles(p.x()), ys = bracketing_doubles(p.y()), zs = bracketing_doubles(p.z());
      const Vec3 original = mesh.position(v);
      size_t best_total = local_defects(candidate);
      if (best_total == 0) continue;
      Vec3 best = original;
      for (double x : xs)
        for (double y : ys)
          for (double z : zs) {
            const Vec3 trial{x, y, z};
            if (trial == original) continue;
            move(v, trial);
            const size_t total = local_defects(candidate);
            if (total < best_total) best_total = total, best = trial;
          }
      move(v, best);
      if (!(best == original)) ++moved, improved = true;
    }
    if (!improved) break;
  }
  return moved;
}

// The crossing face pairs of `mesh`, the rounding of a triangle mesh free of crossings: two faces
// whose corners rounding left where they were are the exact faces, which do not cross, so only
// pairs with a face that has a `moved` corner are searched.
std::vector<std::pair<Index, Index>> crossings_made_by_rounding(const Mesh& mesh, const std::vector<char>& moved) {
  std::vector<char> suspect(mesh.num_faces(), 0);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    // A polygon's fan may differ from the exact mesh's: search it in full.
    if (mesh.face_degree(f) != 3) return self_intersecting_face_pairs(mesh);
    mesh.for_each_face_halfedge(f, [&](Index h) { suspect[f] |= moved[mesh.to_vertex(h)]; });
  }
  return self_intersecting_face_pairs(mesh, suspect);
}

std::vector<Index> degenerate_faces_of(const Mesh& mesh) {
  std::vector<Index> faces;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    bool degenerate = false;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const Vec3 &p = mesh.position(a), &q = mesh.position(b), &r = mesh.position(c);
      degenerate |= CGAL::collinear(Point(p.x, p.y, p.z), Point(q.x, q.y, q.z), Point(r.x, r.y, r.z));
    });
    if (degenerate) faces.push_back(f);
  }
  return faces;
}
}  // namespace

size_t remove_degenerate_triangles(SurfaceMesh& mesh) {
  if (count_exact_degenerate_triangles(mesh) == 0) return 0;
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  return count_exact_degenerate_triangles(mesh);
}

std::string RoundingReport::summary() const {
  std::ostringstream s;
  const char* separator = "";
  if (rerounded_vertices) s << separator << rerounded_vertices << " vertices rounded the other way", separator = ", ";
  if (collapsed_faces) s << separator << collapsed_faces << " zero-area faces removed", separator = ", ";
  if (repaired_crossings) s << separator << repaired_crossings << " crossing face pairs re-refined", separator = ", ";
  if (collapsed_edges)
    s << separator << collapsed_edges << " edges far below the model's size collapsed", separator = ", ";
  if (passes > 1) s << separator << passes << " rounding passes";
  return s.str();
}

namespace {
// Whether the double form's rounding broke nothing: its positions are already the nearest
// doubles, and only faces around constructed points can differ from their exact selves; none may
// have become zero-area or meet a face it did not meet exactly. Otherwise the general rounding
// repairs it (`made_crossings` then says whether crossings were why).
bool rounding_kept(const DoubleForm& form, bool& made_crossings) {
  made_crossings = false;
  const Mesh& mesh = form.mesh;
  if (form.exact_points.empty()) return true;
  std::vector<const Point*> constructed(mesh.num_vertices(), nullptr);
  std::vector<char> suspect(mesh.num_faces(), 0);
  for (const auto& [v, p] : form.exact_points) {
    constructed[v] = &p;
    mesh.for_each_outgoing(v, [&](Index h) {
      if (!mesh.is_boundary_halfedge(h)) suspect[mesh.face(h)] = 1;
    });
  }
  auto exact_point = [&](Index v) {
    const Vec3& p = mesh.position(v);
    return constructed[v] ? *constructed[v] : Point(p.x, p.y, p.z);
  };
  auto rounded_point = [&](Index v) {
    const Vec3& p = mesh.position(v);
    return Point(p.x, p.y, p.z);
  };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    if (!suspect[f]) continue;
    bool flattened = false;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      flattened = flattened || (CGAL::collinear(rounded_point(a), rounded_point(b), rounded_point(c)) &&
                                !CGAL::collinear(exact_point(a), exact_point(b), exact_point(c)));
    });
    if (flattened) return false;
  }
  // Pairs that meet after rounding are fine only if their exact faces meet too (the input's own
  // crossings, which rounding did not make).
  auto meet_exactly = [&](Index f, Index g) {
    bool meet = false;
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      const std::array<Point, 3> pf = {exact_point(a), exact_point(b), exact_point(c)};
      if (meet || CGAL::collinear(pf[0], pf[1], pf[2])) return;
      mesh.for_each_fan_triangle(g, [&](Index d, Index e, Index k) {
        const std::array<Point, 3> pg = {exact_point(d), exact_point(e), exact_point(k)};
        if (meet || CGAL::collinear(pg[0], pg[1], pg[2])) return;
        meet = triangles_meet<Kernel, Index>({a, b, c}, {d, e, k}, {&pf[0], &pf[1], &pf[2]}, {&pg[0], &pg[1], &pg[2]});
      });
    });
    return meet;
  };
  for (const auto& [f, g] : self_intersecting_face_pairs(mesh, suspect)) {
    if (!meet_exactly(f, g)) {
      made_crossings = true;
      return false;
    }
  }
  return true;
}
}  // namespace

Mesh round_to_mesh(const ExactMesh& exact_mesh, const std::string& op, RoundingReport* report) {
  RoundingReport r;
  bool must_not_cross = exact_mesh.free_of_self_intersections;
  if (const auto& form = exact_mesh.impl().doubles) {
    bool made_crossings = false;
    if (rounding_kept(*form, made_crossings)) {
      r.passes = 1;
      if (report) *report = r;
      return form->mesh;
    }
    // The general rounding below repairs what broke; for crossings it needs to know that the exact
    // mesh has none of its own.
    if (made_crossings && !must_not_cross) must_not_cross = !self_intersects(exact_mesh.impl().surface());
  }
  const size_t exact_degenerate = count_exact_degenerate_triangles(exact_mesh.impl().surface());
  SurfaceMesh compact;
  const SurfaceMesh* source = &exact_mesh.impl().surface();
  if (source->has_garbage()) compact = *source, compact.collect_garbage(), source = &compact;

  // What rounding broke: faces that became zero-area, and (when the exact mesh had none) crossings.
  struct Defects {
    size_t degenerate = 0, crossings = 0;
    size_t total() const { return degenerate + crossings; }
  };
  auto defects_of = [&](const Mesh& m) {
    ++r.passes;
    Defects d;
    const size_t degenerate = count_degenerate_triangles(m);
    d.degenerate = degenerate > exact_degenerate ? degenerate - exact_degenerate : 0;
    d.crossings = must_not_cross ? count_self_intersections(m) : 0;
    return d;
  };
  // Nearest rounding, then the other bracketing double for the vertices of broken faces; `found`
  // gets the defects left. The clean case tests the rounded mesh once.
  auto round_well = [&](const SurfaceMesh& exact, RoundingReport& counted, Defects& found) {
    std::vector<char> moved;
    Mesh m = rounded_mesh(exact, &moved);
    ++r.passes;
    const std::vector<Index> degenerate = degenerate_faces_of(m);
    std::vector<std::pair<Index, Index>> pairs;
    if (must_not_cross) pairs = moved.empty() ? self_intersecting_face_pairs(m) : crossings_made_by_rounding(m, moved);
    found.degenerate = degenerate.size() > exact_degenerate ? degenerate.size() - exact_degenerate : 0;
    found.crossings = pairs.size();
    if (found.total() == 0) return m;
    counted.rerounded_vertices += choose_roundings(exact, m, pairs, degenerate);
    found = defects_of(m);
    return m;
  };
  Defects defects;
  Mesh mesh = round_well(*source, r, defects);

  // Repairs, mildest first; each is kept only if it leaves fewer defects.
  auto attempt = [&](auto&& repair) {
    if (defects.total() == 0) return;
    Mesh candidate = mesh;
    RoundingReport counted = r;
    try {
      repair(candidate, counted);
    } catch (const std::exception&) {
      return;  // CGAL gives up on some coincidences; the other repairs do not depend on it
    }
    const Defects after = defects_of(candidate);
    if (after.total() >= defects.total()) return;
    counted.passes = r.passes;
    mesh = std::move(candidate), defects = after, r = counted;
  };
  // Zero-area faces: removed exactly by collapses and flips, which reuse existing points.
  attempt([&](Mesh& m, RoundingReport& counted) {
    if (defects.degenerate == 0) return;
    SurfaceMesh exact_copy = ExactMesh(m, true).impl().surface();
    const size_t before = exact_copy.number_of_faces();
    PMP::remove_degenerate_faces(exact_copy);
    exact_copy.collect_garbage();
    counted.collapsed_faces += before - std::min<size_t>(before, exact_copy.number_of_faces());
    m = rounded_mesh(exact_copy);
  });
  // Slivers at the scale of rounding error itself: collapse edges far below the model's size,
  // where nothing a user could see changes.
  const double radius = bounding_box(mesh).radius();
  for (const double fraction : {1e-13, 1e-11}) {
    attempt([&](Mesh& m, RoundingReport& counted) {
      counted.collapsed_edges += collapse_short_edges(m, fraction * radius).collapsed;
    });
  }
  // Crossings between larger faces: cut them exactly where they cross, then round that.
  attempt([&](Mesh& m, RoundingReport& counted) {
    SurfaceMesh exact_copy = ExactMesh(m, true).impl().surface();
    remove_self_intersections(exact_copy);
    counted.repaired_crossings += defects.crossings;
    Defects ignored;  // attempt() measures the candidate itself
    m = round_well(exact_copy, counted, ignored);
  });
  for (const double fraction : {1e-9, 1e-7}) {
    attempt([&](Mesh& m, RoundingReport& counted) {
      counted.collapsed_edges += collapse_short_edges(m, fraction * radius).collapsed;
    });
  }
  if (defects.total() == 0) {
    if (report) *report = r;
    return mesh;
  }
  const size_t degenerate = defects.degenerate, crossings = defects.crossings;
  std::ostringstream message;
  message << "-" << op << ": rounding the exact result to double precision leaves ";
  if (degenerate) message << degenerate << " zero-area faces";
  if (degenerate && crossings) message << " and ";
  if (crossings) message << crossings << " crossing face pairs";
  message << " that could not be repaired";
  throw PreconditionError(message.str());
}

Mesh round_to_mesh(ExactMesh&& exact_mesh, const std::string& op, RoundingReport* report) {
  auto& form = exact_mesh.impl().doubles;
  bool made_crossings = false;
  if (form && rounding_kept(*form, made_crossings)) {
    if (report) {
      *report = RoundingReport();
      report->passes = 1;
    }
    Mesh rounded = std::move(form->mesh);
    exact_mesh = ExactMesh();
    return rounded;
  }
  return round_to_mesh(static_cast<const ExactMesh&>(exact_mesh), op, report);
}

}  // namespace meshpro::exact
