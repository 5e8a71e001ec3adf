// PLY (Stanford polygon file): ascii, binary_little_endian and binary_big_endian. The vertex
// element's x, y, z (and nx, ny, nz when present) and the face element's vertex_indices list are
// read; every other property and element is skipped by its declared type. Written as binary
// little-endian with double coordinates (bit-identical round trip), plus normals and Gaussian
// curvature ("curvature") when the mesh carries them.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "approx/io/mesh_io.h"
#include "approx/io/output_buffer.h"
#include "approx/io/text_scanner.h"

namespace meshpro {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parse_scalar(std::string_view s, Scalar& out) {
  struct Name {
    const char* a;
    const char* b;
    Scalar t;
  };
  static const Name names[] = {{"char", "int8", Scalar::Int8},        {"uchar", "uint8", Scalar::UInt8},
                               {"short", "int16", Scalar::Int16},     {"ushort", "uint16", Scalar::UInt16},
                               {"int", "int32", Scalar::Int32},       {"uint", "uint32", Scalar::UInt32},
                               {"float", "float32", Scalar::Float32}, {"double", "float64", Scalar::Float64}};
  for (const Name& n : names)
    if (s == n.a || s == n.b) {
      out = n.t;
      return true;
    }
  return false;
}

size_t scalar_size(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool is_list = false;
  Scalar count_type = Scalar::UInt8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  bool fixed_size() const {
    for (const Property& p : properties)
      if (p.is_list) return false;
    return true;
  }
  size_t fixed_stride() const {
    size_t s = 0;
    for (const Property& p : properties) s += scalar_size(p.type);
    return s;
  }
};

enum class Encoding { Ascii, LittleEndian, BigEndian };

// Reads binary scalars with bounds checks; every read names the element on failure.
class BinaryReader {
 public:
  BinaryReader(const char* p, const char* end, bool swap, const std::string& name)
      : p_(p), end_(end), swap_(swap), name_(name) {}
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }
  template <class Where>
  double read(Scalar t, const Where& where) {
    const size_t n = scalar_size(t);
    if (remaining() < n) throw InputError(name_ + ": " + where() + ": the file ends early");
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if (swap_)
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Scalar::Int8: {
        int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case Scalar::UInt8:
        return b[0];
      case Scalar::Int16: {
        int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::UInt16: {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::Int32: {
        int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::UInt32: {
        uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::Float32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::Float64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }
  template <class Where>
  void skip(size_t n, const Where& where) {
    if (remaining() < n) throw InputError(name_ + ": " + where() + ": the file ends early");
    p_ += n;
  }

 private:
  const char* p_;
  const char* end_;
  bool swap_;
  const std::string& name_;
};

// ASCII values are whitespace-separated across lines.
class AsciiReader {
 public:
  AsciiReader(std::string_view data, const std::string& name) : in_(data, name) {}
  template <class Where>
  double read(const Where& where) {
    while (!in_.at_end() && TextScanner::is_space(*in_.position())) in_.advance(1);
    if (in_.at_end()) throw InputError(in_.name() + ": " + where() + ": the file ends early");
    return in_.real("a number");
  }
  TextScanner& scanner() { return in_; }

 private:
  TextScanner in_;
};

bool host_is_little_endian() {
  const uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

}  // namespace

PolygonSoup parse_ply(std::string_view data, const std::string& name) {
  TextScanner header(data, name);
  if (!header.starts_with("ply")) header.fail("not a PLY file: it must start with 'ply'");
  header.skip_line();
  Encoding encoding = Encoding::Ascii;
  bool have_format = false;
  std::vector<Element> elements;
  while (true) {
    if (header.at_end()) header.fail("the PLY header has no end_header line");
    const char* line_at = header.position();
    const std::string_view key = header.token();
    if (key == "end_header") {
      header.skip_line();
      break;
    }
    if (key == "format") {
      const std::string_view f = header.token();
      if (f == "ascii")
        encoding = Encoding::Ascii;
      else if (f == "binary_little_endian")
        encoding = Encoding::LittleEndian;
      else if (f == "binary_big_endian")
        encoding = Encoding::BigEndian;
      else
        header.fail_at(line_at, "unknown PLY format '" + std::string(f) + "'");
      have_format = true;
    } else if (key == "element") {
      Element e;
      e.name = std::string(header.token());
      e.count = header.count("an element count", data.size());
      elements.push_back(std::move(e));
    } else if (key == "property") {
      if (elements.empty()) header.fail_at(line_at, "a property before any element");
      Property p;
      std::string_view t = header.token();
      if (t == "list") {
        p.is_list = true;
        if (!parse_scalar(header.token(), p.count_type)) header.fail_at(line_at, "unknown list count type");
        t = header.token();
      }
      if (!parse_scalar(t, p.type)) header.fail_at(line_at, "unknown property type '" + std::string(t) + "'");
      p.name = std::string(header.token());
      if (p.name.empty()) header.fail_at(line_at, "a property without a name");
      elements.back().properties.push_back(std::move(p));
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      header.fail_at(line_at, "unknown PLY header line '" + std::string(key) + "'");
    }
    header.skip_line();
  }
  if (!have_format) throw InputError(name + ": the PLY header has no format line");
  const size_t body_offset = static_cast<size_t>(header.position() - data.data());
  const size_t body_size = data.size() - body_offset;

  // Element counts must fit in the file before anything is allocated.
  for (const Element& e : elements) {
    const uint64_t min_bytes = encoding == Encoding::Ascii ? 2 : (e.fixed_size() ? e.fixed_stride() : 1);
    if (e.count > 0 && min_bytes > 0 && e.count > body_size / min_bytes)
      throw InputError(name + ": element '" + e.name + "' declares " + std::to_string(e.count) +
                       " entries but the file has only " + std::to_string(body_size) + " bytes of data");
  }

  PolygonSoup soup;
  const bool swap = encoding != Encoding::Ascii && (encoding == Encoding::LittleEndian) != host_is_little_endian();
  BinaryReader bin(data.data() + body_offset, data.data() + data.size(), swap, name);
  AsciiReader text(data.substr(body_offset), name);
  auto read_value = [&](Scalar t, const auto& where) {
    return encoding == Encoding::Ascii ? text.read(where) : bin.read(t, where);
  };
  bool have_vertices = false;
  uint64_t num_vertices = 0;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, iface = -1;
    for (size_t i = 0; i < e.properties.size(); ++i) {
      const std::string& n = e.properties[i].name;
      const int k = static_cast<int>(i);
      if (is_vertex && !e.properties[i].is_list) {
        if (n == "x")
          ix = k;
        else if (n == "y")
          iy = k;
        else if (n == "z")
          iz = k;
        else if (n == "nx")
          inx = k;
        else if (n == "ny")
          iny = k;
        else if (n == "nz")
          inz = k;
      }
      if (is_face && e.properties[i].is_list && (n == "vertex_indices" || n == "vertex_index")) iface = k;
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0))
      throw InputError(name + ": the vertex element has no x, y and z properties");
    if (is_face && iface < 0) throw InputError(name + ": the face element has no vertex_indices list");
    const bool normals = is_vertex && inx >= 0 && iny >= 0 && inz >= 0;
    if (is_vertex) {
      have_vertices = true;
      num_vertices = e.count;
      soup.points.resize(e.count);
      if (normals) soup.normals.resize(e.count);
    }
    if (is_face) {
      if (!have_vertices) throw InputError(name + ": the face element comes before the vertex element");
      soup.face_offsets.reserve(e.count + 1);
      soup.face_vertices.reserve(3 * e.count);
    }
    double values[8];
    for (uint64_t i = 0; i < e.count; ++i) {
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        const int ki = static_cast<int>(k);
        auto where = [&] { return e.name + " " + std::to_string(i) + " property " + p.name; };
        if (!p.is_list) {
          const double v = read_value(p.type, where);
          if (is_vertex) {
            int slot = ki == ix ? 0 : ki == iy ? 1 : ki == iz ? 2 : ki == inx ? 3 : ki == iny ? 4 : ki == inz ? 5 : -1;
            if (slot >= 0) {
              if (!std::isfinite(v)) throw InputError(name + ": " + where() + " is not finite");
              values[slot] = v;
            }
          }
          continue;
        }
        const double count = read_value(p.count_type, where);
        if (!(count >= 0) || count != std::floor(count) || count > 1e9)
          throw InputError(name + ": " + where() + ": invalid list count");
        const uint64_t n = static_cast<uint64_t>(count);
        if (encoding != Encoding::Ascii && !(ki == iface)) {
          bin.skip(n * scalar_size(p.type), where);
          continue;
        }
        for (uint64_t j = 0; j < n; ++j) {
          const double v = read_value(p.type, where);
          if (ki != iface) continue;
          if (!(v >= 0) || v != std::floor(v) || v >= static_cast<double>(num_vertices))
            throw InputError(name + ": " + e.name + " " + std::to_string(i) + ": vertex index " +
                             std::to_string(static_cast<long long>(v)) + " is out of range (the file has " +
                             std::to_string(num_vertices) + " vertices)");
          soup.face_vertices.push_back(static_cast<uint32_t>(v));
        }
        if (ki == iface) soup.close_face();
      }
      if (is_vertex) {
        soup.points[i] = {values[0], values[1], values[2]};
        if (normals) soup.normals[i] = {values[3], values[4], values[5]};
      }
    }
  }
  return soup;
}

OutputBuffer format_ply(const Mesh& mesh) {
  const bool normals = mesh.has_normals();
  const bool curvature = mesh.has_curvature();
  size_t max_degree = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f) max_degree = std::max(max_degree, mesh.face_degree(f));
  const bool small_faces = max_degree <= 255;
  OutputBuffer out(256 + mesh.num_vertices() * (24 + (normals ? 24 : 0) + (curvature ? 8 : 0)) +
                   mesh.num_halfedges() * 4 + mesh.num_faces() * 4);
  out << "ply\nformat binary_little_endian 1.0\ncomment written by meshpro\n";
  out << "element vertex ";
  out.integer(mesh.num_vertices()) << "\n";
  out << "property double x\nproperty double y\nproperty double z\n";
  if (normals) out << "property double nx\nproperty double ny\nproperty double nz\n";
  if (curvature) out << "property double curvature\n";
  out << "element face ";
  out.integer(mesh.num_faces()) << "\n";
  out << (small_faces ? "property list uchar int vertex_indices\n" : "property list uint int vertex_indices\n");
  out << "end_header\n";
  for (Index v = 0; v < mesh.num_vertices(); ++v) {
    const Vec3& p = mesh.position(v);
    out.binary(p.x).binary(p.y).binary(p.z);
    if (normals) {
      const Vec3& n = mesh.attributes().normals[v];
      out.binary(n.x).binary(n.y).binary(n.z);
    }
    if (curvature) out.binary(mesh.attributes().curvature[v]);
  }
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const size_t n = mesh.face_degree(f);
    if (small_faces)
      out.binary(static_cast<uint8_t>(n));
    else
      out.binary(static_cast<uint32_t>(n));
    mesh.for_each_face_halfedge(f, [&](Index h) { out.binary(static_cast<int32_t>(mesh.to_vertex(h))); });
  }
  return out;
}

}  // namespace meshpro
