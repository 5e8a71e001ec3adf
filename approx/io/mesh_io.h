#pragma once
// Mesh file formats, chosen by extension (case-insensitive): .off .ray .obj .ply .stl, and
// images (.png .jpg .jpeg .ppm) read as height fields. "-" as an output path writes OFF to stdout.
//
// Readers throw InputError naming the file, the line (or element) and what is wrong.
// Writers emit coordinates that read back bit-identical (STL stores 32-bit floats: the nearest
// float) and write through a temporary beside the target that is renamed into place.
#include <string>
#include <string_view>

#include "approx/io/output_buffer.h"
#include "approx/mesh/mesh.h"
#include "approx/mesh/polygon_soup.h"

namespace meshpro {

enum class MeshFormat { Off, Ray, Obj, Ply, Stl, Image };

// Format from the extension; throws InputError (for reading) naming an unknown extension.
MeshFormat format_for_reading(const std::string& path);
// Format from the extension; throws OutputError for an extension we cannot write.
MeshFormat format_for_writing(const std::string& path);

PolygonSoup read_soup(const std::string& path);
Mesh read_mesh(const std::string& path, BuildReport* report = nullptr);
// Builds the mesh of a soup read from `path`; the builder's errors are prefixed with the path.
Mesh build_file_mesh(const PolygonSoup& soup, const std::string& path, BuildReport* report = nullptr);

// Parsers on an in-memory file; `name` is used in error messages. Exposed for tests and fuzzers.
// OFF files of 4 MB and more are read on two threads; `read_in_parallel` says whether that pass
// read this one (the in-order pass reads what it could not, and names the first defect).
PolygonSoup parse_off(std::string_view data, const std::string& name, bool* read_in_parallel = nullptr);
PolygonSoup parse_ray(std::string_view data, const std::string& name);
PolygonSoup parse_obj(std::string_view data, const std::string& name);
PolygonSoup parse_ply(std::string_view data, const std::string& name);
PolygonSoup parse_stl(std::string_view data, const std::string& name);
PolygonSoup parse_height_field(std::string_view data, const std::string& name);

// Serializers into memory, in the format's canonical form (PLY: binary little-endian doubles).
OutputBuffer format_off(const Mesh& mesh, RealNotation notation = RealNotation::ShortestDecimal);
OutputBuffer format_ray(const Mesh& mesh, RealNotation notation = RealNotation::ShortestDecimal);
OutputBuffer format_obj(const Mesh& mesh, RealNotation notation = RealNotation::ShortestDecimal);
OutputBuffer format_ply(const Mesh& mesh);
OutputBuffer format_stl(const Mesh& mesh);
OutputBuffer format_mesh(const Mesh& mesh, MeshFormat format, RealNotation notation = RealNotation::ShortestDecimal);

// Writes the mesh to path ("-" = OFF on stdout). Throws OutputError.
void write_mesh(const Mesh& mesh, const std::string& path, RealNotation notation = RealNotation::ShortestDecimal);

}  // namespace meshpro
