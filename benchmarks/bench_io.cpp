// Reading, writing and building meshes: meshpro against CGAL and OpenMesh on the same files.
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <sys/stat.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <iostream>

#include "approx/io/file_access.h"
#include "approx/io/mesh_io.h"
#include "harness.h"
#include "inputs.h"
#include "peers.h"

using namespace meshpro;
using namespace meshpro::bench;

namespace {

const char* kFormats[] = {"off", "ply", "obj", "stl"};

size_t file_bytes(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<size_t>(st.st_size) : 0;
}

OpenMesh::IO::Options openmesh_write_options(const std::string& ext) {
  OpenMesh::IO::Options o;
  if (ext == "ply" || ext == "stl") o += OpenMesh::IO::Options::Binary;
  return o;
}

void bench_formats(const Options& options, const Input& input) {
  const size_t faces = input.faces;
  for (const std::string ext : kFormats) {
    const std::string path = options.work_dir + "/" + input.name + "." + ext;
    write_mesh(read_mesh(input.ply), path);
    const std::string out_path = options.work_dir + "/" + input.name + ".out." + ext;
    const std::string upper = std::string(ext == "off" ? "OFF" : ext == "ply" ? "PLY" : ext == "obj" ? "OBJ" : "STL");

    measure(options, "read " + upper, input.name, faces, "meshpro", [&] {
      const double t0 = now();
      const Mesh m = read_mesh(path);
      return Sample{seconds_since(t0), m.num_faces(), -1, file_bytes(path)};
    });
    // The floor for any reader: the file mapped and every byte looked at once (lines counted).
    measure(options, "read " + upper, input.name, faces, "file scan (the limit)", [&] {
      const double t0 = now();
      const FileContents file(path);
      const std::string_view bytes = file.view();
      const size_t lines = static_cast<size_t>(std::count(bytes.begin(), bytes.end(), '\n'));
      return Sample{seconds_since(t0), lines, -1, bytes.size()};
    });
    measure(options, "read " + upper, input.name, faces, "CGAL", [&] {
      CgalMesh m;
      const double t0 = now();
      if (!CGAL::IO::read_polygon_mesh(path, m)) throw std::runtime_error("CGAL could not read " + path);
      return Sample{seconds_since(t0), m.number_of_faces(), -1, file_bytes(path)};
    });
    measure(options, "read " + upper, input.name, faces, "OpenMesh", [&] {
      OpenMeshPoly m;
      const double t0 = now();
      if (!OpenMesh::IO::read_mesh(m, path)) throw std::runtime_error("OpenMesh could not read " + path);
      return Sample{seconds_since(t0), m.n_faces(), -1, file_bytes(path)};
    });

    measure(options, "write " + upper, input.name, faces, "meshpro", [&] {
      const Mesh m = read_mesh(path);
      const double t0 = now();
      write_mesh(m, out_path);
      return Sample{seconds_since(t0), faces};
    });
    measure(options, "write " + upper, input.name, faces, "CGAL", [&] {
      CgalMesh m;
      CGAL::IO::read_polygon_mesh(path, m);
      const double t0 = now();
      if (!CGAL::IO::write_polygon_mesh(out_path, m, CGAL::parameters::stream_precision(17)))
        throw std::runtime_error("CGAL could not write " + out_path);
      return Sample{seconds_since(t0), m.number_of_faces()};
    });
    measure(options, "write " + upper, input.name, faces, "OpenMesh", [&] {
      OpenMeshPoly m;
      OpenMesh::IO::read_mesh(m, path);
      const double t0 = now();
      if (!OpenMesh::IO::write_mesh(m, out_path, openmesh_write_options(ext), 17))
        throw std::runtime_error("OpenMesh could not write " + out_path);
      return Sample{seconds_since(t0), m.n_faces()};
    });
  }
}

// The halfedge structure from a polygon soup, without any file IO.
void bench_build(const Options& options, const Input& input) {
  const size_t faces = input.faces;
  measure(options, "build from soup", input.name, faces, "meshpro", [&] {
    const PolygonSoup soup = read_soup(input.ply);
    const double t0 = now();
    const Mesh m = Mesh::from_soup(soup);
    return Sample{seconds_since(t0), m.num_faces()};
  });
  measure(options, "build from soup", input.name, faces, "CGAL", [&] {
    const PolygonSoup soup = read_soup(input.ply);
    std::vector<CgalKernel::Point_3> points;
    for (const Vec3& p : soup.points) points.emplace_back(p.x, p.y, p.z);
    std::vector<std::vector<size_t>> polygons(faces);
    for (size_t f = 0; f < faces; ++f)
      polygons[f].assign(soup.face_vertices.begin() + soup.face_offsets[f],
                         soup.face_vertices.begin() + soup.face_offsets[f + 1]);
    CgalMesh m;
    const double t0 = now();
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
  measure(options, "build from soup", input.name, faces, "OpenMesh", [&] {
    const PolygonSoup soup = read_soup(input.ply);
    OpenMeshPoly m;
    const double t0 = now();
    std::vector<OpenMeshPoly::VertexHandle> vh;
    vh.reserve(soup.points.size());
    for (const Vec3& p : soup.points) vh.push_back(m.add_vertex(OpenMeshPoly::Point(p.x, p.y, p.z)));
    std::vector<OpenMeshPoly::VertexHandle> face;
    for (size_t f = 0; f < faces; ++f) {
      face.clear();
      for (uint32_t i = soup.face_offsets[f]; i < soup.face_offsets[f + 1]; ++i)
        face.push_back(vh[soup.face_vertices[i]]);
      m.add_face(face);
    }
    return Sample{seconds_since(t0), m.n_faces()};
  });
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  std::cout << "bench_io: " << (options.quick ? "quick" : "full") << " mode, " << options.repetitions
            << " repetitions\n";
  for (const Input& input : standard_inputs(options)) {
    bench_build(options, input);
    bench_formats(options, input);
  }
  return 0;
}
