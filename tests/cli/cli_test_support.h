#pragma once
// Running the meshpro command line in-process, for the CLI tests.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/pipeline.h"

namespace meshpro::cli::testing {

struct Outcome {
  int code;
  std::string out, err;
};

inline Outcome run(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int code = run_meshpro(args, out, err);
  return {code, out.str(), err.str()};
}

inline std::string temp(const std::string& name) { return ::testing::TempDir() + "meshpro_cli_" + name; }

}  // namespace meshpro::cli::testing
