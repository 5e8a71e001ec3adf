#pragma once
// The meshpro command line: parse, load every input, run the operations in order, write once.
#include <iosfwd>
#include <string>
#include <vector>

#include "cli/registry.h"

namespace meshpro::cli {

struct Step {
  const Operation* op = nullptr;
  Arguments args;
};

struct Invocation {
  bool help = false;
  bool help_markdown = false;
  bool verbose = false;
  std::string input, output;
  std::vector<Step> steps;
};

// Parses the arguments (without argv[0]). Throws UsageError. File parameters are not read yet.
Invocation parse_arguments(const std::vector<std::string>& args);
// Reads every file parameter. Throws InputError naming the file.
void load_file_arguments(Invocation& invocation);
// Runs the steps on context.mesh in order, timing each under -v. Throws meshpro::Error.
void run_steps(Context& context, const std::vector<Step>& steps);

// The whole program: returns the exit code of the CLI contract and prints errors as
// "meshpro: error: ..." on `err`.
int run_meshpro(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace meshpro::cli
