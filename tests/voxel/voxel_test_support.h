#pragma once
// What the voxel tests share: the promise every voxel output keeps, settings for a voxel size,
// and the command line's default voxel.
#include <gtest/gtest.h>

#include "approx/analysis/mesh_report.h"
#include "exact/self_intersections.h"
#include "test_support.h"
#include "voxel/level_set_operations.h"

namespace meshpro::voxel_testing {

inline double volume(const Mesh& m) { return report_mesh(m).volume; }

// Closed, manifold (the mesh's invariants, checked), outward and free of self-intersections by
// exact predicates: what every voxel output promises.
inline ::testing::AssertionResult is_valid_solid(const Mesh& m) {
  if (::testing::AssertionResult valid = testing::is_valid(m); !valid) return valid;
  if (!m.is_closed()) return ::testing::AssertionFailure() << "not closed";
  if (m.num_faces() > 0 && !(volume(m) > 0)) return ::testing::AssertionFailure() << "not outward";
  if (const size_t n = exact::count_self_intersections(m))
    return ::testing::AssertionFailure() << n << " self-intersections";
  return ::testing::AssertionSuccess();
}

inline voxel::VoxelSettings settings(double voxel_size) {
  voxel::VoxelSettings s;
  s.voxel_size = voxel_size;
  s.operation = "-test";
  return s;
}

// The command line's default voxel edge (Context::kDefaultVoxelSize) relative to the working mesh's radius.
constexpr double kDefaultRelativeVoxel = 0.01;
inline double default_voxel(const Mesh& working) { return kDefaultRelativeVoxel * bounding_box(working).radius(); }

}  // namespace meshpro::voxel_testing
