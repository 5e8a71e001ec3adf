#pragma once
// Remeshing: -splitfaces, -starfaces, -vertexcluster and -clustervertices.
#include "approx/mesh.h"

namespace meshpro {

// Every k-gon becomes k + 1 faces: the k-gon of its edge midpoints and a triangle at each corner.
void split_faces(Mesh& mesh);

// Every face becomes a fan of triangles around its centroid, the centroid moved along the face
// normal by factor x the face's average edge length.
void star_faces(Mesh& mesh, double factor);

// Merges the vertices of each cell of an axis-aligned grid (spacings dx, dy, dz, absolute units,
// anchored at the bounding-box minimum) into their centroid. Faces that collapse are removed,
// duplicate faces removed, and non-manifold configurations split by the mesh builder; the count
// of each goes to `report` when given. Throws UsageError for a non-positive spacing.
void cluster_vertices(Mesh& mesh, const Vec3& spacing, BuildReport* report = nullptr);

}  // namespace meshpro
