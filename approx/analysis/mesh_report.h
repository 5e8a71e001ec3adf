#pragma once
// The mesh report behind -info: counts, topology, area, volume, edge lengths and curvature range.
#include <map>

#include "approx/mesh/bounding_box.h"

namespace meshpro {

struct MeshReport {
  size_t vertices = 0, edges = 0, faces = 0, isolated_vertices = 0;
  std::map<size_t, size_t> faces_by_degree;
  size_t boundary_loops = 0, boundary_edges = 0, components = 0;
  long long euler_characteristic = 0;
  long long genus = 0;  // sum over components of (2 - chi - boundary loops) / 2
  bool closed = false;
  double area = 0, volume = 0;  // volume: signed, meaningful when closed
  BoundingBox box;
  double min_edge = 0, max_edge = 0, mean_edge = 0;
  double min_curvature = 0, max_curvature = 0;
};
MeshReport report_mesh(const Mesh& mesh);

}  // namespace meshpro
