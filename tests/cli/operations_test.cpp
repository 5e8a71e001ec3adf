// Every registered operation, run through the registry on closed inputs: the result is a valid
// mesh, closed wherever the operation keeps the topology. The table must name every operation,
// so one added without a row here fails.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "approx/analysis.h"
#include "approx/io.h"
#include "approx/primitives.h"
#include "cli/pipeline.h"
#include "cli/registry.h"
#include "cli/operation_table.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::data_path;
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;

TEST(Operations, EveryRegisteredOperationHasARow) {
  for (const Operation& op : operations()) EXPECT_TRUE(table().count(op.name)) << "-" << op.name << " has no row in this table";
  for (const auto& [name, row] : table()) EXPECT_TRUE(find_operation(name)) << name << " is in the table but not registered";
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

}  // namespace
}  // namespace meshpro::cli
