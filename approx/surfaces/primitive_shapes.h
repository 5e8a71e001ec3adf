#pragma once
// Deterministic meshes made in code, for tests, benchmarks and demos.
#include <array>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

// Geodesic sphere: each icosahedron face split into frequency^2 triangles, projected onto the
// sphere. 20 * frequency^2 triangles (frequency 32: 20480, 100: 200000, 256: 1310720).
Mesh geodesic_sphere(int frequency, double radius = 1.0, const Vec3& center = {});
// Torus around the z axis: major radius R, minor radius r, u x v quads (or 2 u v triangles).
Mesh torus(int u_segments, int v_segments, double major_radius, double minor_radius, bool triangulate);
// The surface of unit voxels at the given integer cells: quads, closed, manifold as long as no two
// cells touch only along an edge or at a corner. A slab with k holes has genus k.
Mesh voxel_surface(const std::vector<std::array<int, 3>>& cells);
// An axis-aligned box [0, size]^3 with each face divided into n x n quads.
Mesh box_grid(int n, const Vec3& size = {1, 1, 1});

}  // namespace meshpro
