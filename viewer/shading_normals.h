#pragma once
// Normals for shading with sharp edges kept sharp, as MeshLab and Blender's auto-smooth do: around
// each vertex, the faces form groups separated by the edges whose dihedral angle exceeds the crease
// angle, and each group gets its own area-weighted normal. A cube's corner gets three normals (its
// faces stay flat); a finely tessellated sphere gets one per vertex (smooth).
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro::viewer {

inline constexpr double kDefaultCreaseDegrees = 30;

struct ShadingNormals {
  // One normal per render vertex: the first num_vertices are the mesh's vertices (their first
  // group's normal), the rest copies for a vertex's further groups.
  std::vector<Vec3> normals;
  std::vector<Index> mesh_vertex;  // the mesh vertex of each render vertex
  // For each halfedge h of a face, the render vertex of the corner at to_vertex(h).
  std::vector<Index> corner;
};

// crease_degrees >= 180 gives plain smooth shading (one normal per vertex).
ShadingNormals shading_normals(const Mesh& mesh, double crease_degrees);

}  // namespace meshpro::viewer
