// Baselines for the operations still to come in meshpro (exact booleans, crop, crack and hole
// repair, the voxel path), timed on the peers called directly: CGAL's corefinement with the exact
// and the inexact-constructions kernel, Nef polyhedra, clip, stitch_borders and
// triangulate_refine_and_fair_hole, and OpenVDB's mesh -> level set -> CSG -> mesh. Each
// operation's meshpro rows join these when it lands, so the ratios appear in the same table.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <iostream>

#include "approx/analysis.h"
#include "approx/io.h"
#include "approx/primitives.h"
#include "harness.h"
#include "peers.h"

using namespace meshpro;
using namespace meshpro::bench;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;

template <class TM>
TM as(const Mesh& m) {
  TM c;
  for (const Vec3& p : m.positions()) c.add_vertex(typename TM::Point(p.x, p.y, p.z));
  for (Index f = 0; f < m.num_faces(); ++f) {
    std::vector<typename TM::Vertex_index> face;
    m.for_each_face_halfedge(f, [&](Index h) { face.push_back(typename TM::Vertex_index(m.to_vertex(h))); });
    c.add_face(face);
  }
  return c;
}

struct Pair {
  std::string name;
  int frequency;
};

// Two unit spheres, the second moved by 0.6 along a skew direction: a generic overlap.
Mesh sphere_a(int k) { return geodesic_sphere(k); }
Mesh sphere_b(int k) { return geodesic_sphere(k, 1.0, {0.6, 0.2, 0.1}); }

void bench_union(const Options& options, const Pair& pair) {
  const Mesh a = sphere_a(pair.frequency), b = sphere_b(pair.frequency);
  const size_t faces = a.num_faces() + b.num_faces();
  measure(options, "union (exact kernel)", pair.name, faces, "CGAL", [&] {
    ExactMesh x = as<ExactMesh>(a), y = as<ExactMesh>(b), out;
    const double t0 = now();
    if (!PMP::corefine_and_compute_union(x, y, out)) throw std::runtime_error("union failed");
    return Sample{seconds_since(t0), out.number_of_faces()};
  });
  measure(options, "union (inexact constructions)", pair.name, faces, "CGAL", [&] {
    CgalMesh x = as<CgalMesh>(a), y = as<CgalMesh>(b), out;
    const double t0 = now();
    if (!PMP::corefine_and_compute_union(x, y, out)) throw std::runtime_error("union failed");
    return Sample{seconds_since(t0), out.number_of_faces()};
  });
  if (pair.frequency <= 32) {
    measure(options, "union (Nef polyhedra)", pair.name, faces, "CGAL", [&] {
      ExactMesh x = as<ExactMesh>(a), y = as<ExactMesh>(b);
      const double t0 = now();
      CGAL::Nef_polyhedron_3<ExactKernel> nx(x), ny(y);
      const auto result = nx + ny;
      ExactMesh out;
      CGAL::convert_nef_polyhedron_to_polygon_mesh(result, out);
      return Sample{seconds_since(t0), out.number_of_faces()};
    });
  }
  measure(options, "union (voxel r/128)", pair.name, faces, "OpenVDB", [&] {
    openvdb::initialize();
    const double voxel = 1.0 / 128;
    auto transform = openvdb::math::Transform::createLinearTransform(voxel);
    auto to_vdb = [&](const Mesh& m, std::vector<openvdb::Vec3s>& points, std::vector<openvdb::Vec3I>& triangles) {
      for (const Vec3& p : m.positions()) points.emplace_back(float(p.x), float(p.y), float(p.z));
      for (Index f = 0; f < m.num_faces(); ++f)
        m.for_each_fan_triangle(f, [&](Index i, Index j, Index k) { triangles.emplace_back(i, j, k); });
    };
    std::vector<openvdb::Vec3s> pa, pb;
    std::vector<openvdb::Vec3I> ta, tb;
    std::vector<openvdb::Vec4I> no_quads;
    to_vdb(a, pa, ta);
    to_vdb(b, pb, tb);
    const double t0 = now();
    auto ga = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, pa, ta, no_quads, 3.0f);
    auto gb = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, pb, tb, no_quads, 3.0f);
    openvdb::tools::csgUnion(*ga, *gb);
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*ga, points, triangles, quads, 0.0, 0.0);
    return Sample{seconds_since(t0), triangles.size() + quads.size()};
  });
}

void bench_repairs(const Options& options, const Pair& pair) {
  const Mesh sphere = sphere_a(pair.frequency);
  const size_t faces = sphere.num_faces();
  measure(options, "crop by a plane (clip_volume)", pair.name, faces, "CGAL", [&] {
    CgalMesh m = as<CgalMesh>(sphere);
    const double t0 = now();
    PMP::clip(m, CgalKernel::Plane_3(0, 0.3, 1, -0.1), CGAL::parameters::clip_volume(true));
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
  // The sphere cut along z = 0 into two halves with their own copies of the seam vertices.
  measure(options, "stitch a seam (stitch_borders)", pair.name, faces, "CGAL", [&] {
    std::vector<CgalKernel::Point_3> points;
    for (const Vec3& p : sphere.positions()) points.emplace_back(p.x, p.y, p.z);
    std::vector<size_t> copy(points.size(), size_t(-1));
    std::vector<std::vector<size_t>> polygons;
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      std::vector<size_t> poly;
      const bool lower = face_centroid(sphere, f).z < 0;
      sphere.for_each_face_halfedge(f, [&](Index h) {
        const Index v = sphere.to_vertex(h);
        if (!lower) return poly.push_back(v);
        if (copy[v] == size_t(-1)) copy[v] = points.size(), points.push_back(points[v]);
        poly.push_back(copy[v]);
      });
      polygons.push_back(poly);
    }
    CgalMesh m;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
    const double t0 = now();
    PMP::stitch_borders(m);
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
  measure(options, "fill a hole (triangulate_refine_and_fair_hole)", pair.name, faces, "CGAL", [&] {
    PolygonSoup soup;
    soup.points = sphere.positions();
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      if (face_centroid(sphere, f).z > 0.8) continue;  // a cap-shaped hole
      sphere.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(sphere.to_vertex(h)); });
      soup.close_face();
    }
    CgalMesh m = as<CgalMesh>(Mesh::from_soup(soup));
    CgalMesh::Halfedge_index border;
    for (auto h : m.halfedges())
      if (m.is_border(h)) {
        border = h;
        break;
      }
    const double t0 = now();
    std::vector<CgalMesh::Face_index> patch;
    std::vector<CgalMesh::Vertex_index> added;
    PMP::triangulate_refine_and_fair_hole(m, border, std::back_inserter(patch), std::back_inserter(added));
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  std::cout << "bench_peers: " << (options.quick ? "quick" : "full") << " mode, " << options.repetitions << " repetitions\n";
  std::vector<Pair> pairs = {{"sphere pair 2x20k", 32}};
  if (!options.quick) pairs.push_back({"sphere pair 2x200k", 100}), pairs.push_back({"sphere pair 2x1.3M", 256});
  for (const Pair& pair : pairs) {
    bench_union(options, pair);
    bench_repairs(options, pair);
  }
  return 0;
}
