#pragma once
// -vertexcluster and -clustervertices: vertices merged per grid cell.
#include "approx/mesh/mesh.h"

namespace meshpro {

// Merges the vertices of each cell of an axis-aligned grid (spacings dx, dy, dz, absolute units,
// anchored at the bounding-box minimum) into their centroid. Faces that collapse are removed,
// duplicate faces removed, and non-manifold configurations split by the mesh builder; the count
// of each goes to `report` when given. Throws std::invalid_argument for a non-positive spacing.
void cluster_vertices(Mesh& mesh, const Vec3& spacing, BuildReport* report = nullptr);

}  // namespace meshpro
