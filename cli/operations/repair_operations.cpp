// The registry's entries for topological repair: holes, cracks, self-intersections (exact/, approx/repair/).
#include "approx/repair/fix_cracks.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"
#include "exact/exact_mesh.h"
#include "exact/hole_filling.h"
#include "exact/self_intersection_removal.h"
#include "exact/self_intersections.h"

namespace meshpro::cli {

std::vector<Operation> repair_operations() {
  return {
      {"fixholes",
       {},
       "cover every hole with well-shaped triangles: each boundary loop triangulated, refined to its "
       "surroundings' density and faired (Liepa); the result is closed",
       [](Context& c, const Arguments&) {
         const exact::HoleFillingReport r = exact::fill_holes(c.mesh);
         log_line(c, "fixholes",
                  std::to_string(r.holes) + " holes filled with " + std::to_string(r.faces_added) + " triangles and " +
                      std::to_string(r.vertices_added) + " new vertices" +
                      (r.not_faired ? ", " + std::to_string(r.not_faired) + " patches not faired" : ""));
       }},
      {"fixcracks",
       {real("eps", Bound::Positive)},
       "merge boundary vertices within eps x radius of one another and insert those within it of a boundary "
       "edge into it, stitching seams and cracks",
       [](Context& c, const Arguments& a) {
         const CrackReport r = fix_cracks(c.mesh, times_radius(c, a[0].number, "fixcracks"));
         log_line(c, "fixcracks",
                  std::to_string(r.merged_vertices) + " boundary vertices merged, " + std::to_string(r.t_junctions) +
                      " T-junctions stitched; boundary loops " + std::to_string(r.boundary_loops_before) + " -> " +
                      std::to_string(r.boundary_loops_after));
         log_repairs(c, "fixcracks", r.rebuild);
       }},
      {"fixintersections",
       {},
       "cut faces along their mutual intersections (exactly) and discard the smaller parts pinched off inside; "
       "where three faces cross at one point (beyond CGAL 5.5's cutting), remove and refill the crossing regions",
       [](Context& c, const Arguments&) {
         // Faces that meet only at distinct vertices on one point (a seam) do not cross; CGAL's
         // own test calls them crossing. A mesh of doubles with no crossings passes untouched.
         if (!c.exact_mesh && exact::count_self_intersections(c.mesh) == 0) {
           log_line(c, "fixintersections", "no face crosses another; the mesh is unchanged");
           return;
         }
         exact::ExactMesh& mesh = exact_working_mesh(c);
         const exact::SelfIntersectionReport r = exact::fix_self_intersections(mesh);
         if (r.refilled)
           log_line(c, "fixintersections",
                    r.why_refilled + "; removed and refilled the crossing regions instead (" +
                        std::to_string(r.refilled_faces) + " fewer faces; the shape changes there)");
       },
       true,
       Operation::Uses::Exact},
  };
}

}  // namespace meshpro::cli
