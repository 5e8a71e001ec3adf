#pragma once
// Sample arguments for every registered operation, shared by the table-driven tests
// (operations_test.cpp, bad_input_test.cpp). An operation missing here fails both.
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/pipeline.h"
#include "cli/registry.h"
#include "test_support.h"

namespace meshpro::cli {

enum class Input { Triangles, Quads };
enum class Closed { Kept, MayOpen, Added };

struct Row {
  std::vector<std::string> args;
  Input input;
  Closed closed;
};

inline const std::map<std::string, Row>& table() {
  const std::string shapes = meshpro::testing::data_path("shapes/");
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
      {"revolution",
       {{shapes + "torus_profile.off", "0", "0", "0", "0", "0", "1", "0.2"}, Input::Triangles, Closed::Kept}},
      {"sweep", {{shapes + "circle_section.off", shapes + "helix_centerline.off"}, Input::Triangles, Closed::Kept}},
      {"analyze", {{}, Input::Triangles, Closed::Kept}},
      {"info", {{}, Input::Triangles, Closed::Kept}},
      {"infojson", {{}, Input::Triangles, Closed::Kept}},
      {"seed", {{"7"}, Input::Triangles, Closed::Kept}},
      {"hexfloat", {{}, Input::Triangles, Closed::Kept}},
      {"fixintersections", {{}, Input::Triangles, Closed::Kept}},
      {"fixholes", {{}, Input::Quads, Closed::Kept}},
      {"fixcracks", {{"0.001"}, Input::Triangles, Closed::Kept}},
      {"intersect", {{shapes + "offset_cube.off"}, Input::Triangles, Closed::Kept}},
      {"subtract", {{shapes + "offset_cube.off"}, Input::Quads, Closed::Kept}},
      {"union", {{shapes + "offset_cube.off"}, Input::Triangles, Closed::Kept}},
      {"crop", {{"0.2", "0.3", "1", "0.1"}, Input::Quads, Closed::MayOpen}},
      {"cropcap", {{"0.2", "0.3", "1", "0.1"}, Input::Triangles, Closed::Kept}},
      {"boolean", {{"voxel"}, Input::Triangles, Closed::Kept}},
      {"voxelsize", {{"0.02"}, Input::Triangles, Closed::Kept}},
      {"voxeladaptivity", {{"0.1"}, Input::Triangles, Closed::Kept}},
      {"voxeltriangles", {{}, Input::Triangles, Closed::Kept}},
      {"voxelremesh", {{"0.02"}, Input::Quads, Closed::Kept}},
      {"offset", {{"0.05"}, Input::Triangles, Closed::Kept}},
  };
  return rows;
}

// Parses "-op params..." as meshpro would, loads its file parameters, runs it on `input` through
// the pipeline and returns the result. Throws meshpro::Error as the pipeline does.
inline Mesh run_operation(const Operation& op, const std::vector<std::string>& params, Mesh input) {
  std::vector<std::string> args = {"in.off", "out.off", "-" + op.name};
  args.insert(args.end(), params.begin(), params.end());
  Invocation inv = parse_arguments(args);
  load_file_arguments(inv);
  Context context;
  std::ostringstream sink;
  context.report = &sink;
  context.log = &sink;
  context.mesh = std::move(input);
  run_steps(context, inv.steps);
  return std::move(context.mesh);
}

}  // namespace meshpro::cli
