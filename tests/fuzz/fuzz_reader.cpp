// libFuzzer target for one mesh reader, chosen at compile time by MESHPRO_FUZZ_FORMAT
// (off, ray, obj, ply, stl, image). Any input must either parse and build into a mesh, or raise
// meshpro::Error: a crash, a sanitizer report, another exception or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh.h"

namespace {
meshpro::PolygonSoup parse(std::string_view data) {
  using namespace meshpro;
  const std::string name = "fuzz";
  const std::string_view format = MESHPRO_FUZZ_FORMAT;
  if (format == "off") return parse_off(data, name);
  if (format == "ray") return parse_ray(data, name);
  if (format == "obj") return parse_obj(data, name);
  if (format == "ply") return parse_ply(data, name);
  if (format == "stl") return parse_stl(data, name);
  return parse_height_field(data, name);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  try {
    const meshpro::PolygonSoup soup = parse(std::string_view(reinterpret_cast<const char*>(bytes), size));
    const meshpro::Mesh mesh = meshpro::Mesh::from_soup(soup);
    (void)mesh.num_faces();
  } catch (const meshpro::Error&) {
    // Refused with a message: the expected outcome for malformed input.
  }
  return 0;
}
