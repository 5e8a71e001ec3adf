#pragma once
// The error vocabulary of meshpro. Each kind maps to one exit code of the command-line contract
// (docs/cli.md); every check that raises one runs in release builds too. A library function given
// arguments outside its documented range throws std::invalid_argument instead: the registry
// validates what users type, so that is a caller's bug, not a user's error.
#include <stdexcept>
#include <string>

namespace meshpro {

enum class ErrorKind {
  Usage = 1,         // unknown op, missing or malformed parameter
  Input = 2,         // a file that cannot be read or is malformed
  Precondition = 3,  // an operation's precondition does not hold and could not be repaired
  Output = 4,        // the output could not be written
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  int exit_code() const { return static_cast<int>(kind_); }

 private:
  ErrorKind kind_;
};

struct UsageError : Error {
  explicit UsageError(const std::string& m) : Error(ErrorKind::Usage, m) {}
};
struct InputError : Error {
  explicit InputError(const std::string& m) : Error(ErrorKind::Input, m) {}
};
struct PreconditionError : Error {
  // The message should name the operation and the precondition that failed.
  explicit PreconditionError(const std::string& m) : Error(ErrorKind::Precondition, m) {}
};
struct OutputError : Error {
  explicit OutputError(const std::string& m) : Error(ErrorKind::Output, m) {}
};

// A library's exception message as one line (the error contract is one line per error).
inline std::string one_line(std::string text) {
  for (char& ch : text)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? "an unexplained library error" : text;
}

}  // namespace meshpro
