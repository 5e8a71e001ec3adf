#include "approx/io/mesh_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "approx/common/errors.h"
#include "approx/io/file_access.h"

namespace meshpro {

namespace {
std::string lowercase_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool format_from_extension(const std::string& ext, MeshFormat& format) {
  if (ext == "off")
    format = MeshFormat::Off;
  else if (ext == "ray")
    format = MeshFormat::Ray;
  else if (ext == "obj")
    format = MeshFormat::Obj;
  else if (ext == "ply")
    format = MeshFormat::Ply;
  else if (ext == "stl")
    format = MeshFormat::Stl;
  else if (ext == "png" || ext == "jpg" || ext == "jpeg" || ext == "ppm")
    format = MeshFormat::Image;
  else
    return false;
  return true;
}
const char* kKnownExtensions = ".off, .ray, .obj, .ply, .stl";
}  // namespace

MeshFormat format_for_reading(const std::string& path) {
  MeshFormat format;
  if (!format_from_extension(lowercase_extension(path), format))
    throw InputError(path + ": unknown mesh file extension (expected " + std::string(kKnownExtensions) +
                     ", or an image .png/.jpg/.ppm)");
  return format;
}

MeshFormat format_for_writing(const std::string& path) {
  if (path == "-") return MeshFormat::Off;
  MeshFormat format;
  const bool known = format_from_extension(lowercase_extension(path), format);
  // A device or pipe without a mesh extension (/dev/null, a FIFO) gets OFF, like standard output.
  struct stat st;
  if (!known && ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return MeshFormat::Off;
  if (!known || format == MeshFormat::Image)
    throw OutputError(path + ": cannot write this extension (expected " + std::string(kKnownExtensions) +
                      ", or - for OFF on standard output)");
  return format;
}

PolygonSoup read_soup(const std::string& path) {
  const MeshFormat format = format_for_reading(path);
  const FileContents file(path);
  const std::string_view data = file.view();
  switch (format) {
    case MeshFormat::Off:
      return parse_off(data, path);
    case MeshFormat::Ray:
      return parse_ray(data, path);
    case MeshFormat::Obj:
      return parse_obj(data, path);
    case MeshFormat::Ply:
      return parse_ply(data, path);
    case MeshFormat::Stl:
      return parse_stl(data, path);
    case MeshFormat::Image:
      return parse_height_field(data, path);
  }
  throw InputError(path + ": unknown format");
}

Mesh read_mesh(const std::string& path, BuildReport* report) { return build_file_mesh(read_soup(path), path, report); }

Mesh build_file_mesh(const PolygonSoup& soup, const std::string& path, BuildReport* report) {
  try {
    return Mesh::from_soup(soup, report);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

OutputBuffer format_mesh(const Mesh& mesh, MeshFormat format, RealNotation notation) {
  switch (format) {
    case MeshFormat::Off:
      return format_off(mesh, notation);
    case MeshFormat::Ray:
      return format_ray(mesh, notation);
    case MeshFormat::Obj:
      return format_obj(mesh, notation);
    case MeshFormat::Ply:
      return format_ply(mesh);
    case MeshFormat::Stl:
      return format_stl(mesh);
    case MeshFormat::Image:
      break;
  }
  throw OutputError("images cannot be written as meshes");
}

void write_mesh(const Mesh& mesh, const std::string& path, RealNotation notation) {
  const MeshFormat format = format_for_writing(path);
  const OutputBuffer content = format_mesh(mesh, format, notation);
  if (path == "-") {
    if (!write_all(STDOUT_FILENO, content.pieces()))
      throw OutputError(std::string("standard output: write failed: ") + std::strerror(errno));
    return;
  }
  write_file_atomically(path, content.pieces());
}

}  // namespace meshpro
