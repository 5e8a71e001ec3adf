#include "approx/warps/noise_inflate_twist.h"

#include <cmath>
#include <stdexcept>

#include "approx/analysis/normals_curvature.h"
#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"

namespace meshpro {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void add_noise(Mesh& mesh, double factor, std::mt19937_64& rng) {
  if (!(factor >= 0) || !std::isfinite(factor))
    throw std::invalid_argument("-noise: factor must be a non-negative finite number");
  const std::vector<double> lengths = vertex_average_edge_lengths(mesh);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3>& p = mesh.positions_for_update();
  for (size_t v = 0; v < p.size(); ++v) {
    // A normalized Gaussian vector is uniform on the sphere.
    Vec3 direction;
    do direction = {gaussian(rng), gaussian(rng), gaussian(rng)};
    while (norm(direction) < 1e-12);
    p[v] += normalized(direction) * (unit(rng) * factor * lengths[v]);
  }
}

void inflate(Mesh& mesh, double factor) {
  const std::vector<double> lengths = vertex_average_edge_lengths(mesh);
  const std::vector<Vec3> normals = vertex_normals(mesh);
  std::vector<Vec3>& p = mesh.positions_for_update();
  for (size_t v = 0; v < p.size(); ++v) p[v] += normals[v] * (factor * lengths[v]);
}

void twist(Mesh& mesh) {
  const BoundingBox box = bounding_box(mesh);
  if (box.empty) return;
  const Vec3 c = box.center();
  const double height = box.max.y - box.min.y;
  if (!(height > 0)) return;
  for (Vec3& p : mesh.positions_for_update()) {
    const double angle = 0.5 * kPi * (p.y - box.min.y) / height;
    const double s = std::sin(angle), k = std::cos(angle);
    const double x = p.x - c.x, z = p.z - c.z;
    p.x = c.x + k * x + s * z;
    p.z = c.z - s * x + k * z;
  }
}

}  // namespace meshpro
