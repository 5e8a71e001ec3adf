// The registry's entries for analysis: normals and curvature kept on the mesh, the reports (approx/analysis/,
// cli/info_report), and how the output writes its numbers.
#include "approx/analysis/normals_curvature.h"
#include "cli/info_report.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"

namespace meshpro::cli {

std::vector<Operation> analysis_operations() {
  return {
      {"analyze",
       {},
       "compute vertex normals (area-weighted) and Gaussian curvature (angle defect / mixed area) "
       "and keep them on the mesh: OFF, OBJ and PLY outputs carry the normals, PLY the curvature",
       [](Context& c, const Arguments&) { store_vertex_attributes(c.mesh); },
       false},
      {"info",
       {},
       "print counts, faces by degree, boundary loops, closedness, genus, exact self-intersections, "
       "area, volume, bounding box, edge-length and curvature ranges",
       [](Context& c, const Arguments&) {
         print_info(c.mesh, *c.report, c.mesh_is_input ? &c.input_repairs : nullptr);
       },
       false},
      {"infojson",
       {},
       "print -info's facts as one JSON object on one line on standard error (vertices, faces, "
       "boundary edges, closed, manifold in the file, exact self-intersections, volume, ...), for scripts",
       [](Context& c, const Arguments&) {
         // meshpro's log is standard error; the viewer without -v shows it with the reports.
         std::ostream* out = c.log ? c.log : c.report;
         if (out) print_info_json(c.mesh, *out, c.mesh_is_input ? &c.input_repairs : nullptr);
       },
       false},
      {"hexfloat",
       {},
       "write the output's coordinates as C99 hexadecimal floats (printf's %a: the doubles' own bits, "
       "read by meshpro and any C library) in OFF, OBJ and RAY; binary PLY and STL are unchanged",
       [](Context& c, const Arguments&) { c.output_notation = RealNotation::Hexadecimal; },
       false,
       Operation::Uses::Nothing},
  };
}

}  // namespace meshpro::cli
