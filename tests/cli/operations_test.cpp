// Every registered operation, run through the registry on closed inputs: the result is a valid
// mesh, closed wherever the operation keeps the topology. The table must name every operation,
// so one added without a row here fails.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "approx/analysis/mesh_report.h"
#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"
#include "cli/operation_table.h"
#include "cli/pipeline.h"
#include "cli/registry.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::data_path;
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;

TEST(Operations, EveryRegisteredOperationHasARow) {
  for (const Operation& op : operations())
    EXPECT_TRUE(table().count(op.name)) << "-" << op.name << " has no row in this table";
  for (const auto& [name, row] : table())
    EXPECT_TRUE(find_operation(name)) << name << " is in the table but not registered";
}

TEST(Operations, EachGivesAValidMeshAndKeepsClosedInputsClosed) {
  for (const Operation& op : operations()) {
    SCOPED_TRACE("-" + op.name);
    const auto it = table().find(op.name);
    if (it == table().end()) continue;
    const Row& row = it->second;
    const Mesh input = row.input == Input::Triangles ? geodesic_sphere(6) : read_mesh(mesh_path("cos426/cube.off"));
    ASSERT_TRUE(input.is_closed());
    const Mesh result = run_operation(op, row.args, input);
    EXPECT_TRUE(is_valid(result));
    EXPECT_GT(result.num_faces(), 0u);
    if (row.closed == Closed::Kept) {
      EXPECT_TRUE(result.is_closed());
    }
    for (const Vec3& p : result.positions()) ASSERT_TRUE(is_finite(p));
  }
}

// Settings and reports (-seed, -boolean, -voxelsize, -info, -analyze, ...) leave the mesh exactly
// as it was; each setting then shows its effect on the operation that follows it.
TEST(Operations, SettingsAndReportsLeaveTheMeshExactlyAsItWas) {
  const Mesh input = geodesic_sphere(3);
  for (const Operation& op : operations()) {
    if (op.changes_mesh) continue;
    SCOPED_TRACE("-" + op.name);
    const Mesh result = run_operation(op, table().at(op.name).args, input);
    EXPECT_EQ(result.positions(), input.positions());
    EXPECT_EQ(result.num_faces(), input.num_faces());
    EXPECT_EQ(result.num_edges(), input.num_edges());
  }
}

Mesh run_steps_on(const std::vector<std::string>& ops, const Mesh& input) {
  std::vector<std::string> args = {"in.off", "out.off"};
  args.insert(args.end(), ops.begin(), ops.end());
  Invocation inv = parse_arguments(args);
  load_file_arguments(inv);
  Context context;
  std::ostringstream sink;
  context.report = context.log = &sink;
  context.mesh = input;
  run_steps(context, inv.steps);
  return std::move(context.mesh);
}

TEST(Operations, EachSettingChangesWhatFollowsIt) {
  const Mesh cube = read_mesh(mesh_path("cos426/cube.off"));
  const Mesh quads = run_steps_on({"-voxelremesh", "0.1"}, cube);
  const Mesh triangles = run_steps_on({"-voxeltriangles", "-voxelremesh", "0.1"}, cube);
  EXPECT_EQ(report_mesh(quads).faces_by_degree.count(3), 0u);
  EXPECT_EQ(report_mesh(triangles).faces_by_degree.count(4), 0u);
  EXPECT_EQ(triangles.num_faces(), 2 * quads.num_faces());
  const Mesh coarse = run_steps_on({"-voxelsize", "0.1", "-offset", "0.1"}, cube);
  const Mesh fine = run_steps_on({"-voxelsize", "0.05", "-offset", "0.1"}, cube);
  EXPECT_GT(fine.num_faces(), 3 * coarse.num_faces());
  const Mesh adaptive = run_steps_on({"-voxeladaptivity", "1", "-voxelremesh", "0.1"}, cube);
  EXPECT_LT(adaptive.num_faces(), quads.num_faces());
  // -boolean voxel: the union of two cubes rounds their edges (the exact union keeps 8 corners).
  const std::string other = data_path("shapes/offset_cube.off");
  const Mesh exact_union = run_steps_on({"-union", other}, cube);
  const Mesh voxel_union = run_steps_on({"-boolean", "voxel", "-union", other}, cube);
  EXPECT_LT(exact_union.num_vertices(), 100u);
  EXPECT_GT(voxel_union.num_vertices(), 1000u);
  EXPECT_NE(run_steps_on({"-seed", "1", "-noise", "0.2"}, cube).positions(),
            run_steps_on({"-seed", "2", "-noise", "0.2"}, cube).positions());
}

}  // namespace
}  // namespace meshpro::cli
