#pragma once
// Deterministic meshes made in code: the spheres and boxes of meshstress, the benchmarks and the
// tests (the shapes only tests use are in tests/test_shapes.h).
#include <array>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

// Geodesic sphere: each icosahedron face split into frequency^2 triangles, projected onto the
// sphere. 20 * frequency^2 triangles (frequency 32: 20480, 100: 200000, 256: 1310720).
Mesh geodesic_sphere(int frequency, double radius = 1.0, const Vec3& center = {});
// An axis-aligned box [0, size]^3 with each face divided into n x n quads.
Mesh box_grid(int n, const Vec3& size = {1, 1, 1});

}  // namespace meshpro
