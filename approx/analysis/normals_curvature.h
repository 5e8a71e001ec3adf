#pragma once
// Per-element geometric quantities: face areas and normals, vertex normals and Gaussian curvature.
//
// Vertex normal: the area-weighted average of the incident face normals (the sum of the faces'
// Newell vectors, normalized). Gaussian curvature: the angle defect (2 pi minus the corner angles,
// pi minus them on the boundary) divided by the vertex's mixed area (Meyer et al. 2003: Voronoi
// area of non-obtuse triangles, half or quarter of obtuse ones; area / n of each n-gon with n > 3).
// The defects sum to 2 pi chi exactly (discrete Gauss-Bonnet).
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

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

}  // namespace meshpro
