#include "cli/info_report.h"

#include <ostream>

#include "approx/analysis.h"
#include "exact/self_intersections.h"

namespace meshpro::cli {

namespace {
const char* degree_name(size_t n) {
  switch (n) {
    case 3: return "triangles";
    case 4: return "quads";
    case 5: return "pentagons";
    case 6: return "hexagons";
    default: return nullptr;
  }
}
}  // namespace

void print_info(const Mesh& mesh, std::ostream& out, const BuildReport* input_repairs) {
  const MeshReport r = report_mesh(mesh);
  const size_t intersections = exact::count_self_intersections(mesh);
  const auto old_precision = out.precision(10);
  out << "vertices: " << r.vertices << " (isolated: " << r.isolated_vertices << ")\n";
  out << "edges: " << r.edges << " (boundary: " << r.boundary_edges << ")\n";
  out << "faces: " << r.faces;
  if (!r.faces_by_degree.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [degree, count] : r.faces_by_degree) {
      if (!first) out << ", ";
      first = false;
      if (const char* name = degree_name(degree)) out << name << ": " << count;
      else out << degree << "-gons: " << count;
    }
    out << ")";
  }
  out << "\n";
  out << "components: " << r.components << "\n";
  out << "boundary loops: " << r.boundary_loops << "\n";
  out << "closed: " << (r.closed ? "yes" : "no") << "\n";
  // The mesh structure holds only manifold, consistently oriented meshes: what the input needed
  // to become one is listed under "repaired on reading".
  out << "manifold: yes\n";
  out << "orientable: yes\n";
  out << "euler characteristic: " << r.euler_characteristic << "\n";
  out << "genus: " << r.genus << "\n";
  out << "self-intersections: " << intersections << " face pairs (exact predicates)\n";
  out << "area: " << r.area << "\n";
  if (r.closed) out << "volume: " << r.volume << "\n";
  else out << "volume: undefined (not closed)\n";
  if (!r.box.empty) {
    out << "bounding box: [" << r.box.min.x << ", " << r.box.min.y << ", " << r.box.min.z << "] - [" << r.box.max.x << ", "
        << r.box.max.y << ", " << r.box.max.z << "] (radius " << r.box.radius() << ")\n";
  }
  out << "edge length: min " << r.min_edge << ", mean " << r.mean_edge << ", max " << r.max_edge << "\n";
  out << "gaussian curvature: min " << r.min_curvature << ", max " << r.max_curvature << "\n";
  if (input_repairs && input_repairs->any_repair()) out << "repaired on reading: " << input_repairs->summary() << "\n";
  out.precision(old_precision);
}

}  // namespace meshpro::cli
