// STL, ascii and binary. STL has no shared vertices: every triangle lists its three points, and the
// mesh builder welds exactly equal points. Written as binary STL: polygons are fanned into
// triangles and coordinates stored as the nearest 32-bit float.
#include <cmath>
#include <cstring>
#include <string>

#include "approx/io/mesh_io.h"
#include "approx/io/output_buffer.h"
#include "approx/io/text_scanner.h"

namespace meshpro {

namespace {
constexpr size_t kBinaryHeader = 84;
constexpr size_t kBinaryTriangle = 50;

float read_float_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  const uint32_t u = uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
uint32_t read_u32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
}
bool looks_ascii(std::string_view data) {
  size_t i = 0;
  while (i < data.size() && TextScanner::is_space(data[i])) ++i;
  return data.substr(i, 5) == "solid";
}

PolygonSoup parse_binary_stl(std::string_view data, const std::string& name) {
  const uint32_t n = read_u32_le(data.data() + 80);
  PolygonSoup soup;
  soup.points.resize(3 * size_t{n});
  soup.face_vertices.resize(3 * size_t{n});
  soup.face_offsets.resize(size_t{n} + 1);
  const char* p = data.data() + kBinaryHeader;
  for (uint32_t t = 0; t < n; ++t, p += kBinaryTriangle) {
    for (int k = 0; k < 3; ++k) {
      const char* q = p + 12 + 12 * k;
      const Vec3 v{read_float_le(q), read_float_le(q + 4), read_float_le(q + 8)};
      if (!is_finite(v)) throw InputError(name + ": triangle " + std::to_string(t) + " has a non-finite coordinate");
      soup.points[3 * size_t{t} + k] = v;
      soup.face_vertices[3 * size_t{t} + k] = static_cast<uint32_t>(3 * t + k);
    }
    soup.face_offsets[t + 1] = 3 * (t + 1);
  }
  return soup;
}

PolygonSoup parse_ascii_stl(std::string_view data, const std::string& name) {
  TextScanner in(data, name);
  PolygonSoup soup;
  in.skip_blank_lines_and_comments();
  in.token();  // "solid"
  in.skip_line();
  bool in_loop = false;
  size_t loop_start = 0;
  while (true) {
    in.skip_blank_lines_and_comments();
    if (in.at_end()) break;
    const char* at = in.position();
    const std::string_view word = in.token();
    if (word == "vertex") {
      if (!in_loop) in.fail_at(at, "a vertex outside an 'outer loop'");
      soup.face_vertices.push_back(static_cast<uint32_t>(soup.points.size()));
      soup.points.push_back(in.point("a vertex coordinate"));
    } else if (word == "outer") {
      if (in_loop) in.fail_at(at, "'outer loop' inside another loop");
      in_loop = true;
      loop_start = soup.face_vertices.size();
    } else if (word == "endloop") {
      if (!in_loop) in.fail_at(at, "'endloop' without 'outer loop'");
      in_loop = false;
      if (soup.face_vertices.size() == loop_start) in.fail_at(at, "a facet without vertices");
      soup.close_face();
    } else if (word == "facet" || word == "endfacet" || word == "endsolid" || word == "solid") {
      // structure only
    } else {
      in.fail_at(at, describe_token("an STL keyword (facet, outer loop, vertex, endloop, endfacet)", word));
    }
    in.skip_line();
  }
  if (in_loop) in.fail("the file ends inside a facet");
  return soup;
}
}  // namespace

PolygonSoup parse_stl(std::string_view data, const std::string& name) {
  if (data.size() >= kBinaryHeader) {
    const uint64_t n = read_u32_le(data.data() + 80);
    if (kBinaryHeader + n * kBinaryTriangle == data.size()) return parse_binary_stl(data, name);
    if (!looks_ascii(data))
      throw InputError(name + ": binary STL declares " + std::to_string(n) + " triangles (" +
                       std::to_string(kBinaryHeader + n * kBinaryTriangle) + " bytes) but the file has " +
                       std::to_string(data.size()) + " bytes");
  }
  if (!looks_ascii(data)) throw InputError(name + ": not an STL file (too short for binary, no 'solid' for ascii)");
  return parse_ascii_stl(data, name);
}

OutputBuffer format_stl(const Mesh& mesh) {
  size_t triangles = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f) triangles += mesh.face_degree(f) - 2;
  OutputBuffer out(kBinaryHeader + triangles * kBinaryTriangle);
  std::string header = "binary STL written by meshpro";
  header.resize(80, ' ');
  out << header;
  out.binary(static_cast<uint32_t>(triangles));
  auto point = [&](const Vec3& p) {
    out.binary(static_cast<float>(p.x)).binary(static_cast<float>(p.y)).binary(static_cast<float>(p.z));
  };
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    mesh.for_each_fan_triangle(f, [&](Index ia, Index ib, Index ic) {
      const Vec3 &a = mesh.position(ia), &b = mesh.position(ib), &c = mesh.position(ic);
      point(normalized(cross(b - a, c - a)));
      point(a), point(b), point(c);
      out.binary(uint16_t{0});
    });
  }
  return out;
}

}  // namespace meshpro
