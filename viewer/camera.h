#pragma once
// The viewer's camera: an orbit about the mesh centre, in double precision, with no OpenGL in it
// so the mouse handling can be tested without a display.
#include <array>

#include "approx/mesh/bounding_box.h"
#include "approx/mesh/vec3.h"

namespace meshpro::viewer {

// Column-major 4 x 4 matrix, as OpenGL takes it: element (row r, column c) is m[4 * c + r].
struct Mat4 {
  std::array<double, 16> m{};
  static Mat4 identity();
  double at(int row, int column) const { return m[4 * column + row]; }
  Vec3 transform_point(const Vec3& p) const;  // w = 1, no perspective division
  std::array<float, 16> as_floats() const;
};
Mat4 operator*(const Mat4& a, const Mat4& b);

struct Ray {
  Vec3 origin, direction;  // direction has unit length
};

class Camera {
 public:
  // 50 degrees, vertical: from 2.5 radii the bounding sphere spans 2 asin(1 / 2.5) = 47.2
  // degrees, so every mesh fits in the first frame.
  static constexpr double kFieldOfView = 0.872664625997165;
  static constexpr double kStartDistance = 2.5;  // x radius

  // Looks down -z at the centre of the box from 2.5 x its radius, +y up.
  void frame(const BoundingBox& box);

  // Mouse drags, in pixels of a viewport `width` x `height` (y grows downwards, as GLFW reports).
  // A drag across the whole width turns the mesh half a turn about the view's vertical axis; a
  // vertical drag turns it about the view's horizontal axis, the near side following the mouse.
  void rotate(double dx, double dy, int width, int height);
  // Dragging down moves away (a full height: e^2 times farther), dragging up comes closer.
  void zoom(double dy, int height);
  // The point under the mouse at the centre's depth follows the mouse.
  void pan(double dx, double dy, int height);

  Mat4 view() const;                     // world -> eye
  Mat4 projection(double aspect) const;  // eye -> clip, near and far planes around the mesh
  Vec3 eye() const;
  const Vec3& target() const { return target_; }
  double distance() const { return distance_; }
  double radius() const { return radius_; }
  // The ray from the eye through pixel (x, y) of the viewport (pixel centres at +0.5).
  Ray ray_through(double x, double y, int width, int height) const;

 private:
  Vec3 target_;
  double radius_ = 1;
  double distance_ = kStartDistance;
  // World -> eye rotation (rows are the eye's axes in world coordinates).
  std::array<Vec3, 3> rotation_{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
};

}  // namespace meshpro::viewer
