// Bad input for every registered operation: each either gives a valid mesh with finite
// coordinates or one of meshpro's errors (which the CLI turns into one line and an exit code);
// never a crash, a hang or another exception. Rows come from operation_table.h, so a new
// operation is covered by default.
#include <gtest/gtest.h>

#include <sstream>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "cli/operation_table.h"
#include "cli/pipeline.h"
#include "cli/registry.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::is_valid;
using meshpro::testing::soup_of;

struct BadMesh {
  const char* name;
  PolygonSoup soup;
};

std::vector<BadMesh> bad_meshes() {
  const double big = 1e300, tiny = 1e-300;
  return {
      {"empty", soup_of({}, {})},
      {"single triangle", soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}})},
      {"isolated vertices only", soup_of({{0, 0, 0}, {1, 2, 3}, {4, 5, 6}}, {})},
      {"zero-area triangles", soup_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}})},
      {"duplicate faces", soup_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 2}, {2, 1, 0}})},
      {"coordinates of 1e300", soup_of({{big, 0, 0}, {0, big, 0}, {0, 0, big}, {-big, -big, -big}},
                                       {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}})},
      {"coordinates of 1e-300", soup_of({{tiny, 0, 0}, {0, tiny, 0}, {0, 0, tiny}, {-tiny, -tiny, -tiny}},
                                        {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}})},
      {"all points equal", soup_of({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, {{0, 1, 2}})},
  };
}

// Runs one operation; returns "" on success with a valid finite mesh, or the error's exit code.
std::string run_one(const Operation& op, const std::vector<std::string>& params, const PolygonSoup& input) {
  try {
    const Mesh result = run_operation(op, params, Mesh::from_soup(input));
    if (!is_valid(result)) return "invalid mesh";
    for (const Vec3& p : result.positions())
      if (!is_finite(p)) return "non-finite coordinate";
    return "";
  } catch (const Error& e) {
    return "exit " + std::to_string(e.exit_code());
  }
}

TEST(BadInput, EveryOperationCopesWithEveryBadMesh) {
  for (const Operation& op : operations()) {
    const auto row = table().find(op.name);
    ASSERT_NE(row, table().end()) << "-" << op.name << " has no row in operation_table.h";
    for (const BadMesh& bad : bad_meshes()) {
      SCOPED_TRACE("-" + op.name + " on " + bad.name);
      const std::string outcome = run_one(op, row->second.args, bad.soup);
      EXPECT_TRUE(outcome.empty() || outcome.rfind("exit ", 0) == 0) << outcome;
    }
  }
}

// Every file parameter of every operation, given a file that does not exist (exit 2, before any
// work) and an empty mesh file (a valid result or one of meshpro's errors).
TEST(BadInput, EveryFileParameterCopesWithAMissingAndAnEmptyFile) {
  const PolygonSoup sphere = read_mesh(meshpro::testing::mesh_path("cos426/ico.off")).to_soup();
  const std::string missing = meshpro::testing::data_path("shapes/no-such-mesh.off");
  const std::string empty = meshpro::testing::data_path("shapes/empty.off");
  size_t file_parameters = 0;
  for (const Operation& op : operations()) {
    const auto row = table().find(op.name);
    ASSERT_NE(row, table().end()) << "-" << op.name << " has no row in operation_table.h";
    for (size_t k = 0; k < op.params.size(); ++k) {
      if (op.params[k].type != ParamType::File) continue;
      ++file_parameters;
      SCOPED_TRACE("-" + op.name + " " + op.params[k].name);
      std::vector<std::string> args = row->second.args;
      args[k] = missing;
      try {
        run_operation(op, args, Mesh::from_soup(sphere));
        ADD_FAILURE() << "a missing file was accepted";
      } catch (const Error& e) {
        EXPECT_EQ(e.exit_code(), 2);
        EXPECT_NE(std::string(e.what()).find("no-such-mesh.off"), std::string::npos) << e.what();
      }
      args[k] = empty;
      const std::string outcome = run_one(op, args, sphere);
      EXPECT_TRUE(outcome.empty() || outcome.rfind("exit ", 0) == 0) << outcome;
    }
  }
  EXPECT_GE(file_parameters, 8u);  // the three booleans, -bezier, -bspline, -revolution, -sweep's two
}

// Parameters out of range: a usage error (exit 1), or a precondition error naming the operation.
TEST(BadInput, ParametersOutOfRangeAreRefusedWithTheirExitCode) {
  const PolygonSoup sphere = read_mesh(meshpro::testing::mesh_path("cos426/ico.off")).to_soup();
  const PolygonSoup cube = read_mesh(meshpro::testing::mesh_path("cos426/cube.off")).to_soup();
  const std::string shapes = meshpro::testing::data_path("shapes/");
  const struct {
    const char* op;
    std::vector<std::string> params;
    const PolygonSoup* input;
    const char* expected;
  } cases[] = {
      {"truncate", {"0.7"}, &cube, "exit 1"},
      {"truncate", {"-0.1"}, &cube, "exit 1"},
      {"bevel", {"0"}, &cube, "exit 1"},
      {"noise", {"-1"}, &sphere, "exit 1"},
      {"vertexcluster", {"-1"}, &sphere, "exit 1"},
      {"vertexcluster", {"0"}, &sphere, "exit 1"},
      {"clustervertices", {"0", "1", "1"}, &sphere, "exit 1"},
      {"splitlongedges", {"0"}, &sphere, "exit 1"},
      {"collapseshortedges", {"-2"}, &sphere, "exit 1"},
      {"simplify", {"1.5"}, &sphere, "exit 1"},
      {"simplify", {"0.5"}, &cube, "exit 3"},
      {"loop", {}, &cube, "exit 3"},
      {"rotate", {"1", "0", "0", "0", "0", "0", "0"}, &sphere, "exit 1"},
      {"revolution", {shapes + "torus_profile.off", "0", "0", "0", "0", "0", "1", "0"}, &sphere, "exit 1"},
      {"bezier", {shapes + "bump_grid_4x4.off", "5", "5"}, &sphere, "exit 3"},
      {"bspline", {shapes + "bump_grid_4x4.off", "2", "8"}, &sphere, "exit 3"},
      {"scale", {"1e308", "1e308", "1e308"}, &sphere, ""},  // finite: allowed
      {"voxelsize", {"0"}, &sphere, "exit 1"},
      {"voxelsize", {"-0.01"}, &sphere, "exit 1"},
      {"voxelremesh", {"0"}, &sphere, "exit 1"},
      {"voxeladaptivity", {"1.5"}, &sphere, "exit 1"},
      {"offset", {"-2"}, &sphere, ""},  // shrunk away: the empty mesh, not an error
      {"fixcracks", {"0"}, &sphere, "exit 1"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string("-") + c.op);
    EXPECT_EQ(run_one(*find_operation(c.op), c.params, *c.input), c.expected);
  }
  // Not numbers at all: refused by the parser before any work.
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"in.off", "out.off", "-starfaces", "nan"},
                                             {"in.off", "out.off", "-truncate", "inf"},
                                             {"in.off", "out.off", "-bezier", "x.off", "4"},
                                             {"in.off", "out.off", "-boolean", "fast"},
                                             {"in.off", "out.off", "-offset", "nan"}}) {
    EXPECT_THROW(parse_arguments(args), UsageError);
  }
}

}  // namespace
}  // namespace meshpro::cli
