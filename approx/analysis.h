#pragma once
// Per-element geometric quantities and the mesh report behind -info.
//
// Vertex normal: the area-weighted average of the incident face normals (the sum of the faces'
// Newell vectors, normalized). Gaussian curvature: the angle defect (2 pi minus the corner angles,
// pi minus them on the boundary) divided by the vertex's mixed area (Meyer et al. 2003: Voronoi
// area of non-obtuse triangles, half or quarter of obtuse ones; area / n of each n-gon with n > 3).
// The defects sum to 2 pi chi exactly (discrete Gauss-Bonnet).
#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "approx/mesh.h"

namespace meshpro {

struct BoundingBox {
  Vec3 min, max;
  bool empty = true;
  Vec3 center() const { return (min + max) * 0.5; }
  // Half the diagonal: the unit of every "x radius" parameter.
  double radius() const { return empty ? 0.0 : 0.5 * distance(min, max); }
  void add(const Vec3& p) {
    if (empty) {
      min = max = p;
      empty = false;
      return;
    }
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  bool intersects(const BoundingBox& o) const {
    return !empty && !o.empty && min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y &&
           min.z <= o.max.z && o.min.z <= max.z;
  }
};
BoundingBox bounding_box(const Mesh& mesh);

// Twice the face's area times its unit normal (Newell's method, exact for planar polygons).
Vec3 face_area_vector(const Mesh& mesh, Index f);
double face_area(const Mesh& mesh, Index f);
// The average of the face's corners.
Vec3 face_centroid(const Mesh& mesh, Index f);
std::vector<Vec3> face_normals(const Mesh& mesh);
std::vector<Vec3> vertex_normals(const Mesh& mesh);
// The mean length of the edges at each vertex (0 for isolated vertices).
std::vector<double> vertex_average_edge_lengths(const Mesh& mesh);
std::vector<double> vertex_angle_defects(const Mesh& mesh);
std::vector<double> vertex_mixed_areas(const Mesh& mesh);
// Angle defect / mixed area; 0 where the area is 0.
std::vector<double> vertex_gaussian_curvature(const Mesh& mesh);
// Computes normals and curvature and stores them on the mesh, so writers emit them.
void store_vertex_attributes(Mesh& mesh);

// Connected components over faces (isolated vertices are not counted).
// Labels each face with its connected component through shared edges (faces that share a vertex
// share a fan, so this is vertex-connectivity too); returns the number of components.
size_t label_components(const Mesh& mesh, std::vector<Index>& component);
size_t count_components(const Mesh& mesh);
size_t count_boundary_loops(const Mesh& mesh);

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
