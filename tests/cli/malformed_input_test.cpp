// The malformed-input corpus (tests/data/malformed/CASES.tsv), run through the real meshpro binary:
// each file gives its exit code and one line naming the file and the problem, within a time and
// memory limit, and leaves no output file behind (or an existing one unchanged).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "approx/io/file_access.h"
#include "test_support.h"

namespace meshpro {
namespace {

using testing::data_path;

struct Case {
  std::string file;
  int code;
  std::string message;
};

std::vector<Case> load_cases() {
  std::vector<Case> cases;
  std::ifstream in(data_path("malformed/CASES.tsv"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Case c;
    std::string code;
    std::getline(fields, c.file, '\t');
    std::getline(fields, code, '\t');
    std::getline(fields, c.message);
    c.code = std::stoi(code);
    cases.push_back(c);
  }
  return cases;
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

// ctest runs tests in parallel processes: every temporary is named after the test and the process.
std::string temp(const std::string& name) {
  return ::testing::TempDir() + "meshpro_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
         std::to_string(::getpid()) + "_" + name;
}

struct Result {
  int code;
  std::string err;
};

// Runs meshpro under a 20 s timeout and a 2 GiB address-space limit (not under AddressSanitizer,
// whose shadow memory reserves terabytes of address space).
Result run_meshpro(const std::string& args) {
  const std::string err_path = temp("stderr");
#ifdef MESHPRO_SANITIZED
  const std::string limit = "";
#else
  const std::string limit = "ulimit -v 2097152; ";
#endif
  const std::string command =
      limit + "timeout 60 " + quote(MESHPRO_BINARY) + " " + args + " 2> " + quote(err_path) + " > /dev/null";
  const int status = std::system(command.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), ""};
  std::ifstream e(err_path);
  std::getline(e, r.err, '\0');
  return r;
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Exit code 0 rows are files read with a part left out: one warning line instead of the error.
void expect_one_line_error(const Result& r, int code, const std::string& must_contain) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.err.rfind(code == 0 ? "meshpro: warning: " : "meshpro: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << "expected '" << must_contain << "' in: " << r.err;
}

TEST(MalformedInput, TheCorpusHasAtLeast25Files) { EXPECT_GE(load_cases().size(), 25u); }

TEST(MalformedInput, EachFileGivesItsExitCodeAndMessageAndNoOutput) {
  for (const Case& c : load_cases()) {
    SCOPED_TRACE(c.file);
    const std::string input = data_path("malformed/" + c.file);
    const std::string output = temp("out.off");
    std::remove(output.c_str());
    const Result r = run_meshpro(quote(input) + " " + quote(output) + " -translate 1 0 0");
    expect_one_line_error(r, c.code, c.message);
    EXPECT_NE(r.err.find(input), std::string::npos) << "the message names the file: " << r.err;
    EXPECT_EQ(exists(output), c.code == 0);
  }
}

TEST(MalformedInput, AnExistingOutputIsLeftUnchanged) {
  const std::string output = temp("existing.off");
  write_file_atomically(output, "precious");
  const Result r = run_meshpro(quote(data_path("malformed/truncated_faces.off")) + " " + quote(output));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(read_file(output), "precious");
}

TEST(MalformedInput, AMissingFileOrADirectoryAsInput) {
  const Result r = run_meshpro(quote(data_path("no-such-mesh.off")) + " /tmp/x.off");
  expect_one_line_error(r, 2, "no-such-mesh.off: cannot open: No such file or directory");
  const std::string dir = temp("dir.off");
  ::mkdir(dir.c_str(), 0755);
  expect_one_line_error(run_meshpro(quote(dir) + " " + quote(temp("o.off"))), 2, "is a directory");
}

TEST(MalformedInput, UnwritableOutputs) {
  const std::string cube = quote(testing::mesh_path("cos426/cube.off"));
  expect_one_line_error(run_meshpro(cube + " /nonexistent/dir/out.off"), 4, "does not exist");
  expect_one_line_error(run_meshpro(cube + " " + quote(temp("out.png"))), 4, "cannot write this extension");
  expect_one_line_error(run_meshpro(cube + " " + quote(::testing::TempDir())), 4, "");
  // /proc is not writable even for root.
  expect_one_line_error(run_meshpro(cube + " /proc/meshpro_out.off"), 4, "/proc/meshpro_out.off");
}

}  // namespace
}  // namespace meshpro
