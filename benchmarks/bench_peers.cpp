// meshpro's exact booleans, crop and cap, crack stitching and hole filling against the peers
// called directly on the same inputs, and meshpro's voxel union against OpenVDB's pipeline. This
// file holds the exact union against CGAL's corefinement and Nef polyhedra, and the driver; the
// voxel union and the repairs are in bench_peers_voxel.cpp and bench_peers_repairs.cpp.
#include "bench_peers.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh_append.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/rounding.h"
#include "exact/self_intersection_removal.h"
#include "harness.h"
#include "peers.h"

namespace meshpro::bench {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;

// meshpro's boolean as the pipeline runs it: operands made exact and checked (closed in the
// winding sense, oriented), the exact boolean, and the checked rounding back to doubles.
Mesh meshpro_boolean(const Mesh& a, const Mesh& b, BooleanOp op, double& rounding_seconds) {
  // As the pipeline runs -union and the others: solids of doubles read where they are, any other
  // operands copied and prepared; the result rounded as it moves out.
  rounding_seconds = 0;
  if (exact::is_closed_outward_triangle_mesh(a) && exact::is_closed_outward_triangle_mesh(b))
    return rounded_and_timed(exact::boolean_of_doubles(a, b, op), "boolean", rounding_seconds);
  exact::ExactMesh x(a), y(b);
  exact::SolidOperand first{&x, "a"}, second{&y, "b"};
  exact::checked_boolean(first, second, op);
  return rounded_and_timed(std::move(x), "boolean", rounding_seconds);
}

// CGAL's union called from doubles to doubles: Epeck meshes made from the operands, the union,
// the result rounded to doubles. With `checked`, as a script that promises what meshpro's -union
// does would call it, each check where it is cheapest: each operand checked first on its doubles
// (exact predicates) for being closed, free of self-intersections (CGAL's parallel search) and
// bounding a volume; the rounded result checked for zero-area and crossing faces. It repairs
// nothing: a failed check throws.
size_t cgal_union_from_doubles(const Mesh& a, const Mesh& b, bool checked) {
  if (checked) {
    for (const Mesh* operand : {&a, &b}) {
      const CgalMesh doubles = to_cgal(*operand);
      if (!CGAL::is_closed(doubles) || PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(doubles) ||
          !PMP::does_bound_a_volume(doubles))
        throw std::runtime_error("an operand is not a solid");
    }
  }
  CgalExactMesh x = to_cgal<CgalExactMesh>(a), y = to_cgal<CgalExactMesh>(b), out;
  if (!PMP::corefine_and_compute_union(x, y, out)) throw std::runtime_error("union failed");
  CgalMesh rounded;
  rounded.reserve(out.number_of_vertices(), out.number_of_edges(), out.number_of_faces());
  // By index: the output may keep removed vertices, which renumber the rounded ones.
  std::vector<CgalMesh::Vertex_index> rounded_vertex(out.number_of_vertices() + out.number_of_removed_vertices());
  for (auto v : out.vertices()) {
    const ExactKernel::Point_3& p = out.point(v);
    rounded_vertex[v] = rounded.add_vertex({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  std::vector<CgalMesh::Vertex_index> corners;
  for (auto f : out.faces()) {
    corners.clear();
    for (auto v : CGAL::vertices_around_face(out.halfedge(f), out)) corners.push_back(rounded_vertex[v]);
    rounded.add_face(corners);
  }
  if (!checked) return rounded.number_of_faces();
  std::vector<CgalMesh::Face_index> degenerate;
  PMP::degenerate_faces(rounded, std::back_inserter(degenerate));
  if (!degenerate.empty() || PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(rounded))
    throw std::runtime_error("rounding broke the union");
  return rounded.number_of_faces();
}

}  // namespace

Mesh rounded_and_timed(exact::ExactMesh&& mesh, const std::string& op, double& rounding_seconds) {
  const double t0 = now();
  Mesh out = exact::round_to_mesh(std::move(mesh), op);
  rounding_seconds += seconds_since(t0);
  return out;
}

const char* operation_name(BooleanOp op) {
  return op == BooleanOp::Union ? "union" : op == BooleanOp::Intersection ? "intersection" : "difference";
}

namespace {
bool cgal_corefine(BooleanOp op, CgalExactMesh& x, CgalExactMesh& y, CgalExactMesh& out) {
  switch (op) {
    case BooleanOp::Union:
      return PMP::corefine_and_compute_union(x, y, out);
    case BooleanOp::Intersection:
      return PMP::corefine_and_compute_intersection(x, y, out);
    case BooleanOp::Difference:
      return PMP::corefine_and_compute_difference(x, y, out);
  }
  return false;
}
}  // namespace

void bench_exact_boolean(const Options& options, const std::string& input, const Mesh& a, const Mesh& b, BooleanOp op,
                         bool with_nef, bool union_variants) {
  const size_t faces = a.num_faces() + b.num_faces();
  const std::string operation = operation_name(op);
  // The pair the targets are stated on, taken in turn.
  measure_interleaved(options, operation, input, faces,
                      {{"meshpro",
                        [&] {
                          const double t0 = now();
                          double rounding = 0;
                          const Mesh out = meshpro_boolean(a, b, op, rounding);
                          Sample sample{seconds_since(t0), out.num_faces()};
                          sample.rounding_seconds = rounding;
                          // the working mesh and the operand
                          sample.held_bytes = double_mesh_bytes(a) + double_mesh_bytes(b);
                          sample.double_mesh_bytes = sample.held_bytes + double_mesh_bytes(out);
                          return sample;
                        }},
                       {"CGAL exact kernel", [&] {
                          CgalExactMesh x = to_cgal<CgalExactMesh>(a), y = to_cgal<CgalExactMesh>(b), out;
                          const double t0 = now();
                          if (!cgal_corefine(op, x, y, out)) throw std::runtime_error(operation + " failed");
                          return Sample{seconds_since(t0), out.number_of_faces()};
                        }}});
  if (op != BooleanOp::Union || !union_variants) return;
  // The exact union alone, without the checks before and after: what the checks cost.
  measure(options, operation, input, faces, "meshpro boolean only", [&] {
    exact::ExactMesh x(a, true), y(b, true);
    x.free_of_self_intersections = y.free_of_self_intersections = true;
    const double t0 = now();
    exact::boolean(x, y, BooleanOp::Union);
    return Sample{seconds_since(t0), x.num_faces()};
  });
  // CGAL from doubles to doubles, as meshpro's first row, without and with the same checks.
  measure(options, "union", input, faces, "CGAL exact kernel doubles in and out", [&] {
    const double t0 = now();
    const size_t out_faces = cgal_union_from_doubles(a, b, false);
    return Sample{seconds_since(t0), out_faces};
  });
  measure(options, "union", input, faces, "CGAL exact kernel checked", [&] {
    const double t0 = now();
    const size_t out_faces = cgal_union_from_doubles(a, b, true);
    return Sample{seconds_since(t0), out_faces};
  });
  measure(options, "union", input, faces, "CGAL inexact constructions", [&] {
    CgalMesh x = to_cgal(a), y = to_cgal(b), out;
    const double t0 = now();
    if (!PMP::corefine_and_compute_union(x, y, out)) throw std::runtime_error("union failed");
    return Sample{seconds_since(t0), out.number_of_faces()};
  });
  if (with_nef) {
    measure(options, "union", input, faces, "CGAL Nef", [&] {
      CgalExactMesh x = to_cgal<CgalExactMesh>(a), y = to_cgal<CgalExactMesh>(b);
      const double t0 = now();
      CGAL::Nef_polyhedron_3<ExactKernel> nx(x), ny(y);
      const auto result = nx + ny;
      CgalExactMesh out;
      CGAL::convert_nef_polyhedron_to_polygon_mesh(result, out);
      return Sample{seconds_since(t0), out.number_of_faces()};
    });
  }
}

}  // namespace meshpro::bench

namespace {
using namespace meshpro;
using namespace meshpro::bench;

// -fixintersections of two overlapping spheres given as one mesh, against meshpro's union of the
// two given apart: the self-union of one file should cost about what the union of two does.
void bench_self_union(const Options& options, const std::string& name, const Mesh& a, const Mesh& b) {
  Mesh both = a;
  append_mesh(both, b);
  const std::string operation = "fix intersections of two spheres in one mesh";
  measure_interleaved(options, operation, name, both.num_faces(),
                      {{"meshpro",
                        [&] {
                          const double t0 = now();
                          // As the pipeline runs -fixintersections on a solid of doubles: cut where it is.
                          std::optional<exact::ExactMesh> cut;
                          if (exact::is_closed_outward_triangle_mesh(both)) cut = exact::self_union_of_doubles(both);
                          if (!cut)
                            throw std::runtime_error("the two spheres in one mesh must cross and bound a volume");
                          double rounding = 0;
                          const Mesh out = rounded_and_timed(std::move(*cut), "fixintersections", rounding);
                          Sample sample{seconds_since(t0), out.num_faces()};
                          sample.rounding_seconds = rounding;
                          sample.held_bytes = double_mesh_bytes(both);
                          sample.double_mesh_bytes = sample.held_bytes + double_mesh_bytes(out);
                          return sample;
                        }},
                       {"meshpro union of the two apart", [&] {
                          const double t0 = now();
                          double rounding = 0;
                          const Mesh out = meshpro_boolean(a, b, BooleanOp::Union, rounding);
                          Sample sample{seconds_since(t0), out.num_faces()};
                          sample.rounding_seconds = rounding;
                          return sample;
                        }}});
}

// The mesh with every polygon fanned into triangles (for CGAL's corefinement, which takes those).
Mesh fanned(const Mesh& m) {
  PolygonSoup soup;
  soup.points = m.positions();
  for (Index f = 0; f < m.num_faces(); ++f)
    m.for_each_fan_triangle(f, [&](Index a, Index b, Index c) {
      soup.face_vertices.insert(soup.face_vertices.end(), {a, b, c});
      soup.close_face();
    });
  return Mesh::from_soup(soup);
}

// count x count disjoint unit cubes on a grid of pitch 2, in one mesh: many parts, few cut.
Mesh disjoint_cubes(int count) {
  Mesh cubes;
  const Mesh cube = fanned(box_grid(1));
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j) {
      Mesh moved = cube;
      translate(moved, {2.0 * i, 2.0 * j, 0});
      append_mesh(cubes, moved);
    }
  return cubes;
}

// The booleans of one pair, and the pair written as OFF files (every double as it is) for the peers
// that run in their own programs (Manifold under node, Blender): a line of `peer-pairs.txt` in the
// work folder names the case, the two files and the operations, for benchmarks/run.sh.
void bench_pair(const Options& options, const std::string& name, const std::string& tag, const Mesh& a, const Mesh& b,
                const std::vector<BooleanOp>& ops, bool with_nef, bool union_variants = true) {
  std::string names;
  for (BooleanOp op : ops) {
    bench_exact_boolean(options, name, a, b, op, with_nef, union_variants);
    names += std::string(names.empty() ? "" : ",") + operation_name(op);
  }
  const std::string first = options.work_dir + "/pair-" + tag + "-a.off",
                    second = options.work_dir + "/pair-" + tag + "-b.off";
  write_mesh(a, first);
  write_mesh(b, second);
  std::ofstream(options.work_dir + "/peer-pairs.txt", std::ios::app)
      << name << '\t' << first << '\t' << second << '\t' << names << '\n';
}
}  // namespace

int main(int argc, char** argv) {
  using namespace meshpro;
  using namespace meshpro::bench;
  const Options options = parse_options(argc, argv);
  std::cout << "bench_peers: " << (options.quick ? "quick" : "full") << " mode, " << options.repetitions
            << " repetitions\n";
  struct SpherePair {
    std::string name;
    int frequency;
    bool every_boolean = true;  // else the union alone: each boolean takes seconds, on every tool
    bool voxel = true;
  };
  std::remove((options.work_dir + "/peer-pairs.txt").c_str());
  const std::vector<BooleanOp> all = {BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference};
  std::vector<SpherePair> pairs = {{"20k", 32}};
  // 328k: the size #19 states the union's and the hole fill's targets at.
  if (!options.quick) pairs.insert(pairs.end(), {{"200k", 100}, {"328k", 128, false, false}, {"1.3M", 256, false}});
  for (const SpherePair& pair : pairs) {
    // Two unit spheres, the second moved by 0.6 along a skew direction: a generic overlap.
    const Mesh a = geodesic_sphere(pair.frequency), b = geodesic_sphere(pair.frequency, 1.0, {0.6, 0.2, 0.1});
    const std::string name = "sphere pair 2x" + pair.name;
    bench_pair(options, name, pair.name, a, b, pair.every_boolean ? all : std::vector<BooleanOp>{BooleanOp::Union},
               pair.frequency <= 32);
    if (pair.voxel) bench_voxel_union(options, name, a, b);
    bench_repairs(options, "sphere-" + pair.name, a);
  }
  {
    const int frequency = options.quick ? 32 : 64;  // 20k or 82k faces a sphere
    const Mesh a = geodesic_sphere(frequency), b = geodesic_sphere(frequency, 1.0, {0.6, 0.2, 0.1});
    bench_self_union(options, "sphere pair 2x" + std::string(options.quick ? "20k" : "82k"), a, b);
  }
  // Real pairs shipped with the tests (Cork's balls; EMBER case 582, Thingi10K models, full mode).
  const std::string booleans = std::string(MESHPRO_TEST_DATA) + "/meshes/real/booleans/";
  bench_pair(options, "ballA + ballB (real)", "balls", read_mesh(booleans + "ballA_ballB/ballA.off"),
             read_mesh(booleans + "ballA_ballB/ballB.off"), all, true);
  // Degenerate inputs, which count as much as the spheres: many parts (each placed by its own seed
  // ray) united with a box across one of them, and a box of n x n quads per side united with a copy
  // shifted along x (coplanar overlaps on four sides, most cut faces in coplanar groups).
  {
    const int per_side = options.quick ? 30 : 100;
    Mesh across = fanned(box_grid(1));
    translate(across, {0.5, 0.5, 0.5});
    bench_pair(options, std::to_string(per_side * per_side) + " disjoint cubes + a box (degenerate)", "cubes",
               disjoint_cubes(per_side), across, {BooleanOp::Union}, false, /*union_variants=*/false);
    const int quads = options.quick ? 40 : 100;
    const Mesh grid = fanned(box_grid(quads));
    Mesh shifted = grid;
    translate(shifted, {0.3, 0, 0});
    bench_pair(options, "box of " + std::to_string(quads) + "^2 quads a side + shifted copy (coplanar)", "gridbox",
               grid, shifted, {BooleanOp::Union}, false, /*union_variants=*/false);
  }
  if (!options.quick)
    bench_pair(options, "EMBER 582 (real)", "ember582", read_mesh(booleans + "ember582/ember582_A_thingi79741.obj"),
               read_mesh(booleans + "ember582/ember582_B_thingi65004.obj"), {BooleanOp::Union}, false,
               /*union_variants=*/false);  // half a minute a run for every tool: the bare peer only
  return 0;
}
