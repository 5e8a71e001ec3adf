// The registry's entries for parametric and procedural surfaces added to the working mesh (approx/surfaces/).
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/bezier_bspline.h"
#include "approx/surfaces/revolution_sweep.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"

namespace meshpro::cli {

namespace {

// A file parameter as an ordered point list: closed when the file has a face, or when its last
// point repeats its first.
PointList point_list(const Argument& a) {
  PointList list{a.soup->points, a.soup->num_faces() > 0};
  if (list.points.size() > 1 && list.points.front() == list.points.back()) {
    list.points.pop_back();
    list.closed = true;
  }
  return list;
}

// Adds a surface to the working mesh, logging what welding it in repaired.
void add_surface(Context& c, const std::string& op, const Mesh& surface) {
  logging_repairs(c, op, [&](BuildReport* repairs) { append_mesh(c.mesh, surface, repairs); });
}

}  // namespace

std::vector<Operation> surfaces_operations() {
  return {
      {"bezier",
       {file("file"), integer("m", Bound::Count), integer("n", Bound::Count)},
       "add the Bezier surface of the m x n control grid in file (degree m-1 by n-1: cubic for 4 x 4; 4m x 4n "
       "vertices, triangulated)",
       [](Context& c, const Arguments& a) {
         add_surface(c, "bezier",
                     bezier_surface(a[0].soup->points, static_cast<int>(a[1].integer), static_cast<int>(a[2].integer)));
       }},
      {"bspline",
       {file("file"), integer("m", Bound::Count), integer("n", Bound::Count)},
       "add the uniform cubic B-spline surface of the m x n control grid in file (4m x 4n vertices)",
       [](Context& c, const Arguments& a) {
         add_surface(
             c, "bspline",
             bspline_surface(a[0].soup->points, static_cast<int>(a[1].integer), static_cast<int>(a[2].integer)));
       }},
      {"revolution",
       {file("file"), real("px"), real("py"), real("pz"), real("vx", Bound::NonZeroDirection), real("vy"), real("vz"),
        real("angle_step", Bound::Positive)},
       "add the surface swept by the profile vertices of file around the axis (p, v) in steps of angle_step radians",
       [](Context& c, const Arguments& a) {
         add_surface(c, "revolution", revolution_surface(point_list(a[0]), vec(a, 1), vec(a, 4), a[7].number));
       }},
      {"sweep",
       {file("file1"), file("file2")},
       "add the surface swept by the cross-section polygon of file1 along the centerline of file2 "
       "(rotation-minimizing frames; open ends capped)",
       [](Context& c, const Arguments& a) {
         add_surface(c, "sweep", sweep_surface(point_list(a[0]), point_list(a[1])));
       }},
  };
}

}  // namespace meshpro::cli
