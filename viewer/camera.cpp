#include "viewer/camera.h"

#include <algorithm>
#include <cmath>

namespace meshpro::viewer {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Rotation by `angle` about the eye's x (axis 0) or y (axis 1), applied on the eye side.
void turn_about_eye_axis(std::array<Vec3, 3>& rows, int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  // New eye-space coordinates are R_axis(angle) * old; on the rows of the world -> eye matrix
  // that mixes the two rows other than `axis`.
  if (axis == 1) {  // about y: x' = c x + s z, z' = -s x + c z
    const Vec3 x = rows[0], z = rows[2];
    rows[0] = c * x + s * z;
    rows[2] = -s * x + c * z;
  } else {  // about x: y' = c y - s z, z' = s y + c z
    const Vec3 y = rows[1], z = rows[2];
    rows[1] = c * y - s * z;
    rows[2] = s * y + c * z;
  }
  // Re-orthonormalize, so thousands of small drags do not shear the view.
  rows[2] = normalized(rows[2]);
  rows[0] = normalized(cross(rows[1], rows[2]));
  rows[1] = cross(rows[2], rows[0]);
}
}  // namespace

Mat4 Mat4::identity() {
  Mat4 r;
  r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1;
  return r;
}

Vec3 Mat4::transform_point(const Vec3& p) const {
  return {at(0, 0) * p.x + at(0, 1) * p.y + at(0, 2) * p.z + at(0, 3),
          at(1, 0) * p.x + at(1, 1) * p.y + at(1, 2) * p.z + at(1, 3),
          at(2, 0) * p.x + at(2, 1) * p.y + at(2, 2) * p.z + at(2, 3)};
}

std::array<float, 16> Mat4::as_floats() const {
  std::array<float, 16> f;
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
  return f;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a.at(row, k) * b.at(k, col);
      r.m[4 * col + row] = sum;
    }
  return r;
}

void Camera::frame(const BoundingBox& box) {
  target_ = box.empty ? Vec3{} : (box.min + box.max) * 0.5;
  radius_ = box.empty ? 1 : std::max(box.radius(), 1e-12);
  distance_ = kStartDistance * radius_;
  rotation_ = {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
}

void Camera::rotate(double dx, double dy, int width, int height) {
  if (width <= 0 || height <= 0) return;
  if (dx != 0) turn_about_eye_axis(rotation_, 1, kPi * dx / width);
  if (dy != 0) turn_about_eye_axis(rotation_, 0, kPi * dy / height);
}

void Camera::zoom(double dy, int height) {
  if (height <= 0) return;
  distance_ = std::clamp(distance_ * std::exp(2.0 * dy / height), 1e-3 * radius_, 1e3 * radius_);
}

void Camera::pan(double dx, double dy, int height) {
  if (height <= 0) return;
  // World units per pixel at the target's depth.
  const double scale = 2 * distance_ * std::tan(kFieldOfView / 2) / height;
  target_ -= (rotation_[0] * dx - rotation_[1] * dy) * scale;
}

Vec3 Camera::eye() const { return target_ + rotation_[2] * distance_; }

Mat4 Camera::view() const {
  Mat4 v = Mat4::identity();
  for (int row = 0; row < 3; ++row) {
    v.m[row] = rotation_[row].x;
    v.m[4 + row] = rotation_[row].y;
    v.m[8 + row] = rotation_[row].z;
    v.m[12 + row] = -dot(rotation_[row], target_);
  }
  v.m[14] -= distance_;
  return v;
}

Mat4 Camera::projection(double aspect) const {
  const double far_plane = distance_ + 2 * radius_;
  const double near_plane = std::max(distance_ - 2 * radius_, far_plane * 1e-4);
  const double f = 1 / std::tan(kFieldOfView / 2);
  Mat4 p;
  p.m[0] = f / aspect;
  p.m[5] = f;
  p.m[10] = (far_plane + near_plane) / (near_plane - far_plane);
  p.m[11] = -1;
  p.m[14] = 2 * far_plane * near_plane / (near_plane - far_plane);
  return p;
}

Ray Camera::ray_through(double x, double y, int width, int height) const {
  const double t = std::tan(kFieldOfView / 2);
  const double aspect = static_cast<double>(width) / height;
  const double ex = (2 * x / width - 1) * t * aspect, ey = (1 - 2 * y / height) * t;
  const Vec3 direction = rotation_[0] * ex + rotation_[1] * ey - rotation_[2];
  return {eye(), normalized(direction)};
}

}  // namespace meshpro::viewer
