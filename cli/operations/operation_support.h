#pragma once
// What the tables of cli/operations/ share: the parameter shorthands, lengths in units of the
// working mesh, the one logging function, and running an operation on the voxel path.
#include <functional>
#include <string>

#include "approx/mesh/vec3.h"
#include "cli/registry.h"
#include "voxel/level_set_operations.h"

namespace meshpro::cli {

using Bound = Param::Bound;
inline Param real(std::string name, Bound bound = Bound::Any) { return {std::move(name), ParamType::Real, {}, bound}; }
inline Param integer(std::string name, Bound bound = Bound::Any) {
  return {std::move(name), ParamType::Int, {}, bound};
}
inline Param file(std::string name) { return {std::move(name), ParamType::File}; }
inline Param choice(std::string name, std::vector<std::string> words) {
  return {std::move(name), ParamType::Choice, std::move(words)};
}

// Runs an operation that rebuilds the mesh from a soup, `rebuild(BuildReport*)`, and logs what the
// rebuild repaired (nothing, normally: a repair there is news).
template <class Rebuild>
void logging_repairs(Context& c, const std::string& op, Rebuild&& rebuild) {
  BuildReport repairs;
  rebuild(&repairs);
  log_repairs(c, op, repairs);
}

// The three numbers from parameter `first` on, as a vector.
Vec3 vec(const Arguments& a, size_t first);

// "x radius" parameters: the radius of the working mesh when the operation is reached.
// A mesh whose points all coincide (or that has none) has radius 0: such a parameter would be 0
// whatever was given, so the operation is refused naming the mesh, not the value.
double times_radius(const Context& c, double value, const std::string& op);

// "2 shells faced inwards and were turned outwards to bound their volume": what the exact
// operations warn when they orient an operand's shells by nesting.
std::string turned_shells_text(size_t shells);

// Runs a voxel operation on the working mesh. OpenVDB's extraction can emit zero-area faces and
// faces that cross (adaptive merging, surfaces through grid points, pinches): the result must be
// free of both by the exact predicates, or the voxel path extracts it again (see VoxelSettings).
void run_voxel(Context& c, const std::string& op, double voxel_size_factor,
               const std::function<Mesh(const voxel::VoxelSettings&, voxel::VoxelReport*)>& operation);

}  // namespace meshpro::cli
