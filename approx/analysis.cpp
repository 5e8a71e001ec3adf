#include "approx/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshpro {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The angle at b in the triangle a, b, c, robust for tiny and near-straight angles.
double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = a - b, v = c - b;
  return std::atan2(norm(cross(u, v)), dot(u, v));
}
}  // namespace

BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box;
  for (const Vec3& p : mesh.positions()) box.add(p);
  return box;
}

Vec3 face_area_vector(const Mesh& mesh, Index f) {
  Vec3 n;
  const Index h0 = mesh.face_halfedge(f);
  const Vec3& origin = mesh.position(mesh.to_vertex(h0));  // relative coordinates: less cancellation
  mesh.for_each_face_halfedge(f, [&](Index h) {
    const Vec3 a = mesh.position(mesh.to_vertex(h)) - origin;
    const Vec3 b = mesh.position(mesh.to_vertex(mesh.next(h))) - origin;
    n += cross(a, b);
  });
  return n;
}

double face_area(const Mesh& mesh, Index f) { return 0.5 * norm(face_area_vector(mesh, f)); }

Vec3 face_centroid(const Mesh& mesh, Index f) {
  Vec3 sum;
  size_t n = 0;
  mesh.for_each_face_halfedge(f, [&](Index h) { sum += mesh.position(mesh.to_vertex(h)); ++n; });
  return sum / static_cast<double>(n);
}

std::vector<Vec3> face_normals(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f) normals[f] = normalized(face_area_vector(mesh, f));
  return normals;
}

std::vector<Vec3> vertex_normals(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.num_vertices());
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 n = face_area_vector(mesh, f);
    mesh.for_each_face_halfedge(f, [&](Index h) { normals[mesh.to_vertex(h)] += n; });
  }
  for (Vec3& n : normals) n = normalized(n);
  return normals;
}

std::vector<double> vertex_average_edge_lengths(const Mesh& mesh) {
  std::vector<double> sum(mesh.num_vertices(), 0.0);
  std::vector<uint32_t> count(mesh.num_vertices(), 0);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index a = mesh.from_vertex(h), b = mesh.to_vertex(h);
    const double l = distance(mesh.position(a), mesh.position(b));
    sum[a] += l, sum[b] += l;
    ++count[a], ++count[b];
  }
  for (size_t v = 0; v < sum.size(); ++v) sum[v] = count[v] ? sum[v] / count[v] : 0.0;
  return sum;
}

std::vector<double> vertex_angle_defects(const Mesh& mesh) {
  std::vector<double> defect(mesh.num_vertices(), 0.0);
  for (Index v = 0; v < mesh.num_vertices(); ++v)
    if (!mesh.is_isolated(v)) defect[v] = mesh.is_boundary_vertex(v) ? kPi : 2 * kPi;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_face_halfedge(f, [&](Index h) {
      const Index b = mesh.to_vertex(h);
      const Vec3& pa = mesh.position(mesh.from_vertex(h));
      const Vec3& pc = mesh.position(mesh.to_vertex(mesh.next(h)));
      defect[b] -= corner_angle(pa, mesh.position(b), pc);
    });
  }
  return defect;
}

std::vector<double> vertex_mixed_areas(const Mesh& mesh) {
  std::vector<double> area(mesh.num_vertices(), 0.0);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const Index h0 = mesh.face_halfedge(f);
    const Index h1 = mesh.next(h0), h2 = mesh.next(h1);
    if (mesh.next(h2) != h0) {  // polygon: an equal share per corner
      const double share = face_area(mesh, f) / static_cast<double>(mesh.face_degree(f));
      mesh.for_each_face_halfedge(f, [&](Index h) { area[mesh.to_vertex(h)] += share; });
      continue;
    }
    const Index idx[3] = {mesh.to_vertex(h0), mesh.to_vertex(h1), mesh.to_vertex(h2)};
    const Vec3 p[3] = {mesh.position(idx[0]), mesh.position(idx[1]), mesh.position(idx[2])};
    const double triangle_area = 0.5 * norm(cross(p[1] - p[0], p[2] - p[0]));
    if (!(triangle_area > 0)) continue;
    double cot[3];
    int obtuse = -1;
    for (int i = 0; i < 3; ++i) {
      const Vec3 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
      const double d = dot(u, w);
      if (d < 0) obtuse = i;
      cot[i] = d / (2 * triangle_area);  // |u x w| = 2 * area
    }
    for (int i = 0; i < 3; ++i) {
      if (obtuse < 0) {
        // Voronoi region: 1/8 (|p_i p_j|^2 cot k + |p_i p_k|^2 cot j).
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        const Vec3 ij = p[j] - p[i], ik = p[k] - p[i];
        area[idx[i]] += (dot(ij, ij) * cot[k] + dot(ik, ik) * cot[j]) / 8.0;
      } else {
        area[idx[i]] += triangle_area * (i == obtuse ? 0.5 : 0.25);
      }
    }
  }
  return area;
}

std::vector<double> vertex_gaussian_curvature(const Mesh& mesh) {
  std::vector<double> k = vertex_angle_defects(mesh);
  const std::vector<double> area = vertex_mixed_areas(mesh);
  for (size_t v = 0; v < k.size(); ++v) k[v] = area[v] > 0 ? k[v] / area[v] : 0.0;
  return k;
}

void store_vertex_attributes(Mesh& mesh) {
  mesh.set_vertex_normals(vertex_normals(mesh));
  mesh.set_vertex_curvature(vertex_gaussian_curvature(mesh));
}

size_t label_components(const Mesh& mesh, std::vector<Index>& component) {
  component.assign(mesh.num_faces(), kInvalid);
  size_t count = 0;
  std::vector<Index> stack;
  for (Index seed = 0; seed < mesh.num_faces(); ++seed) {
    if (component[seed] != kInvalid) continue;
    component[seed] = static_cast<Index>(count);
    stack.assign(1, seed);
    while (!stack.empty()) {
      const Index f = stack.back();
      stack.pop_back();
      mesh.for_each_face_halfedge(f, [&](Index h) {
        const Index g = mesh.face(Mesh::opposite(h));
        if (g != kInvalid && component[g] == kInvalid) {
          component[g] = static_cast<Index>(count);
          stack.push_back(g);
        }
      });
    }
    ++count;
  }
  return count;
}

size_t count_components(const Mesh& mesh) {
  std::vector<Index> component;
  return label_components(mesh, component);
}

size_t count_boundary_loops(const Mesh& mesh) {
  std::vector<char> seen(mesh.num_halfedges(), 0);
  size_t loops = 0;
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary_halfedge(h) || seen[h]) continue;
    ++loops;
    for (Index g = h; !seen[g]; g = mesh.next(g)) seen[g] = 1;
  }
  return loops;
}

MeshReport report_mesh(const Mesh& mesh) {
  MeshReport r;
  r.vertices = mesh.num_vertices();
  r.edges = mesh.num_edges();
  r.faces = mesh.num_faces();
  for (Index v = 0; v < mesh.num_vertices(); ++v) r.isolated_vertices += mesh.is_isolated(v);
  for (Index f = 0; f < mesh.num_faces(); ++f) ++r.faces_by_degree[mesh.face_degree(f)];
  r.box = bounding_box(mesh);
  r.euler_characteristic = static_cast<long long>(r.vertices - r.isolated_vertices) - static_cast<long long>(r.edges) + static_cast<long long>(r.faces);

  // Genus per component: (2 - chi - boundary loops) / 2.
  std::vector<Index> component;
  r.components = label_components(mesh, component);
  std::vector<long long> chi(r.components, 0), loops(r.components, 0);
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    const Index h = mesh.vertex_halfedge(v);
    const Index f = mesh.face(h) != kInvalid ? mesh.face(h) : mesh.face(Mesh::opposite(h));
    ++chi[component[f]];
  }
  std::vector<char> seen(mesh.num_halfedges(), 0);
  for (Index e = 0; e < mesh.num_edges(); ++e) {
    const Index h = Mesh::edge_halfedge(e);
    const Index f = mesh.face(h) != kInvalid ? mesh.face(h) : mesh.face(Mesh::opposite(h));
    --chi[component[f]];
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) ++chi[component[f]];
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary_halfedge(h) || seen[h]) continue;
    ++r.boundary_loops;
    ++loops[component[mesh.face(Mesh::opposite(h))]];
    for (Index g = h; !seen[g]; g = mesh.next(g)) seen[g] = 1, ++r.boundary_edges;
  }
  for (size_t c = 0; c < r.components; ++c) r.genus += (2 - chi[c] - loops[c]) / 2;
  r.closed = r.boundary_edges == 0;

  const Vec3 origin = r.box.center();
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    r.area += face_area(mesh, f);
    mesh.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      r.volume += dot(mesh.position(a) - origin, cross(mesh.position(b) - origin, mesh.position(c) - origin)) / 6.0;
    });
  }
  if (mesh.num_edges() > 0) {
    r.min_edge = std::numeric_limits<double>::infinity();
    double sum = 0;
    for (Index e = 0; e < mesh.num_edges(); ++e) {
      const Index h = Mesh::edge_halfedge(e);
      const double l = distance(mesh.position(mesh.from_vertex(h)), mesh.position(mesh.to_vertex(h)));
      r.min_edge = std::min(r.min_edge, l);
      r.max_edge = std::max(r.max_edge, l);
      sum += l;
    }
    r.mean_edge = sum / static_cast<double>(mesh.num_edges());
  }
  const std::vector<double> k = vertex_gaussian_curvature(mesh);
  bool first = true;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v)) continue;
    if (first) r.min_curvature = r.max_curvature = k[v], first = false;
    r.min_curvature = std::min(r.min_curvature, k[v]);
    r.max_curvature = std::max(r.max_curvature, k[v]);
  }
  return r;
}

}  // namespace meshpro
