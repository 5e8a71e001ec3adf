#pragma once
// Which face lies under the mouse: a ray against every triangle of the faces' fans.
#include <optional>

#include "approx/mesh/mesh.h"
#include "viewer/camera.h"

namespace meshpro::viewer {

struct Pick {
  Index face = kInvalid;
  Vec3 point;  // where the ray meets the face
  double area = 0;
};

// The nearest face the ray meets in front of its origin (either side of the face counts, so
// open meshes pick from behind too); nullopt when it meets none. O(faces): it runs once per click.
std::optional<Pick> pick_face(const Mesh& mesh, const Ray& ray);

}  // namespace meshpro::viewer
