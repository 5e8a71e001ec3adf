#pragma once
// Narrow-band signed level sets of our mesh (OpenVDB), read through an adapter, not a copy.
#include "approx/mesh.h"

namespace meshpro::voxel {

struct LevelSetMeasures {
  size_t active_voxels = 0;
  double volume = 0;  // of the solid the level set encloses
};

// Rasterizes a closed mesh at the given voxel edge length (absolute units) and measures it.
// Throws PreconditionError for a non-positive voxel size or an empty mesh.
LevelSetMeasures measure_level_set(const Mesh& mesh, double voxel_size);

}  // namespace meshpro::voxel
