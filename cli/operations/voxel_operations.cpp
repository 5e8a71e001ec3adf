// The registry's entries for the voxel path's settings and operations (voxel/).
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"
#include "voxel/level_set_operations.h"

namespace meshpro::cli {

std::vector<Operation> voxel_operations() {
  return {
      {"voxelsize",
       {real("h", Bound::Positive)},
       "voxel edge of the voxel path, x radius of the working mesh when each voxel operation runs "
       "(default 0.01)",
       [](Context& c, const Arguments& a) { c.voxel_size = a[0].number; },
       false,
       Operation::Uses::Nothing},
      {"voxeladaptivity",
       {real("a", Bound::UnitInterval)},
       "adaptivity of the voxel path's surface extraction, 0 (default: uniform quads) to 1 (fewer, larger "
       "faces in flat regions)",
       [](Context& c, const Arguments& a) { c.voxel_adaptivity = a[0].number; },
       false,
       Operation::Uses::Nothing},
      {"voxeltriangles",
       {},
       "the voxel operations that follow output triangles instead of quads",
       [](Context& c, const Arguments&) { c.voxel_triangles = true; },
       false,
       Operation::Uses::Nothing},
      {"voxelremesh",
       {real("h", Bound::Positive)},
       "rebuild the mesh as the isosurface of its own level set (voxel edge h x radius): a watertight, "
       "manifold copy of a broken mesh",
       [](Context& c, const Arguments& a) {
         run_voxel(c, "voxelremesh", a[0].number, [&](const voxel::VoxelSettings& s, voxel::VoxelReport* r) {
           return voxel::voxel_remesh(c.mesh, s, r);
         });
       }},
      {"offset",
       {real("d")},
       "grow (d > 0) or shrink (d < 0) the solid by d x radius through its level set (voxel edge as "
       "-voxelsize); sharp edges grow round",
       [](Context& c, const Arguments& a) {
         run_voxel(c, "offset", c.voxel_size, [&](const voxel::VoxelSettings& s, voxel::VoxelReport* r) {
           return voxel::offset_solid(c.mesh, times_radius(c, a[0].number, "offset"), s, r);
         });
       }},
  };
}

}  // namespace meshpro::cli
