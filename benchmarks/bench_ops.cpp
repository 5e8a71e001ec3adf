// Double-precision operations: Loop, Catmull-Clark and smoothing against CGAL's
// Subdivision_method_3 and OpenMesh's subdividers and smoother, plus our other operations alone
// (no peer offers them) for their speed and scaling.
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#include <iostream>
#include <random>

#include "approx/filters/smooth_sharpen_bilateral.h"
#include "approx/io/mesh_io.h"
#include "approx/remeshing/edge_split_collapse.h"
#include "approx/remeshing/face_split_star.h"
#include "approx/remeshing/vertex_cluster.h"
#include "approx/subdivision/loop_catmull_clark.h"
#include "approx/warps/noise_inflate_twist.h"
#include "harness.h"
#include "inputs.h"
#include "peers.h"

using namespace meshpro;
using namespace meshpro::bench;

namespace {

// Times one of our operations on a fresh copy of the input.
void ours(const Options& options, const std::string& operation, const Input& input,
          const std::function<void(Mesh&)>& op) {
  measure(options, operation, input.name, input.faces, "meshpro", [&] {
    Mesh m = read_mesh(input.ply);
    const double t0 = now();
    op(m);
    return Sample{seconds_since(t0), m.num_faces()};
  });
}

double mean_edge_length(const Mesh& m) {
  double sum = 0;
  for (Index e = 0; e < m.num_edges(); ++e)
    sum += distance(m.position(m.from_vertex(Mesh::edge_halfedge(e))), m.position(m.to_vertex(Mesh::edge_halfedge(e))));
  return m.num_edges() ? sum / m.num_edges() : 0;
}

// One subdivision step by us, CGAL (`cgal`, e.g. Loop_subdivision) and OpenMesh (`Subdivider`).
template <template <class, class> class Subdivider, class OM>
void bench_subdivision(const Options& options, const std::string& operation, const Input& input, void (*op)(Mesh&),
                       void (*cgal)(CgalMesh&)) {
  ours(options, operation, input, op);
  measure(options, operation, input.name, input.faces, "CGAL", [&] {
    CgalMesh c = to_cgal(read_mesh(input.ply));
    const double t0 = now();
    cgal(c);
    return Sample{seconds_since(t0), c.number_of_faces()};
  });
  measure(options, operation, input.name, input.faces, "OpenMesh", [&] {
    OM o = to_openmesh<OM>(read_mesh(input.ply));
    const double t0 = now();
    openmesh_subdivide<Subdivider>(o, 1);
    return Sample{seconds_since(t0), o.n_faces()};
  });
}

void cgal_loop(CgalMesh& c) {
  CGAL::Subdivision_method_3::Loop_subdivision(c, CGAL::parameters::number_of_iterations(1));
}
void cgal_catmull_clark(CgalMesh& c) {
  CGAL::Subdivision_method_3::CatmullClark_subdivision(c, CGAL::parameters::number_of_iterations(1));
}

void bench_smooth(const Options& options, const Input& input) {
  ours(options, "smooth", input, smooth);
  // OpenMesh's smoother is a uniform Laplacian, not our Gaussian weights: the nearest peer.
  measure(options, "smooth", input.name, input.faces, "OpenMesh", [&] {
    OpenMeshTri o = to_openmesh<OpenMeshTri>(read_mesh(input.ply));
    o.request_vertex_normals();
    o.request_face_normals();
    o.update_normals();
    OpenMesh::Smoother::JacobiLaplaceSmootherT<OpenMeshTri> smoother(o);
    smoother.initialize(OpenMesh::Smoother::SmootherT<OpenMeshTri>::Tangential_and_Normal,
                        OpenMesh::Smoother::SmootherT<OpenMeshTri>::C0);
    const double t0 = now();
    smoother.smooth(1);
    return Sample{seconds_since(t0), o.n_faces()};
  });
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  std::cout << "bench_ops: " << (options.quick ? "quick" : "full") << " mode, " << options.repetitions
            << " repetitions\n";
  for (const Input& input : standard_inputs(options, InputKind::Triangles)) {
    bench_subdivision<OpenMesh::Subdivider::Uniform::LoopT, OpenMeshTri>(options, "loop", input, loop_subdivision,
                                                                         cgal_loop);
    bench_smooth(options, input);
    ours(options, "sharpen", input, sharpen);
    ours(options, "smoothbilateral", input, smooth_bilateral);
    ours(options, "inflate", input, [](Mesh& m) { inflate(m, 0.5); });
    ours(options, "noise", input, [](Mesh& m) {
      std::mt19937_64 rng(1);
      add_noise(m, 0.5, rng);
    });
    ours(options, "splitfaces", input, [](Mesh& m) { split_faces(m); });
    ours(options, "starfaces", input, [](Mesh& m) { star_faces(m, 0.5); });
    // The connectivity-editing operations, at lengths relative to the mesh's own edges so that every
    // size does comparable work: most edges split, or a good part collapsed.
    ours(options, "splitlongedges 0.9 mean", input, [](Mesh& m) { split_long_edges(m, 0.9 * mean_edge_length(m)); });
    ours(options, "collapseshortedges 1.1 mean", input,
         [](Mesh& m) { collapse_short_edges(m, 1.1 * mean_edge_length(m)); });
    ours(options, "vertexcluster 0.01", input, [](Mesh& m) { cluster_vertices(m, {0.02, 0.02, 0.02}); });
  }
  for (const Input& input : standard_inputs(options, InputKind::Quads))
    bench_subdivision<OpenMesh::Subdivider::Uniform::CatmullClarkT, OpenMeshPoly>(
        options, "catmull-clark", input, catmull_clark_subdivision, cgal_catmull_clark);
  return 0;
}
