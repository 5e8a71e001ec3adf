#pragma once
// Operations through level sets: booleans of solids that the exact path refuses (holes, cracks,
// self-intersections, overlapping shells), a watertight remesh, and offsetting. Every result is
// closed, manifold and outward-oriented.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "approx/common/boolean_op.h"
#include "approx/mesh/mesh.h"
#include "voxel/level_set.h"

namespace meshpro::voxel {

struct VoxelSettings {
  double voxel_size = 0;     // voxel edge, absolute units
  double adaptivity = 0;     // of the extraction, 0 to 1
  bool triangulate = false;  // triangles instead of quads
  std::string operation;     // e.g. "-union": names the operation in messages and progress
  // What a result must pass before it is returned: "" when it is acceptable, else what is wrong
  // (the command line checks for zero-area and crossing faces with exact predicates). A failing
  // extraction is redone with less adaptivity, then at isovalues nudged by a small fraction of a
  // voxel, which moves the surface off the grid points and pinches where such faces arise.
  std::function<std::string(const Mesh&)> check;
};

struct VoxelReport {
  size_t active_voxels = 0;  // of the final grid
  std::vector<std::pair<std::string, double>> stage_seconds;
  std::vector<Signing> signings;  // of each rasterized mesh
  size_t resigned_voxels = 0;     // voxels of crevices the flood fill missed, signed by winding number
  size_t split_vertices = 0;      // pinched isosurface vertices split apart
  size_t dropped_slivers = 0;     // shells enclosing less than a quarter voxel, dropped
  double band_widening = 1;       // factor the narrow band grew by to close an open input
  double volume = 0;              // of the result mesh
  size_t extractions = 1;         // surfaces extracted until one passed the check
  double isovalue_shift = 0;      // of the accepted one, in voxels
  double adaptivity = 0;          // of the accepted one
  std::string rejected;           // why the first extraction was redone, if it was
  std::string summary() const;    // one line for -v
};

// a OP b. Refuses with PreconditionError, before any work, a voxel size whose level sets would
// need more memory than is available.
Mesh voxel_boolean(const Mesh& a, const Mesh& b, BooleanOp op, const VoxelSettings& settings,
                   VoxelReport* report = nullptr);
// The isosurface of the mesh's own level set: a watertight, manifold copy.
Mesh voxel_remesh(const Mesh& mesh, const VoxelSettings& settings, VoxelReport* report = nullptr);
// The solid grown by `distance` (shrunk when negative), in absolute units. May be empty.
Mesh offset_solid(const Mesh& mesh, double distance, const VoxelSettings& settings, VoxelReport* report = nullptr);

}  // namespace meshpro::voxel
