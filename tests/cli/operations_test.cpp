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
    std::vector<std::string> args = {"in.off", "out.off", "-" + op.name};
    args.insert(args.end(), row.args.begin(), row.args.end());
    Invocation inv = parse_arguments(args);
    load_file_arguments(inv);
    Context context;
    std::ostringstream sink;
    context.report = &sink;
    context.log = &sink;
    context.mesh = row.input == Input::Triangles ? geodesic_sphere(6) : read_mesh(mesh_path("cos426/cube.off"));
    ASSERT_TRUE(context.mesh.is_closed());
    run_steps(context, inv.steps);
    EXPECT_TRUE(is_valid(context.mesh));
    EXPECT_GT(context.mesh.num_faces(), 0u);
    if (row.closed == Closed::Kept) EXPECT_TRUE(context.mesh.is_closed());
    for (const Vec3& p : context.mesh.positions()) ASSERT_TRUE(is_finite(p));
  }
}

}  // namespace
}  // namespace meshpro::cli
