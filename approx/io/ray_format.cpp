// The original COS 426 ray-file format: "#vertex x y z nx ny nz ts tt" records, addressed by
// 0-based order of appearance, and "#shape_polygon material n i0 ... i(n-1)". Other records
// (camera, lights, materials, other shapes) carry nothing a mesh keeps and are skipped.
#include <string>

#include "approx/io/mesh_io.h"
#include "approx/io/output_buffer.h"
#include "approx/io/text_scanner.h"

namespace meshpro {

PolygonSoup parse_ray(std::string_view data, const std::string& name) {
  TextScanner in(data, name);
  PolygonSoup soup;
  std::vector<Vec3> normals;
  bool all_normals = true;
  while (true) {
    // Not skip_blank_lines_and_comments: every RAY record starts with '#'.
    while (!in.at_end() && TextScanner::is_space(*in.position())) in.advance(1);
    if (in.at_end()) break;
    const std::string_view record = in.token();
    if (record == "#vertex") {
      soup.points.push_back(in.point("a vertex coordinate"));
      Vec3 n;
      if (!in.at_end_of_line()) n = in.point("a vertex normal component");
      normals.push_back(n);
      if (n == Vec3{}) all_normals = false;
    } else if (record == "#shape_polygon") {
      in.integer("a material index");
      const uint64_t k = in.count("a polygon's vertex count", in.remaining() / 2);
      for (uint64_t i = 0; i < k; ++i) {
        const char* at = (in.skip_spaces(), in.position());
        const int64_t v = in.integer("a vertex index");
        if (v < 0 || static_cast<uint64_t>(v) >= soup.points.size())
          in.fail_at(at, "vertex index " + std::to_string(v) + " is out of range (" +
                             std::to_string(soup.points.size()) + " vertices defined so far)");
        soup.face_vertices.push_back(static_cast<uint32_t>(v));
      }
      soup.close_face();
    }
    in.skip_line();
  }
  if (all_normals && !normals.empty()) soup.normals = std::move(normals);
  return soup;
}

OutputBuffer format_ray(const Mesh& mesh, RealNotation notation) {
  OutputBuffer out(mesh.num_vertices() * 80 + mesh.num_faces() * 40, notation);
  const bool normals = mesh.has_normals();
  out << "#vertex_num ";
  out.integer(mesh.num_vertices()) << '\n';
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    out << "#vertex ";
    out.point(mesh.position(v)) << ' ';
    if (normals)
      out.point(mesh.attributes().normals[v]);
    else
      out << "0 0 0";
    out << " 0 0\n";
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    out << "#shape_polygon 0 ";
    out.integer(mesh.face_degree(f));
    mesh.for_each_face_halfedge(f, [&](Index h) {
      out << ' ';
      out.integer(mesh.to_vertex(h));
    });
    out << '\n';
  }
  return out;
}

}  // namespace meshpro
