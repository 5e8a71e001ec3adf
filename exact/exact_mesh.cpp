#include "exact/exact_mesh.h"

#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "exact/exact_mesh_impl.h"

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

}  // namespace

size_t remove_degenerate_triangles(SurfaceMesh& mesh) {
  if (count_exact_degenerate_triangles(mesh) == 0) return 0;
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  return count_exact_degenerate_triangles(mesh);
}

}  // namespace meshpro::exact
