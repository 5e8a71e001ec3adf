// Wavefront OBJ: v, vn and f records (v, v/vt, v/vt/vn, v//vn tokens, negative indices relative
// to the end, polygons); everything we do not use (vt, g, o, s, usemtl, mtllib, l, p) is skipped.
#include <string>

#include "approx/io/mesh_io.h"
#include "approx/io/output_buffer.h"
#include "approx/io/text_scanner.h"

namespace meshpro {

namespace {
// Resolves a 1-based or negative OBJ index against `count` elements read so far.
int64_t resolve_index(TextScanner& in, const char* at, int64_t raw, size_t count, const char* what) {
  const int64_t index = raw > 0 ? raw - 1 : static_cast<int64_t>(count) + raw;
  if (raw == 0 || index < 0 || index >= static_cast<int64_t>(count))
    in.fail_at(at, std::string(what) + " index " + std::to_string(raw) + " is out of range (" + std::to_string(count) +
                       " defined so far)");
  return index;
}
}  // namespace

PolygonSoup parse_obj(std::string_view data, const std::string& name) {
  TextScanner in(data, name);
  PolygonSoup soup;
  std::vector<Vec3> file_normals;
  // The normal each vertex gets from the faces that use it; kept only if every vertex gets one.
  std::vector<int64_t> vertex_normal;
  bool normals_consistent = true;
  int64_t undefined_normal = 0;  // the first normal index cited before or without its vn record
  size_t undefined_normal_line = 0;
  while (true) {
    in.skip_blank_lines_and_comments();
    if (in.at_end()) break;
    const std::string_view record = in.token();
    if (record == "v") {
      soup.points.push_back(in.point("a vertex coordinate"));
    } else if (record == "vn") {
      file_normals.push_back(in.point("a normal component"));
    } else if (record == "f") {
      vertex_normal.resize(soup.points.size(), -1);
      while (true) {
        in.skip_spaces();
        if (in.starts_with("\\\n")) {
          in.advance(2);
          continue;
        }  // a line continued with '\'
        if (in.starts_with("\\\r\n")) {
          in.advance(3);
          continue;
        }
        if (in.at_end_of_line()) break;
        const char* at = in.position();
        const int64_t v = resolve_index(in, at, in.integer("a vertex index"), soup.points.size(), "vertex");
        int64_t n = -1;
        if (in.starts_with("/")) {
          in.advance(1);
          if (!in.at_end() && !in.starts_with("/") && !TextScanner::is_space(*in.position()))
            in.integer("a texture index");  // not used
          if (in.starts_with("/")) {
            in.advance(1);
            const int64_t raw = in.integer("a normal index");
            // A normal the file never defines costs the normals, not the geometry (as in Blender).
            const int64_t index = raw > 0 ? raw - 1 : static_cast<int64_t>(file_normals.size()) + raw;
            if (raw == 0 || index < 0 || index >= static_cast<int64_t>(file_normals.size())) {
              if (!undefined_normal) undefined_normal = raw, undefined_normal_line = in.line_of(at);
            } else {
              n = index;
            }
          }
        }
        if (!in.at_end() && !TextScanner::is_space(*in.position()))
          in.fail(describe_token("a face vertex such as 3, 3/1, 3//2 or 3/1/2", in.token()));
        if (n < 0)
          normals_consistent = false;
        else if (vertex_normal[v] < 0)
          vertex_normal[v] = n;
        else if (vertex_normal[v] != n && !(file_normals[vertex_normal[v]] == file_normals[n]))
          normals_consistent = false;
        soup.face_vertices.push_back(static_cast<uint32_t>(v));
      }
      soup.close_face();
    }
    in.skip_line();
  }
  vertex_normal.resize(soup.points.size(), -1);
  if (undefined_normal) {
    normals_consistent = false;
    soup.reading_notes.push_back(name + ":" + std::to_string(undefined_normal_line) + ": a face cites normal index " +
                                 std::to_string(undefined_normal) + ", which the file does not define (" +
                                 std::to_string(file_normals.size()) +
                                 " normals before it): the faces are kept and the file's normals dropped");
  }
  if (normals_consistent && !file_normals.empty() && !soup.points.empty()) {
    soup.normals.resize(soup.points.size());
    for (size_t v = 0; v < soup.points.size(); ++v) {
      if (vertex_normal[v] < 0) {
        soup.normals.clear();
        break;
      }
      soup.normals[v] = file_normals[vertex_normal[v]];
    }
  }
  return soup;
}

OutputBuffer format_obj(const Mesh& mesh, RealNotation notation) {
  OutputBuffer out(mesh.num_vertices() * 70 + mesh.num_faces() * 40, notation);
  const bool normals = mesh.has_normals();
  out.items_in_parallel(mesh.num_vertices(), 70, [&](OutputBuffer& o, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) o << "v ", o.point(mesh.position(static_cast<Index>(v))) << '\n';
  });
  if (normals)
    out.items_in_parallel(mesh.num_vertices(), 70, [&](OutputBuffer& o, size_t begin, size_t end) {
      for (size_t v = begin; v < end; ++v) o << "vn ", o.point(mesh.attributes().normals[v]) << '\n';
    });
  out.items_in_parallel(mesh.num_faces(), normals ? 60 : 30, [&](OutputBuffer& o, size_t begin, size_t end) {
    for (size_t f = begin; f < end; ++f) {
      o << 'f';
      mesh.for_each_face_halfedge(static_cast<Index>(f), [&](Index h) {
        const uint64_t i = mesh.to_vertex(h) + 1;
        o << ' ';
        o.integer(i);
        if (normals) o << "//", o.integer(i);
      });
      o << '\n';
    }
  });
  return out;
}

}  // namespace meshpro
