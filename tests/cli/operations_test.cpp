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
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::data_path;
using meshpro::testing::is_valid;
using meshpro::testing::mesh_path;

enum class Input { Triangles, Quads };
enum class Closed { Kept, MayOpen, Added };

struct Row {
  std::vector<std::string> args;
  Input input;
  Closed closed;
};

const std::map<std::string, Row>& table() {
  const std::string shapes = data_path("shapes/");
  static const std::map<std::string, Row> rows = {
      {"translate", {{"1", "2", "3"}, Input::Triangles, Closed::Kept}},
      {"scale", {{"2", "0.5", "1"}, Input::Triangles, Closed::Kept}},
      {"rotate", {{"1", "0", "0", "0", "1", "1", "0"}, Input::Triangles, Closed::Kept}},
      {"noise", {{"0.3"}, Input::Triangles, Closed::Kept}},
      {"inflate", {{"0.5"}, Input::Triangles, Closed::Kept}},
      {"fun", {{}, Input::Triangles, Closed::Kept}},
      {"smooth", {{}, Input::Triangles, Closed::Kept}},
      {"sharpen", {{}, Input::Triangles, Closed::Kept}},
      {"smoothbilateral", {{}, Input::Triangles, Closed::Kept}},
      {"truncate", {{"0.3"}, Input::Quads, Closed::Kept}},
      {"bevel", {{"0.2"}, Input::Quads, Closed::Kept}},
      {"splitfaces", {{}, Input::Quads, Closed::Kept}},
      {"starfaces", {{"0.3"}, Input::Quads, Closed::Kept}},
      {"splitlongedges", {{"0.1"}, Input::Triangles, Closed::Kept}},
      {"collapseshortedges", {{"0.2"}, Input::Triangles, Closed::Kept}},
      {"vertexcluster", {{"0.2"}, Input::Triangles, Closed::MayOpen}},
      {"clustervertices", {{"0.3", "0.2", "0.25"}, Input::Triangles, Closed::MayOpen}},
      {"simplify", {{"0.3"}, Input::Triangles, Closed::Kept}},
      {"loop", {{}, Input::Triangles, Closed::Kept}},
      {"catmullclark", {{}, Input::Quads, Closed::Kept}},
      {"bezier", {{shapes + "bump_grid_4x4.off", "4", "4"}, Input::Triangles, Closed::Added}},
      {"bspline", {{shapes + "wave_grid_6x6.off", "6", "6"}, Input::Triangles, Closed::Added}},
      {"revolution", {{shapes + "torus_profile.off", "0", "0", "0", "0", "0", "1", "0.2"}, Input::Triangles, Closed::Kept}},
      {"sweep", {{shapes + "circle_section.off", shapes + "helix_centerline.off"}, Input::Triangles, Closed::Kept}},
      {"analyze", {{}, Input::Triangles, Closed::Kept}},
      {"info", {{}, Input::Triangles, Closed::Kept}},
      {"seed", {{"7"}, Input::Triangles, Closed::Kept}},
  };
  return rows;
}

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
