#include "cli/info_report.h"

#include <ostream>

#include "approx/analysis/mesh_report.h"
#include "exact/self_intersections.h"

namespace meshpro::cli {

namespace {
const char* degree_name(size_t n) {
  switch (n) {
    case 3:
      return "triangles";
    case 4:
      return "quads";
    case 5:
      return "pentagons";
    case 6:
      return "hexagons";
    default:
      return nullptr;
  }
}
}  // namespace

void print_info(const Mesh& mesh, std::ostream& out, const BuildReport* input_repairs) {
  const MeshReport r = report_mesh(mesh);
  const size_t intersections = exact::count_self_intersections(mesh);
  const size_t zero_area = exact::count_zero_area_faces(mesh);
  const auto old_precision = out.precision(10);
  if (input_repairs && input_repairs->any_repair())
    out << "as read: " << input_repairs->summary()
        << " (the file as given; every count below is after these repairs)\n";
  if (input_repairs && input_repairs->kept_coincident_vertices)
    out << "coincident vertices: " << input_repairs->kept_coincident_vertices
        << " kept apart (the file is a closed manifold with them apart: the surface touches itself there)\n";
  out << "vertices: " << r.vertices << " (isolated: " << r.isolated_vertices << ")\n";
  out << "edges: " << r.edges << " (boundary: " << r.boundary_edges << ")\n";
  out << "faces: " << r.faces;
  if (!r.faces_by_degree.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [degree, count] : r.faces_by_degree) {
      if (!first) out << ", ";
      first = false;
      if (const char* name = degree_name(degree))
        out << name << ": " << count;
      else
        out << degree << "-gons: " << count;
    }
    out << ")";
  }
  out << "\n";
  out << "components: " << r.components << "\n";
  out << "boundary loops: " << r.boundary_loops << "\n";
  // The mesh structure holds only manifold, consistently oriented meshes. For the input as read,
  // what the file itself had comes first and the counts are labelled as after the repairs.
  const BuildReport* file = input_repairs && input_repairs->any_repair() ? input_repairs : nullptr;
  const bool file_closed_differs = file && (file->split_nonmanifold_edges || file->cut_nonorientable_edges);
  out << "closed: " << (r.closed ? "yes" : "no") << (file_closed_differs ? " (after the repairs)" : "") << "\n";
  if (file && (file->split_nonmanifold_edges || file->split_nonmanifold_vertices)) {
    out << "manifold: no in the file (" << file->split_nonmanifold_edges << " edges of more than two faces, "
        << file->split_nonmanifold_vertices
        << " vertex copies for vertices with several fans); yes after the repairs\n";
  } else {
    out << "manifold: yes\n";
  }
  if (file && file->cut_nonorientable_edges)
    out << "orientable: no in the file (" << file->cut_nonorientable_edges << " edges cut); yes after the repairs\n";
  else if (file && file->flipped_faces)
    out << "orientable: yes (" << file->flipped_faces << " faces of the file flipped to agree with their neighbours)\n";
  else
    out << "orientable: yes\n";
  out << "euler characteristic: " << r.euler_characteristic << "\n";
  out << "genus: " << r.genus << "\n";
  out << "self-intersections: " << intersections << " face pairs (exact predicates"
      << (file && file->dropped_duplicate_faces ? "; duplicate faces of the file not counted" : "") << ")\n";
  out << "zero-area faces: " << zero_area << " (exact predicates)\n";
  out << "area: " << r.area << "\n";
  if (r.closed)
    out << "volume: " << r.volume << "\n";
  else
    out << "volume: undefined (not closed)\n";
  if (!r.box.empty) {
    out << "bounding box: [" << r.box.min.x << ", " << r.box.min.y << ", " << r.box.min.z << "] - [" << r.box.max.x
        << ", " << r.box.max.y << ", " << r.box.max.z << "] (radius " << r.box.radius() << ")\n";
  }
  out << "edge length: min " << r.min_edge << ", mean " << r.mean_edge << ", max " << r.max_edge << "\n";
  out << "gaussian curvature: min " << r.min_curvature << ", max " << r.max_curvature << "\n";
  out.precision(old_precision);
}

void print_info_json(const Mesh& mesh, std::ostream& out, const BuildReport* input_repairs) {
  const MeshReport r = report_mesh(mesh);
  const size_t intersections = exact::count_self_intersections(mesh);
  const size_t zero_area = exact::count_zero_area_faces(mesh);
  const auto old_precision = out.precision(17);  // doubles read back exactly
  const bool manifold_in_file =
      !input_repairs || (input_repairs->split_nonmanifold_edges == 0 && input_repairs->split_nonmanifold_vertices == 0);
  auto point = [&](const Vec3& p) { out << "[" << p.x << ", " << p.y << ", " << p.z << "]"; };
  out << "{\"vertices\": " << r.vertices << ", \"edges\": " << r.edges << ", \"faces\": " << r.faces
      << ", \"boundary_edges\": " << r.boundary_edges << ", \"boundary_loops\": " << r.boundary_loops
      << ", \"components\": " << r.components << ", \"closed\": " << (r.closed ? "true" : "false")
      << ", \"manifold_in_file\": " << (manifold_in_file ? "true" : "false")
      << ", \"self_intersections\": " << intersections << ", \"zero_area_faces\": " << zero_area
      << ", \"euler_characteristic\": " << r.euler_characteristic << ", \"genus\": " << r.genus
      << ", \"area\": " << r.area << ", \"volume\": ";
  if (r.closed)
    out << r.volume;
  else
    out << "null";
  out << ", \"bounding_box\": ";
  if (r.box.empty) {
    out << "null";
  } else {
    out << "{\"min\": ";
    point(r.box.min);
    out << ", \"max\": ";
    point(r.box.max);
    out << "}";
  }
  if (input_repairs) {
    const BuildReport& b = *input_repairs;
    out << ", \"repairs_on_reading\": {\"merged_duplicate_vertices\": " << b.merged_duplicate_vertices
        << ", \"dropped_degenerate_faces\": " << b.dropped_degenerate_faces
        << ", \"split_pinched_faces\": " << b.split_pinched_faces
        << ", \"dropped_duplicate_faces\": " << b.dropped_duplicate_faces << ", \"flipped_faces\": " << b.flipped_faces
        << ", \"cut_nonorientable_edges\": " << b.cut_nonorientable_edges
        << ", \"split_nonmanifold_edges\": " << b.split_nonmanifold_edges
        << ", \"split_nonmanifold_vertices\": " << b.split_nonmanifold_vertices << "}"
        << ", \"kept_coincident_vertices\": " << b.kept_coincident_vertices;
  }
  out << "}\n";
  out.precision(old_precision);
}

}  // namespace meshpro::cli
