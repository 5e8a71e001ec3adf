// -help against the registry, the README and docs/cli.md, and usage errors: every parameter checked
// when the command line is read.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "approx/io/mesh_io.h"
#include "cli/registry.h"
#include "cli_test_support.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

using meshpro::testing::mesh_path;
using testing::Outcome;
using testing::run;
using testing::temp;

TEST(Help, ListsEveryRegisteredOperationWithItsParameters) {
  const Outcome r = run({"-help"});
  EXPECT_EQ(r.code, 0);
  for (const Operation& op : operations()) {
    std::string head = "-" + op.name;
    if (!op.params.empty()) head += " " + parameter_list(op);
    EXPECT_NE(r.out.find(head), std::string::npos) << head;
  }
}

// The version line names the project's version and the commit built: the repository's HEAD when
// the tests run in the clone they were built from (a clone without git says "unknown commit").
TEST(Version, PrintsTheProjectVersionAndTheCommitAndVerboseRunsStartWithIt) {
  for (const char* flag : {"-version", "--version"}) {
    const Outcome r = run({flag});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("meshpro " MESHPRO_TEST_VERSION " (", 0), 0u) << r.out;
    EXPECT_TRUE(r.out.find("(commit ") != std::string::npos || r.out.find("(unknown commit)") != std::string::npos)
        << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  const Outcome verbose = run({mesh_path("cos426/tetra.off"), temp("version_tetra.off"), "-v"});
  EXPECT_EQ(verbose.code, 0) << verbose.err;
  EXPECT_EQ(verbose.err.rfind("meshpro: meshpro " MESHPRO_TEST_VERSION " (", 0), 0u) << verbose.err;
  EXPECT_EQ(run({mesh_path("cos426/tetra.off"), temp("version_tetra.off")}).err, "");
}

std::string repository_file(const std::string& relative) {
  std::ifstream in(std::string(MESHPRO_TEST_DATA) + "/../../" + relative);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The generated operations table of a page, between its markers.
std::string operations_table_of(const std::string& page) {
  const std::string begin = "<!-- operations:begin -->\n", end = "<!-- operations:end -->";
  const size_t b = page.find(begin), e = page.find(end);
  if (b == std::string::npos || e == std::string::npos) return "(no operations markers)";
  return page.substr(b + begin.size(), e - b - begin.size());
}

TEST(Help, TheReadmeTableIsTheRegistrysTable) {
  EXPECT_EQ(operations_table_of(repository_file("README.md")), markdown_table())
      << "regenerate the README table with: build/meshpro -help markdown";
  EXPECT_EQ(run({"-help", "markdown"}).out, markdown_table());
}

TEST(Help, TheContractPageIsWhatHelpPrints) {
  const std::string page = repository_file("docs/cli.md");
  EXPECT_EQ(operations_table_of(page), markdown_table())
      << "regenerate the table of docs/cli.md with: build/meshpro -help markdown";
  const std::string help = run({"-help"}).out;
  // Every exit code -help lists ("exit codes: 0 success, 1 usage, ...") has its row on the page.
  const size_t codes = help.find("exit codes: ");
  ASSERT_NE(codes, std::string::npos);
  std::istringstream line(help.substr(codes + 12, help.find('\n', codes) - codes - 12));
  std::string item;
  size_t listed = 0;
  while (std::getline(line, item, ',')) {
    const int code = std::stoi(item);
    EXPECT_NE(page.find("| " + std::to_string(code) + " |"), std::string::npos) << "exit code " << code;
    ++listed;
  }
  EXPECT_EQ(listed, 5u);
  for (const char* flag : {"| `-help` |", "| `-v` |"}) EXPECT_NE(page.find(flag), std::string::npos) << flag;
}

TEST(Help, TheOriginalParameterOrderIsKept) {
  EXPECT_EQ(parameter_list(*find_operation("rotate")), "angle px py pz vx vy vz");
  EXPECT_EQ(parameter_list(*find_operation("translate")), "dx dy dz");
  EXPECT_EQ(parameter_list(*find_operation("scale")), "sx sy sz");
}

TEST(Usage, ErrorsAreOneLineWithExitCodeOne) {
  const std::string in = mesh_path("cos426/cube.off"), out = temp("u.off");
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{in, out, "-frobnicate"},                  // unknown op
                                             {in, out, "-translate", "1", "2"},         // missing parameter
                                             {in, out, "-translate", "1", "x", "3"},    // not a number
                                             {in, out, "-translate", "1", "nan", "3"},  // not finite
                                             {in, out, "-scale", "1", "2", "3e"},       // trailing junk
                                             {in, out, "-seed", "1.5"},                 // not an integer
                                             {in},                                      // no OUT
                                             {in, out, "extra"},                        // too many files
                                             {in, out, "-rotate", "1", "0", "0", "0", "0", "0", "0"}}) {  // zero axis
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("meshpro: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Usage, EveryRangeIsCheckedWhenTheCommandLineIsRead) {
  const std::string in = mesh_path("cos426/cube.off"), out = temp("ranges.off");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"-truncate", "0.7"}, "-truncate: parameter t must be in [0, 0.5], got '0.7'"},
      {{"-bevel", "0"}, "-bevel: parameter t must be in (0, 0.5], got '0'"},
      {{"-simplify", "1.5"}, "-simplify: parameter f must be in [0, 1], got '1.5'"},
      {{"-bezier", in, "0", "4"}, "-bezier: parameter m must be from 1 to 1000000, got '0'"},
      {{"-crop", "0", "0", "0", "1"}, "-crop: (a b c) is a direction and must not be zero"},
      {{"-revolution", in, "0", "0", "0", "0", "0", "1", "0"},
       "-revolution: parameter angle_step must be positive, got '0'"},
      {{"-fixcracks", "0"}, "-fixcracks: parameter eps must be positive, got '0'"},
      {{"-splitlongedges", "0"}, "-splitlongedges: parameter len must be positive, got '0'"},
  };
  for (const auto& [ops, message] : cases) {
    std::vector<std::string> args = {in, out};
    args.insert(args.end(), ops.begin(), ops.end());
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 1) << message;
    EXPECT_EQ(r.err, "meshpro: error: " + message + "\n");
  }
}

TEST(Usage, NegativeNumbersAreParametersNotOperations) {
  const std::string out = temp("neg.off");
  const Outcome r = run({mesh_path("cos426/cube.off"), out, "-translate", "-1", "-2.5", "-3e-1"});
  ASSERT_EQ(r.code, 0) << r.err;
  const Mesh m = read_mesh(out);
  EXPECT_EQ(m.position(0), Vec3(-1.5, -3.0, 0.5 - 0.3));
}

}  // namespace
}  // namespace meshpro::cli
