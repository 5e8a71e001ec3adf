// OFF (Object File Format), with the original COS 426 reader's leniency: '#' comments, blank
// lines, the keyword and the counts on one line or two, COFF/NOFF/STOFF variants (extra vertex
// fields are read or skipped), trailing face colours ignored, CRLF line ends.
#include <string>

#include "approx/io/mesh_io.h"
#include "approx/io/output_buffer.h"
#include "approx/io/text_scanner.h"

namespace meshpro {

namespace {
// The smallest bytes a vertex line ("0 0 0\n") and a face line ("3 0 0 0\n") can take:
// a header whose counts need more bytes than the file has is rejected before allocating.
constexpr uint64_t kMinVertexBytes = 6;
constexpr uint64_t kMinFaceBytes = 2;
}  // namespace

PolygonSoup parse_off(std::string_view data, const std::string& name) {
  TextScanner in(data, name);
  in.skip_blank_lines_and_comments();
  if (in.at_end()) in.fail("empty file: expected an OFF header");
  bool has_normals = false;
  const char* keyword_at = in.position();
  const std::string_view keyword = in.token();
  const bool is_off = keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF";
  if (!is_off && (keyword[0] < '0' || keyword[0] > '9'))
    in.fail_at(keyword_at, describe_token("the OFF keyword or the vertex count", keyword));
  if (!is_off) in.seek(keyword_at);  // no keyword: the counts come first
  if (is_off) {
    std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    // Texture coordinates and colours follow the point and are skipped with the rest of the line.
    if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    if (!prefix.empty() && prefix[0] == 'C') prefix.remove_prefix(1);
    if (!prefix.empty() && prefix[0] == 'N') {
      has_normals = true;
      prefix.remove_prefix(1);
    }
    if (!prefix.empty())
      in.fail_at(keyword_at,
                 "unsupported OFF variant '" + std::string(keyword) + "' (only 3D ST/C/N variants are read)");
    if (in.at_end_of_line()) {
      in.skip_blank_lines_and_comments();
    } else if (in.starts_with("BINARY")) {
      in.fail_at(keyword_at, "binary OFF is not supported");
    }
  }
  const uint64_t nv = in.count("vertex count", in.remaining() / kMinVertexBytes);
  const uint64_t nf = in.count("face count", in.remaining() / kMinFaceBytes);
  if (!in.at_end_of_line()) in.integer("edge count");
  in.skip_line();

  PolygonSoup soup;
  soup.points.resize(nv);
  if (has_normals) soup.normals.resize(nv);
  for (uint64_t i = 0; i < nv; ++i) {
    in.skip_blank_lines_and_comments();
    if (in.at_end())
      in.fail("the header declares " + std::to_string(nv) + " vertices but the file ends after " + std::to_string(i));
    soup.points[i] = in.point("a vertex coordinate");
    if (has_normals) soup.normals[i] = in.point("a vertex normal component");
    in.skip_line();  // colours, texture coordinates and anything else after the point
  }
  soup.face_offsets.reserve(nf + 1);
  soup.face_vertices.reserve(3 * nf);
  for (uint64_t f = 0; f < nf; ++f) {
    in.skip_blank_lines_and_comments();
    if (in.at_end())
      in.fail("the header declares " + std::to_string(nf) + " faces but the file ends after " + std::to_string(f));
    const uint64_t n = in.count("a face's vertex count", in.remaining() / 2);
    for (uint64_t k = 0; k < n; ++k) {
      const char* at = (in.skip_spaces(), in.position());
      const int64_t v = in.integer("a vertex index");
      if (v < 0 || static_cast<uint64_t>(v) >= nv)
        in.fail_at(at, "vertex index " + std::to_string(v) + " is out of range (the file has " + std::to_string(nv) +
                           " vertices)");
      soup.face_vertices.push_back(static_cast<uint32_t>(v));
    }
    soup.close_face();
    in.skip_line();  // a colour may follow the indices
  }
  return soup;
}

std::string format_off(const Mesh& mesh) {
  OutputBuffer out(mesh.num_vertices() * 40 + mesh.num_faces() * 24 + 64);
  const bool normals = mesh.has_normals();
  out << (normals ? "NOFF\n" : "OFF\n");
  out.integer(mesh.num_vertices()) << ' ';
  out.integer(mesh.num_faces()) << ' ';
  out.integer(mesh.num_edges()) << '\n';
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    out.point(mesh.position(v));
    if (normals) out << ' ', out.point(mesh.attributes().normals[v]);
    out << '\n';
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    out.integer(mesh.face_degree(f));
    mesh.for_each_face_halfedge(f, [&](Index h) {
      out << ' ';
      out.integer(mesh.to_vertex(h));
    });
    out << '\n';
  }
  return out.take();
}

}  // namespace meshpro
