// meshpro IN OUT [-op [param ...]] ...
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "approx/io/file_access.h"
#include "cli/memory_policy.h"
#include "cli/pipeline.h"

namespace {
// Ctrl-C or SIGTERM during a long operation must leave no temporary file behind.
void on_signal(int sig) {
  meshpro::remove_pending_temporary();
  ::_exit(128 + sig);
}
}  // namespace

int main(int argc, char** argv) {
  meshpro::apply_memory_policy(argv, meshpro::file_argument_bytes(argc, argv) >= meshpro::kHugePageInputBytes);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return meshpro::cli::run_meshpro(args, std::cout, std::cerr);
}
