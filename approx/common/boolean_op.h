#pragma once
// The three booleans of solids, shared by the exact path (exact/boolean.h) and the voxel path
// (voxel/level_set_operations.h) so the command line maps one name to either.
namespace meshpro {

enum class BooleanOp { Union, Intersection, Difference };

}  // namespace meshpro
