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
  // -help, -help markdown (the README's table), -help man (the man page), -help bash (completion).
  enum class HelpFormat { Text, Markdown, Man, Bash } help_format = HelpFormat::Text;
  bool version = false;  // -version, --version
  bool verbose = false;
  std::string input, output;
  std::vector<Step> steps;
};

// "8 vertices, 12 edges, 6 faces": the counts -v prints after each step (any mesh type with
// num_vertices, num_edges and num_faces: ours or the exact one).
template <class AnyMesh>
std::string mesh_counts(const AnyMesh& m) {
  return std::to_string(m.num_vertices()) + " vertices, " + std::to_string(m.num_edges()) + " edges, " +
         std::to_string(m.num_faces()) + " faces";
}

// Parses one operation's parameters from their words (the command line's, or the viewer's fields),
// with the command line's checks. Throws UsageError.
Step parse_step(const Operation& op, const std::vector<std::string>& tokens);
// Parses the arguments (without argv[0]). Throws UsageError. File parameters are not read yet.
Invocation parse_arguments(const std::vector<std::string>& args);
// Reads every file parameter. Throws InputError naming the file.
void load_file_arguments(Invocation& invocation);
void load_file_arguments(Step& step);
// Refuses, before any work, an output that cannot be written or would overwrite the input
// (OutputError naming the path; UsageError for an unknown mesh format).
void check_output_path(const std::string& input, const std::string& output);
// The same without the format: any file (an image) in an existing, writable folder, not the input.
void check_output_location(const std::string& input, const std::string& output);
// Runs one operation; any std::exception other than meshpro::Error and bad_alloc becomes a
// PreconditionError naming the operation (exit 3).
void run_operation(const Operation& op, Context& context, const Arguments& args);
// Runs the steps on context.mesh in order, timing each under -v. Throws meshpro::Error.
void run_steps(Context& context, const std::vector<Step>& steps);

// The whole program: returns the exit code of the CLI contract and prints errors as
// "meshpro: error: ..." on `err`.
int run_meshpro(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace meshpro::cli
