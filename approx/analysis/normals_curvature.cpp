#include "approx/analysis/normals_curvature.h"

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
  mesh.for_each_face_halfedge(f, [&](Index h) {
    sum += mesh.position(mesh.to_vertex(h));
    ++n;
  });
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

}  // namespace meshpro
