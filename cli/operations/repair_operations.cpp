// The registry's entries for topological repair: holes, cracks, self-intersections (exact/, approx/repair/).
#include "approx/common/errors.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"
#include "exact/crack_fixing.h"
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
       "surroundings' density and faired (Liepa); a patch that crosses the mesh (checked exactly) is made again "
       "unfaired, minimal-area or in its fitted plane, and where every shape crosses, the filled mesh is cut along "
       "the crossings (its exact self-union); the result is closed",
       [](Context& c, const Arguments&) {
         const exact::HoleFillingReport r =
             exact::fill_holes(c.mesh, [&c](const std::string& line) { log_line(c, "fixholes", line); });
         log_line(
             c, "fixholes",
             std::to_string(r.holes) + " holes filled with " + std::to_string(r.faces_added) + " triangles and " +
                 std::to_string(r.vertices_added) + " new vertices" +
                 (r.not_faired ? ", " + std::to_string(r.not_faired) + " patches not faired" : "") +
                 (r.reshaped ? ", " + std::to_string(r.reshaped) + " made in another shape as the first crossed" : ""));
         if (r.cut_holes)
           log_line(c, "fixholes",
                    "-fixholes: the patches of " + std::to_string(r.cut_holes) +
                        " holes cross the mesh in every shape tried; the filled mesh was cut along its crossings "
                        "(its exact self-union, which also removes the mesh's own crossings)",
                    LogLevel::Warning);
       }},
      {"fixcracks",
       {real("eps", Bound::Positive)},
       "merge boundary vertices within eps x radius of one another and insert those within it of a boundary "
       "edge into it, stitching seams and cracks",
       [](Context& c, const Arguments& a) {
         const exact::CrackReport r = exact::fix_cracks(c.mesh, times_radius(c, a[0].number, "fixcracks"));
         log_line(c, "fixcracks",
                  std::to_string(r.merged_vertices) + " boundary vertices merged, " + std::to_string(r.t_junctions) +
                      " T-junctions stitched; boundary loops " + std::to_string(r.boundary_loops_before) + " -> " +
                      std::to_string(r.boundary_loops_after));
         log_repairs(c, "fixcracks", r.rebuild);
       }},
      {"fixintersections",
       {},
       "remove self-intersections: a mesh closed in the winding sense becomes its exact self-union (where its "
       "winding number is positive); an open one is cut exactly along its crossings (CGAL 5.5), its crossing "
       "regions removed and refilled where three faces cross at one point",
       [](Context& c, const Arguments&) {
         auto log_cut = [&c](const exact::SelfIntersectionReport& r) {
           if (r.turned_shells > 0)
             log_line(c, "fixintersections", "-fixintersections: " + turned_shells_text(r.turned_shells),
                      LogLevel::Warning);
           if (r.self_union)
             log_line(c, "fixintersections",
                      "the self-union of the exact arrangement: " + std::to_string(r.arrangement.cut_faces) +
                          " faces cut, " + std::to_string(r.arrangement.constructed_points) + " points constructed" +
                          (r.split_elements ? ", " + std::to_string(r.split_elements) +
                                                  " vertex copies where the result touches itself"
                                            : ""));
           if (r.refilled)
             log_line(c, "fixintersections",
                      r.why_refilled + "; removed and refilled the crossing regions instead (" +
                          std::to_string(r.refilled_faces) + " fewer faces; the shape changes there)");
         };
         const std::string unchanged = "no face crosses another; the mesh is unchanged";
         // A closed double triangle mesh facing out is cut where it is, its crossings found by the
         // cutting itself (as count_self_intersections counts them); with none it passes untouched.
         // The reader kept one face of each cancelling pair; the file itself encloses nothing.
         if (c.mesh_is_input && read_as_double_sided(c.mesh, c.input_soup.get()))
           throw PreconditionError(exact::encloses_no_volume_refusal());
         if (!c.exact_mesh && exact::is_closed_outward_triangle_mesh(c.mesh)) {
           exact::SelfIntersectionReport r;
           std::optional<exact::ExactMesh> cut = exact::self_union_of_doubles(c.mesh, &r);
           if (!cut) return log_line(c, "fixintersections", unchanged);
           c.exact_mesh = std::make_shared<exact::ExactMesh>(std::move(*cut));
           return log_cut(r);
         }
         // Faces that meet only at distinct vertices on one point (a seam) do not cross; CGAL's
         // own test calls them crossing. A mesh of doubles with no crossings passes untouched.
         if (!c.exact_mesh && exact::count_self_intersections(c.mesh) == 0) {
           // Unless the file's own faces, which the reader repaired, mean something else (a
           // back-to-back sheet it kept one side of). Only then is an exact mesh made here.
           bool as_given = false;
           exact::ExactMesh given;
           if (c.mesh_is_input && c.input_soup) given = exact_solid(c.mesh, c.input_soup.get(), &as_given);
           if (!as_given) return log_line(c, "fixintersections", unchanged);
           c.exact_mesh = std::make_shared<exact::ExactMesh>(std::move(given));
         }
         log_cut(exact::fix_self_intersections(exact_working_solid(c)));
       },
       true,
       Operation::Uses::Exact},
  };
}

}  // namespace meshpro::cli
