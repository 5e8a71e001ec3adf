// -simplify against CGAL's Surface_mesh_simplification with Garland-Heckbert plane policies, at
// the same output face count: time, and quality as the symmetric Hausdorff distance to the input
// (CGAL's approximate_symmetric_Hausdorff_distance, the same measure for both), over the radius.
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <iostream>

#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/remeshing/quadric_simplification.h"
#include "harness.h"
#include "inputs.h"
#include "peers.h"

using namespace meshpro;
using namespace meshpro::bench;
namespace SMS = CGAL::Surface_mesh_simplification;

namespace {

double hausdorff_over_radius(const CgalMesh& a, const CgalMesh& b, double radius) {
  const double d = CGAL::Polygon_mesh_processing::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      a, b, CGAL::parameters::number_of_points_per_area_unit(4000.0 / std::max(1e-300, radius * radius)),
      CGAL::parameters::number_of_points_per_area_unit(4000.0 / std::max(1e-300, radius * radius)));
  return d / radius;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  std::cout << "bench_simplify: " << (options.quick ? "quick" : "full") << " mode, " << options.repetitions
            << " repetitions\n";
  const double fraction = 0.1;
  for (const Input& input : standard_inputs(options)) {
    const std::string op = "simplify 10%";
    // Our result decides the target for both tools (CGAL 5.5 counts edges).
    Mesh probe = read_mesh(input.ply);
    simplify(probe, fraction);
    const size_t target_edges = probe.num_edges();
    measure(options, op, input.name, input.faces, "meshpro", [&] {
      const Mesh original = read_mesh(input.ply);
      Mesh m = original;
      const double t0 = now();
      simplify(m, fraction);
      const double seconds = seconds_since(t0);
      return Sample{seconds, m.num_faces(),
                    hausdorff_over_radius(to_cgal(original), to_cgal(m), bounding_box(original).radius())};
    });
    measure(options, op, input.name, input.faces, "CGAL", [&] {
      const Mesh original = read_mesh(input.ply);
      CgalMesh c = to_cgal(original);
      const CgalMesh reference = c;
      SMS::Count_stop_predicate<CgalMesh> stop(target_edges);  // CGAL 5.5 stops on edge counts
      SMS::GarlandHeckbert_plane_policies<CgalMesh, CgalKernel> policies(c);
      const double t0 = now();
      SMS::edge_collapse(c, stop,
                         CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
      const double seconds = seconds_since(t0);
      c.collect_garbage();
      return Sample{seconds, c.number_of_faces(), hausdorff_over_radius(reference, c, bounding_box(original).radius())};
    });
  }
  return 0;
}
