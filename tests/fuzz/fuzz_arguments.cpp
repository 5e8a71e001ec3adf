// libFuzzer target for the command-line parser: the input is split at NUL bytes and newlines into
// arguments. Parsing must succeed or raise meshpro::Error (usage errors, or input errors for file
// parameters that do not exist); nothing else.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "approx/common/errors.h"
#include "cli/pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  std::vector<std::string> args(1);
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(bytes[i]);
    if (c == '\0' || c == '\n')
      args.emplace_back();
    else
      args.back().push_back(c);
  }
  try {
    meshpro::cli::Invocation inv = meshpro::cli::parse_arguments(args);
    (void)inv.steps.size();  // file parameters are not loaded: the fuzzer must not touch the disk
  } catch (const meshpro::Error&) {
  }
  return 0;
}
