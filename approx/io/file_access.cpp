#include "approx/io/file_access.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "approx/common/errors.h"

namespace meshpro {

namespace {
// The temporary being written, for remove_pending_temporary(); a fixed buffer so that a signal
// handler can read it without allocating.
char g_pending_temporary[4096] = {0};
volatile sig_atomic_t g_has_pending_temporary = 0;

std::string describe_errno() { return std::strerror(errno); }

}  // namespace

bool write_all(int fd, const std::vector<std::string_view>& pieces) {
  for (const std::string_view piece : pieces) {
    const char* p = piece.data();
    size_t left = piece.size();
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
      left -= static_cast<size_t>(n);
    }
  }
  return true;
}

FileContents::FileContents(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open: " + describe_errno());
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a mesh file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open: " + describe_errno());
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    size_ = static_cast<size_t>(st.st_size);
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      mapped_ = p;
      ::close(fd);
      return;
    }
  }
  size_t used = 0;
  buffer_.resize(size_t{1} << 16);
  while (true) {
    if (used == buffer_.size()) buffer_.resize(buffer_.size() * 2);
    const ssize_t n = ::read(fd, &buffer_[used], buffer_.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = describe_errno();
      ::close(fd);
      throw InputError(path + ": read failed: " + why);
    }
    if (n == 0) break;
    used += static_cast<size_t>(n);
  }
  buffer_.resize(used);
  ::close(fd);
}

FileContents::~FileContents() {
  if (mapped_) ::munmap(mapped_, size_);
}

std::string read_file(const std::string& path) { return std::string(FileContents(path).view()); }

void write_file_atomically(const std::string& path, std::string_view content) {
  write_file_atomically(path, std::vector<std::string_view>{content});
}

void write_file_atomically(const std::string& path, const std::vector<std::string_view>& content) {
  struct stat st;
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw OutputError(path + ": is a directory");
  if (exists && !S_ISREG(st.st_mode)) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw OutputError(path + ": cannot open for writing: " + describe_errno());
    const bool ok = write_all(fd, content);
    ::close(fd);
    if (!ok) throw OutputError(path + ": write failed: " + describe_errno());
    return;
  }
  std::string tmp = path + ".tmp-XXXXXX";
  if (tmp.size() >= sizeof g_pending_temporary) throw OutputError(path + ": path too long");
  std::memcpy(g_pending_temporary, tmp.c_str(), tmp.size() + 1);
  const int fd = ::mkstemp(g_pending_temporary);
  if (fd < 0) throw OutputError(path + ": cannot create a file there: " + describe_errno());
  g_has_pending_temporary = 1;
  tmp = g_pending_temporary;
  // Keep the permissions of a file we replace; new files get the usual 0666 & ~umask.
  mode_t mode = 0666;
  if (exists) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  ::fchmod(fd, mode);
  // No fsync: the rename guards against a failed or killed process (the promise of the CLI);
  // syncing would cost more than the whole OFF write on large meshes.
  const bool ok = write_all(fd, content);
  const std::string why = ok ? "" : describe_errno();
  ::close(fd);
  if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = ok ? describe_errno() : why;
    ::unlink(tmp.c_str());
    g_has_pending_temporary = 0;
    throw OutputError(path + ": write failed: " + reason);
  }
  g_has_pending_temporary = 0;
}

void remove_pending_temporary() {
  if (g_has_pending_temporary) ::unlink(g_pending_temporary);
}

}  // namespace meshpro
