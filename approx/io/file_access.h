#pragma once
// Whole-file reading and crash-safe writing, shared by every format.
#include <string>
#include <string_view>
#include <vector>

namespace meshpro {

// A whole file in memory: regular files are mapped (no copy, no zero-filled buffer), anything
// else (pipes, devices) is read into a buffer.
class FileContents {
 public:
  explicit FileContents(const std::string& path);  // throws InputError
  ~FileContents();
  FileContents(const FileContents&) = delete;
  FileContents& operator=(const FileContents&) = delete;
  std::string_view view() const {
    return mapped_ ? std::string_view(static_cast<const char*>(mapped_), size_) : std::string_view(buffer_);
  }

 private:
  void* mapped_ = nullptr;
  size_t size_ = 0;
  std::string buffer_;
};

// Reads a whole file. Throws InputError for a missing file, a directory or a read failure.
std::string read_file(const std::string& path);

// Writes content to path through a temporary in the same folder, renamed into place, so a
// failure never leaves a partial or clobbered file. A path that exists and is not a regular file
// (/dev/null, a pipe) is written directly: renaming onto it would replace it. Throws OutputError.
void write_file_atomically(const std::string& path, const std::vector<std::string_view>& pieces);
void write_file_atomically(const std::string& path, std::string_view content);

// Writes the pieces to fd in order, retrying short and interrupted writes; false on failure, errno
// telling why.
bool write_all(int fd, const std::vector<std::string_view>& pieces);

// Removes the temporary of a write in progress; safe to call from a signal handler.
void remove_pending_temporary();

}  // namespace meshpro
