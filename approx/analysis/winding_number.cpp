#include "approx/analysis/winding_number.h"

#include <algorithm>
#include <cmath>

namespace meshpro {

namespace {
constexpr double kFourPi = 4 * 3.14159265358979323846;
// A cluster farther than this many of its radii is replaced by its dipole; the first-order error
// is then about a percent of the cluster's contribution, far below the 0.5 the sign test needs.
constexpr double kFarRatio = 3.0;
constexpr uint32_t kLeafSize = 8;

// Signed solid angle of triangle abc seen from the origin (Van Oosterom and Strackee 1983).
double solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = norm(a), lb = norm(b), lc = norm(c);
  const double numerator = dot(a, cross(b, c));
  const double denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
  return 2 * std::atan2(numerator, denominator);
}

Vec3 centroid(const std::array<Vec3, 3>& t) { return (t[0] + t[1] + t[2]) / 3.0; }
}  // namespace

WindingNumber::WindingNumber(const Mesh& mesh) {
  triangles_.reserve(mesh.num_faces());
  std::vector<Vec3> corners;
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    corners.clear();
    mesh.for_each_face_halfedge(f, [&](Index h) { corners.push_back(mesh.position(mesh.to_vertex(h))); });
    for (size_t k = 1; k + 1 < corners.size(); ++k) triangles_.push_back({corners[0], corners[k], corners[k + 1]});
  }
  if (!triangles_.empty()) {
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 2);
    build(0, static_cast<uint32_t>(triangles_.size()));
  }
}

uint32_t WindingNumber::build(uint32_t first, uint32_t count) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Vec3 weighted{0, 0, 0}, area_vector{0, 0, 0}, plain{0, 0, 0};
  double area = 0;
  Vec3 lo = centroid(triangles_[first]), hi = lo;
  for (uint32_t t = first; t < first + count; ++t) {
    const std::array<Vec3, 3>& tri = triangles_[t];
    const Vec3 n = cross(tri[1] - tri[0], tri[2] - tri[0]) * 0.5;
    const double a = norm(n);
    const Vec3 c = centroid(tri);
    weighted += c * a;
    plain += c;
    area += a;
    area_vector += n;
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
  }
  const Vec3 center = area > 0 ? weighted / area : plain / count;
  double radius = 0;
  for (uint32_t t = first; t < first + count; ++t)
    for (const Vec3& p : triangles_[t]) radius = std::max(radius, distance(p, center));
  nodes_[index].center = center;
  nodes_[index].area_vector = area_vector;
  nodes_[index].radius = radius;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  const Vec3 extent = hi - lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const uint32_t half = count / 2;
  std::nth_element(triangles_.begin() + first, triangles_.begin() + first + half, triangles_.begin() + first + count,
                   [axis](const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
                     return centroid(a)[axis] < centroid(b)[axis];
                   });
  const uint32_t left = build(first, half);
  const uint32_t right = build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

double WindingNumber::operator()(const Vec3& q) const {
  if (nodes_.empty()) return 0;
  double sum = 0;  // solid angle
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Vec3 r = node.center - q;
    const double d = norm(r);
    if (d > kFarRatio * node.radius) {
      sum += dot(node.area_vector, r) / (d * d * d);
    } else if (node.count > 0) {
      for (uint32_t t = node.first; t < node.first + node.count; ++t) {
        const std::array<Vec3, 3>& tri = triangles_[t];
        sum += solid_angle(tri[0] - q, tri[1] - q, tri[2] - q);
      }
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return sum / kFourPi;
}

}  // namespace meshpro
