// meshpro's exact booleans, crop and cap, crack stitching and hole filling against the peers
// called directly on the same inputs: CGAL's corefinement with the exact and the
// inexact-constructions kernel, Nef polyhedra, clip, stitch_borders and
// triangulate_refine_and_fair_hole; and meshpro's voxel union against OpenVDB's mesh -> level set
// -> CSG -> mesh pipeline called directly, at two voxel sizes.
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
#include "approx/crack_fixing.h"
#include "approx/io.h"
#include "approx/primitives.h"
#include "exact/boolean.h"
#include "exact/crop.h"
#include "exact/exact_mesh.h"
#include "exact/hole_filling.h"
#include "harness.h"
#include "voxel/level_set_operations.h"
#include "peers.h"

using namespace meshpro;
using namespace meshpro::bench;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;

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

// meshpro's -union as the pipeline runs it: operands checked (closed, no self-intersection,
// oriented), the exact union, and the checked rounding back to doubles.
Mesh meshpro_union(const Mesh& a, const Mesh& b) {
  exact::ExactMesh x(a), y(b);
  exact::SolidOperand first{&x, "a", &a}, second{&y, "b", &b};
  exact::checked_boolean(first, second, BooleanOp::Union);
  return exact::round_to_mesh(x, "union");
}

void bench_union_pair(const Options& options, const std::string& name, const Mesh& a, const Mesh& b, bool with_nef) {
  const size_t faces = a.num_faces() + b.num_faces();
  measure(options, "union", name, faces, "meshpro", [&] {
    const double t0 = now();
    const Mesh out = meshpro_union(a, b);
    return Sample{seconds_since(t0), out.num_faces()};
  });
  // The exact union alone, without the checks before and after: what the checks cost.
  measure(options, "union", name, faces, "meshpro boolean only", [&] {
    exact::ExactMesh x(a, true), y(b, true);
    x.free_of_self_intersections = y.free_of_self_intersections = true;
    const double t0 = now();
    exact::boolean(x, y, BooleanOp::Union);
    return Sample{seconds_since(t0), x.num_faces()};
  });
  measure(options, "union", name, faces, "CGAL exact kernel", [&] {
    CgalExactMesh x = as<CgalExactMesh>(a), y = as<CgalExactMesh>(b), out;
    const double t0 = now();
    if (!PMP::corefine_and_compute_union(x, y, out)) throw std::runtime_error("union failed");
    return Sample{seconds_since(t0), out.number_of_faces()};
  });
  measure(options, "union", name, faces, "CGAL inexact constructions", [&] {
    CgalMesh x = as<CgalMesh>(a), y = as<CgalMesh>(b), out;
    const double t0 = now();
    if (!PMP::corefine_and_compute_union(x, y, out)) throw std::runtime_error("union failed");
    return Sample{seconds_since(t0), out.number_of_faces()};
  });
  if (with_nef) {
    measure(options, "union", name, faces, "CGAL Nef", [&] {
      CgalExactMesh x = as<CgalExactMesh>(a), y = as<CgalExactMesh>(b);
      const double t0 = now();
      CGAL::Nef_polyhedron_3<ExactKernel> nx(x), ny(y);
      const auto result = nx + ny;
      CgalExactMesh out;
      CGAL::convert_nef_polyhedron_to_polygon_mesh(result, out);
      return Sample{seconds_since(t0), out.number_of_faces()};
    });
  }
}

void bench_union(const Options& options, const Pair& pair) {
  const Mesh a = sphere_a(pair.frequency), b = sphere_b(pair.frequency);
  const size_t faces = a.num_faces() + b.num_faces();
  bench_union_pair(options, pair.name, a, b, pair.frequency <= 32);
  for (const int per_radius : {128, 256}) {
    const double voxel = 1.0 / per_radius;  // the spheres' radius is 1
    const std::string operation = "union (voxel r/" + std::to_string(per_radius) + ")";
    measure(options, operation, pair.name, faces, "meshpro", [&] {
      voxel::VoxelSettings settings;
      settings.voxel_size = voxel;
      settings.operation = "-union";
      const double t0 = now();
      const Mesh out = voxel::voxel_boolean(a, b, BooleanOp::Union, settings);
      return Sample{seconds_since(t0), out.num_faces()};
    });
    measure(options, operation, pair.name, faces, "OpenVDB", [&] {
      openvdb::initialize();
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
    if (options.quick) break;  // one voxel size keeps the ctest run short
  }
}

void bench_repairs(const Options& options, const Pair& pair) {
  const Mesh sphere = sphere_a(pair.frequency);
  const size_t faces = sphere.num_faces();
  // The same half: CGAL keeps the negative side of its plane, meshpro the positive side of its.
  measure(options, "crop and cap", pair.name, faces, "meshpro", [&] {
    exact::ExactMesh m(sphere);
    m.free_of_self_intersections = true;
    const double t0 = now();
    exact::crop(m, 0, -0.3, -1, 0.1, true);
    const Mesh out = exact::round_to_mesh(m, "cropcap");
    return Sample{seconds_since(t0), out.num_faces()};
  });
  measure(options, "crop and cap", pair.name, faces, "CGAL clip_volume", [&] {
    CgalMesh m = as<CgalMesh>(sphere);
    const double t0 = now();
    PMP::clip(m, CgalKernel::Plane_3(0, 0.3, 1, -0.1), CGAL::parameters::clip_volume(true));
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
  // The sphere cut along z = 0 into two halves with their own copies of the seam vertices.
  // The same seam: the lower half's own copies of the seam vertices, then -fixcracks.
  measure(options, "stitch a seam", pair.name, faces, "meshpro", [&] {
    PolygonSoup soup;
    soup.points = sphere.positions();
    std::vector<uint32_t> copy(soup.points.size(), UINT32_MAX);
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      const bool lower = face_centroid(sphere, f).z < 0;
      sphere.for_each_face_halfedge(f, [&](Index h) {
        const Index v = sphere.to_vertex(h);
        if (!lower) return soup.face_vertices.push_back(v);
        // Moved by 1e-9 so that reading does not weld the copies back.
        if (copy[v] == UINT32_MAX) copy[v] = static_cast<uint32_t>(soup.points.size()), soup.points.push_back(soup.points[v] + Vec3{1e-9, 0, 0});
        soup.face_vertices.push_back(copy[v]);
      });
      soup.close_face();
    }
    Mesh m = Mesh::from_soup(soup);
    const double t0 = now();
    fix_cracks(m, 1e-6);
    return Sample{seconds_since(t0), m.num_faces()};
  });
  measure(options, "stitch a seam", pair.name, faces, "CGAL stitch_borders", [&] {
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
  measure(options, "fill a hole", pair.name, faces, "meshpro", [&] {
    PolygonSoup soup;
    soup.points = sphere.positions();
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      if (face_centroid(sphere, f).z > 0.8) continue;  // the same cap-shaped hole
      sphere.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(sphere.to_vertex(h)); });
      soup.close_face();
    }
    Mesh m = Mesh::from_soup(soup);
    const double t0 = now();
    exact::fill_holes(m);
    return Sample{seconds_since(t0), m.num_faces()};
  });
  measure(options, "fill a hole", pair.name, faces, "CGAL triangulate_refine_and_fair_hole", [&] {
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
  // Real pairs shipped with the tests (Cork's balls; EMBER case 582, Thingi10K models, full mode).
  const std::string booleans = std::string(MESHPRO_TEST_DATA) + "/meshes/real/booleans/";
  bench_union_pair(options, "ballA + ballB (real)", read_mesh(booleans + "ballA_ballB/ballA.off"),
                   read_mesh(booleans + "ballA_ballB/ballB.off"), true);
  if (!options.quick)
    bench_union_pair(options, "EMBER 582 (real)", read_mesh(booleans + "ember582/ember582_A_thingi79741.obj"),
                     read_mesh(booleans + "ember582/ember582_B_thingi65004.obj"), false);
  return 0;
}
