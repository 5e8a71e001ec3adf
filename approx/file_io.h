#pragma once
// Whole-file reading and crash-safe writing, shared by every format.
#include <string>

namespace meshpro {

// Reads a whole file. Throws InputError for a missing file, a directory or a read failure.
std::string read_file(const std::string& path);

// Writes content to path through a temporary in the same folder, renamed into place, so a
// failure never leaves a partial or clobbered file. A path that exists and is not a regular file
// (/dev/null, a pipe) is written directly: renaming onto it would replace it. Throws OutputError.
void write_file_atomically(const std::string& path, const std::string& content);

// Removes the temporary of a write in progress; safe to call from a signal handler.
void remove_pending_temporary();

}  // namespace meshpro
