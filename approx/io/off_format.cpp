// OFF (Object File Format), with the original COS 426 reader's leniency: '#' comments, blank
// lines, the keyword and the counts on one line or two, COFF/NOFF/STOFF variants (extra vertex
// fields are read or skipped), trailing face colours ignored, CRLF line ends.
#include <algorithm>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "approx/io/mesh_io.h"
#include "approx/io/output_buffer.h"
#include "approx/io/text_scanner.h"

namespace meshpro {

namespace {
// The smallest bytes a vertex line ("0 0 0\n") and a face line ("3 0 0 0\n") can take:
// a header whose counts need more bytes than the file has is rejected before allocating.
constexpr uint64_t kMinVertexBytes = 6;
constexpr uint64_t kMinFaceBytes = 2;

// Files from this size on are parsed on two threads.
constexpr size_t kParallelParseBytes = size_t{4} << 20;

// One vertex line: the point, its normal for NOFF, and whatever follows (colours, texture
// coordinates).
void read_vertex(TextScanner& in, PolygonSoup& soup, uint64_t i, bool has_normals) {
  soup.points[i] = in.point("a vertex coordinate");
  if (has_normals) soup.normals[i] = in.point("a vertex normal component");
  in.skip_line();
}

// One face line: its vertex count and indices (appended to `corners`); a colour may follow.
void read_face(TextScanner& in, uint64_t nv, std::vector<uint32_t>& corners) {
  const uint64_t n = in.count("a face's vertex count", in.remaining() / 2);
  for (uint64_t k = 0; k < n; ++k) {
    const char* at = (in.skip_spaces(), in.position());
    const int64_t v = in.integer("a vertex index");
    if (v < 0 || static_cast<uint64_t>(v) >= nv)
      in.fail_at(at, "vertex index " + std::to_string(v) + " is out of range (the file has " + std::to_string(nv) +
                         " vertices)");
    corners.push_back(static_cast<uint32_t>(v));
  }
  in.skip_line();
}

// Whether a line holds a record (a vertex or a face), not only spaces or a comment.
bool is_record(const char* line, const char* end) {
  while (line < end && (*line == ' ' || *line == '\t' || *line == '\r' || *line == '\f' || *line == '\v')) ++line;
  return line < end && *line != '\n' && *line != '#';
}

// The records after the header on two threads, each reading the lines of its half of the bytes:
// a first pass counts each half's records, so that each knows which vertex or face it starts at.
// Returns false, leaving `soup` to the caller, when anything is not as the header says or a
// record does not read: the sequential pass then reads the file and names the first defect, with
// its line.
bool parse_records_in_parallel(std::string_view records, const std::string& name, uint64_t nv, uint64_t nf,
                               bool has_normals, PolygonSoup& soup) {
  const char* begin = records.data();
  const char* end = begin + records.size();
  const char* middle = begin + records.size() / 2;
  while (middle < end && *middle != '\n') ++middle;
  if (middle < end) ++middle;
  const char* bounds[3] = {begin, middle, end};
  uint64_t counts[2] = {0, 0};
  auto count_records = [&](int half) {
    for (const char* line = bounds[half]; line < bounds[half + 1];) {
      const char* next =
          static_cast<const char*>(std::memchr(line, '\n', static_cast<size_t>(bounds[half + 1] - line)));
      next = next ? next + 1 : bounds[half + 1];
      if (is_record(line, next)) ++counts[half];
      line = next;
    }
  };
  {
    std::thread other(count_records, 1);
    count_records(0);
    other.join();
  }
  if (counts[0] + counts[1] < nv + nf) return false;
  soup.points.resize(nv);
  if (has_normals) soup.normals.resize(nv);
  struct Faces {
    std::vector<uint32_t> sizes, corners;
  };
  Faces faces[2];
  bool ok[2] = {true, true};
  auto parse_half = [&](int half) {
    try {
      const std::string_view bytes(bounds[half], static_cast<size_t>(bounds[half + 1] - bounds[half]));
      TextScanner in(bytes, name);
      const uint64_t first = half == 0 ? 0 : counts[0];
      const uint64_t last = std::min(first + counts[half], nv + nf);
      Faces& mine = faces[half];
      if (last > nv) {
        mine.sizes.reserve(last - std::max(first, nv));
        mine.corners.reserve(3 * (last - std::max(first, nv)));
      }
      for (uint64_t r = first; r < last; ++r) {
        in.skip_blank_lines_and_comments();
        if (r < nv) {
          read_vertex(in, soup, r, has_normals);
        } else {
          const size_t before = mine.corners.size();
          read_face(in, nv, mine.corners);
          mine.sizes.push_back(static_cast<uint32_t>(mine.corners.size() - before));
        }
      }
    } catch (const InputError&) {
      ok[half] = false;
    }
  };
  {
    std::thread other(parse_half, 1);
    parse_half(0);
    other.join();
  }
  if (!ok[0] || !ok[1]) return false;
  soup.face_offsets.reserve(nf + 1);
  for (const Faces& half : faces)
    for (uint32_t size : half.sizes) soup.face_offsets.push_back(soup.face_offsets.back() + size);
  if (faces[0].corners.empty()) {
    soup.face_vertices = std::move(faces[1].corners);  // the usual split, inside the vertices: no copy
  } else {
    soup.face_vertices = std::move(faces[0].corners);
    soup.face_vertices.insert(soup.face_vertices.end(), faces[1].corners.begin(), faces[1].corners.end());
  }
  return true;
}
}  // namespace

PolygonSoup parse_off(std::string_view data, const std::string& name, bool* read_in_parallel) {
  if (read_in_parallel) *read_in_parallel = false;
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

  const char* records = in.position();
  if (data.size() >= kParallelParseBytes) {
    PolygonSoup soup;
    if (parse_records_in_parallel(std::string_view(records, static_cast<size_t>(data.data() + data.size() - records)),
                                  name, nv, nf, has_normals, soup)) {
      if (read_in_parallel) *read_in_parallel = true;
      return soup;
    }
  }
  // One pass in order; also the pass that names the first defect of a file the parallel pass
  // could not read.
  PolygonSoup soup;
  soup.points.resize(nv);
  if (has_normals) soup.normals.resize(nv);
  for (uint64_t i = 0; i < nv; ++i) {
    in.skip_blank_lines_and_comments();
    if (in.at_end())
      in.fail("the header declares " + std::to_string(nv) + " vertices but the file ends after " + std::to_string(i));
    read_vertex(in, soup, i, has_normals);
  }
  soup.face_offsets.reserve(nf + 1);
  soup.face_vertices.reserve(3 * nf);
  for (uint64_t f = 0; f < nf; ++f) {
    in.skip_blank_lines_and_comments();
    if (in.at_end())
      in.fail("the header declares " + std::to_string(nf) + " faces but the file ends after " + std::to_string(f));
    read_face(in, nv, soup.face_vertices);
    soup.close_face();
  }
  return soup;
}

OutputBuffer format_off(const Mesh& mesh, RealNotation notation) {
  OutputBuffer out(mesh.num_vertices() * 40 + mesh.num_faces() * 24 + 64, notation);
  const bool normals = mesh.has_normals();
  out << (normals ? "NOFF\n" : "OFF\n");
  out.integer(mesh.num_vertices()) << ' ';
  out.integer(mesh.num_faces()) << ' ';
  out.integer(mesh.num_edges()) << '\n';
  out.items_in_parallel(mesh.num_vertices(), normals ? 80 : 40, [&](OutputBuffer& o, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      o.point(mesh.position(static_cast<Index>(v)));
      if (normals) o << ' ', o.point(mesh.attributes().normals[v]);
      o << '\n';
    }
  });
  out.items_in_parallel(mesh.num_faces(), 24, [&](OutputBuffer& o, size_t begin, size_t end) {
    for (size_t f = begin; f < end; ++f) {
      o.integer(mesh.face_degree(static_cast<Index>(f)));
      mesh.for_each_face_halfedge(static_cast<Index>(f), [&](Index h) {
        o << ' ';
        o.integer(mesh.to_vertex(h));
      });
      o << '\n';
    }
  });
  return out;
}

}  // namespace meshpro
