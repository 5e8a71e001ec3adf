#include "cli/memory_policy.h"

#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace meshpro {

void apply_memory_policy(char** argv, bool huge_pages) {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // One arena for every thread: the second thread of a parallel pass would otherwise allocate
  // in an arena of its own, which gives its memory back and faults it in again on every call.
  mallopt(M_ARENA_MAX, 1);
  if (!huge_pages) return;
  const char* existing = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = existing ? existing : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;  // set: by us, or the user's choice
  const std::string with_huge_pages =
      tunables.empty() ? "glibc.malloc.hugetlb=1" : tunables + ":glibc.malloc.hugetlb=1";
  if (::setenv("GLIBC_TUNABLES", with_huge_pages.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // Only reached when the exec failed (no /proc): go on as we are, with the environment as it was.
  if (existing)
    ::setenv("GLIBC_TUNABLES", existing, 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
}

size_t file_argument_bytes(int argc, char** argv) {
  size_t total = 0;
  for (int i = 1; i < argc; ++i) {
    struct stat st;
    if (::stat(argv[i], &st) == 0 && S_ISREG(st.st_mode)) total += static_cast<size_t>(st.st_size);
  }
  return total;
}

}  // namespace meshpro
