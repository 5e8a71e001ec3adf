#pragma once
// How meshpro's programs (and the benchmarks, for every tool alike) allocate memory. A mesh
// pipeline frees and reallocates buffers of the same large sizes over and over, and on virtual
// machines every fresh 4 KB page costs a fault of several microseconds, which large pipelines pay
// on every buffer they grow.
#include <cstddef>

namespace meshpro {

// Call first thing in main. Keeps large blocks in the heap for reuse (mallopt). With
// `huge_pages`, and unless the user already set glibc.malloc.hugetlb in GLIBC_TUNABLES, it also
// restarts the program once with that tunable at 1, so glibc backs the heap with transparent huge
// pages: the tunable is read only at start-up, so the restart is an exec of the same program with
// the same arguments (same process id). It costs one more start-up, so callers ask for it only
// when the work is large. If the exec fails the program carries on as it is.
void apply_memory_policy(char** argv, bool huge_pages);

// The total size of the arguments that name regular files: how large the work will be, roughly.
size_t file_argument_bytes(int argc, char** argv);
// Inputs of at least this many bytes (about 100k faces) pay for the restart many times over.
inline constexpr size_t kHugePageInputBytes = size_t{4} << 20;

}  // namespace meshpro
