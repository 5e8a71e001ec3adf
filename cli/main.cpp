// meshpro IN OUT [-op [param ...]] ...
#include <malloc.h>
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "approx/file_io.h"
#include "cli/pipeline.h"

namespace {
// Ctrl-C or SIGTERM during a long operation must leave no temporary file behind.
void on_signal(int sig) {
  meshpro::remove_pending_temporary();
  ::_exit(128 + sig);
}
}  // namespace

int main(int argc, char** argv) {
  // Keep large blocks in the heap and reuse them: on VMs every fresh page costs a fault, and a
  // mesh pipeline frees and reallocates buffers of the same sizes over and over.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return meshpro::cli::run_meshpro(args, std::cout, std::cerr);
}
