#include "approx/filters/smooth_sharpen_bilateral.h"

#include <algorithm>
#include <cmath>

#include "approx/analysis/normals_curvature.h"

namespace meshpro {

std::vector<Vec3> smoothing_displacements(const Mesh& mesh) {
  const std::vector<double> sigma = vertex_average_edge_lengths(mesh);
  std::vector<Vec3> d(mesh.num_vertices());
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v) || !(sigma[v] > 0)) continue;
    const Vec3& p = mesh.position(v);
    const double inv = 1.0 / (2 * sigma[v] * sigma[v]);
    Vec3 sum = p;  // the vertex itself, weight exp(0) = 1
    double weights = 1.0;
    mesh.for_each_outgoing(v, [&](Index h) {
      const Vec3& q = mesh.position(mesh.to_vertex(h));
      const Vec3 e = q - p;
      const double w = std::exp(-dot(e, e) * inv);
      sum += q * w;
      weights += w;
    });
    d[v] = sum / weights - p;
  }
  return d;
}

void smooth(Mesh& mesh) {
  const std::vector<Vec3> d = smoothing_displacements(mesh);
  std::vector<Vec3>& p = mesh.positions_for_update();
  for (size_t v = 0; v < p.size(); ++v) p[v] += d[v];
}

void sharpen(Mesh& mesh) {
  const std::vector<Vec3> d = smoothing_displacements(mesh);
  std::vector<Vec3>& p = mesh.positions_for_update();
  for (size_t v = 0; v < p.size(); ++v) p[v] -= d[v];
}

void smooth_bilateral(Mesh& mesh) {
  const std::vector<double> sigma = vertex_average_edge_lengths(mesh);
  const std::vector<Vec3> normals = face_normals(mesh);
  std::vector<Vec3> centroids(mesh.num_faces());
  std::vector<double> areas(mesh.num_faces());
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    centroids[f] = face_centroid(mesh, f);
    areas[f] = face_area(mesh, f);
  }
  std::vector<Vec3> result = mesh.positions();
  std::vector<uint32_t> face_mark(mesh.num_faces(), 0);
  uint32_t stamp = 0;
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.is_isolated(v) || !(sigma[v] > 0)) continue;
    const Vec3& p = mesh.position(v);
    const double inv_f = 1.0 / (2 * sigma[v] * sigma[v]);
    const double inv_g = 1.0 / (2 * 0.25 * sigma[v] * sigma[v]);
    Vec3 sum;
    double weights = 0;
    ++stamp;
    auto add_face = [&](Index f) {
      if (f == kInvalid || face_mark[f] == stamp) return;
      face_mark[f] = stamp;
      const Vec3 to_centroid = centroids[f] - p;
      const Vec3 prediction = p + normals[f] * dot(to_centroid, normals[f]);
      const Vec3 offset = prediction - p;
      const double w =
          areas[f] * std::exp(-dot(to_centroid, to_centroid) * inv_f) * std::exp(-dot(offset, offset) * inv_g);
      sum += prediction * w;
      weights += w;
    };
    // The faces of the 2-ring: around v and around each neighbour.
    mesh.for_each_outgoing(v, [&](Index h) {
      add_face(mesh.face(h));
      mesh.for_each_outgoing(mesh.to_vertex(h), [&](Index g) { add_face(mesh.face(g)); });
    });
    if (weights > 0) result[v] = sum / weights;
  }
  mesh.positions_for_update() = std::move(result);
}

}  // namespace meshpro
