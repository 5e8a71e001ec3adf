// The progress hook (what the viewer's bar reads) and the error vocabulary's exit codes and lines.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "approx/common/errors.h"
#include "approx/common/progress.h"

namespace meshpro {
namespace {

std::vector<std::pair<std::string, double>> seen;
void record(const std::string& label, double fraction) { seen.emplace_back(label, fraction); }

TEST(Progress, TheObserverSeesEveryUpdateClampedAndTheEnd) {
  seen.clear();
  Progress::set_observer(record);
  {
    Progress progress("-test: working");
    progress.update(0.25);
    progress.update(1.5);
    progress.update(-1);
  }
  Progress::set_observer(nullptr);
  const std::vector<std::pair<std::string, double>> expected = {
      {"-test: working", 0.25}, {"-test: working", 1.0}, {"-test: working", 0.0}, {"-test: working", -1.0}};
  EXPECT_EQ(seen, expected);
}

TEST(Errors, EachKindIsItsExitCode) {
  EXPECT_EQ(UsageError("u").exit_code(), 1);
  EXPECT_EQ(InputError("i").exit_code(), 2);
  EXPECT_EQ(PreconditionError("p").exit_code(), 3);
  EXPECT_EQ(OutputError("o").exit_code(), 4);
}

TEST(Errors, ALibraryMessageBecomesOneLine) {
  EXPECT_EQ(one_line("CGAL ERROR: precondition violation!\nExpr: is_valid\r\nFile: x.h  \n"),
            "CGAL ERROR: precondition violation! Expr: is_valid  File: x.h");
  EXPECT_EQ(one_line(" \n"), "an unexplained library error");
}

}  // namespace
}  // namespace meshpro
