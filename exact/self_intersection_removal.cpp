#include "exact/self_intersection_removal.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <exception>

#include "approx/errors.h"
#include "exact/exact_mesh_impl.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

bool remove_self_intersections(SurfaceMesh& mesh) {
  fan_triangulate(mesh);
  // CGAL's autorefinement needs proper triangles (on zero-area ones it runs for minutes).
  if (const size_t left = remove_degenerate_triangles(mesh); left > 0)
    throw PreconditionError("-fixintersections: " + std::to_string(left) +
                            " zero-area faces could not be removed, and self-intersection removal needs proper triangles");
  const bool all_removed = PMP::experimental::autorefine_and_remove_self_intersections(mesh);
  mesh.collect_garbage();
  return all_removed;
}

void fix_self_intersections(ExactMesh& mesh) {
  bool all_removed = false;
  try {
    all_removed = remove_self_intersections(mesh.impl().mesh);
  } catch (const std::exception& e) {
    // CGAL throws when an intersection edge would have more than two faces.
    throw PreconditionError(std::string("-fixintersections: CGAL's autorefinement cannot resolve these intersections (") +
                            e.what() + ": three or more faces meet at one intersection point or edge)");
  }
  if (!all_removed)
    throw PreconditionError("-fixintersections: some self-intersections could not be removed (the faces meet in a "
                            "configuration that leaves no outer surface)");
  mesh.free_of_self_intersections = true;
}

}  // namespace meshpro::exact
