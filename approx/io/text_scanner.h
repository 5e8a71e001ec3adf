#pragma once
// A cursor over an in-memory text file for the line-oriented formats (OFF, OBJ, RAY, PLY header,
// ASCII PLY and STL). Numbers are parsed in place (fast_float for reals); line numbers are computed
// only when an error is reported, so the fast path never counts lines.
#include <cstdint>
#include <string>
#include <string_view>

#include "approx/common/errors.h"
#include "approx/mesh/vec3.h"

namespace meshpro {

class TextScanner {
 public:
  TextScanner(std::string_view data, const std::string& name)
      : begin_(data.data()), p_(data.data()), end_(data.data() + data.size()), name_(name) {}

  bool at_end() const { return p_ >= end_; }
  const char* position() const { return p_; }
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }

  // Skips spaces and tabs (and a '\r' before a newline) on the current line.
  void skip_spaces() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\f' || *p_ == '\v')) ++p_;
  }
  // Skips whitespace, newlines and '#' comments up to the next token.
  void skip_blank_lines_and_comments() {
    while (p_ < end_) {
      const char c = *p_;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
        ++p_;
        continue;
      }
      if (c == '#') {
        skip_line();
        continue;
      }
      break;
    }
  }
  // Moves past the end of the current line.
  void skip_line() {
    while (p_ < end_ && *p_ != '\n') ++p_;
    if (p_ < end_) ++p_;
  }
  // True when only spaces (or a comment) remain on the current line.
  bool at_end_of_line() {
    skip_spaces();
    return p_ >= end_ || *p_ == '\n' || *p_ == '#';
  }
  // The next whitespace-delimited token on the current line ("" at end of line).
  std::string_view token() {
    skip_spaces();
    const char* b = p_;
    while (p_ < end_ && !is_space(*p_)) ++p_;
    return {b, static_cast<size_t>(p_ - b)};
  }
  bool starts_with(std::string_view s) const { return remaining() >= s.size() && std::string_view(p_, s.size()) == s; }
  void advance(size_t n) { p_ += n; }
  void seek(const char* where) { p_ = where; }

  // Reads a real on the current line; fails with `what` in the message when there is none.
  double real(const char* what);
  // Reads a finite point of three reals.
  Vec3 point(const char* what);
  // Reads a signed integer on the current line.
  int64_t integer(const char* what);
  // Reads a non-negative count on the current line, bounded by `limit`.
  uint64_t count(const char* what, uint64_t limit);

  // Throws InputError "name:line: message" at the current position.
  [[noreturn]] void fail(const std::string& message) const { fail_at(p_, message); }
  [[noreturn]] void fail_at(const char* where, const std::string& message) const;
  size_t line_of(const char* where) const;
  const std::string& name() const { return name_; }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

 private:
  const char* begin_;
  const char* p_;
  const char* end_;
  const std::string& name_;
};

// "what: got 'tok'" with the token shortened for the message.
std::string describe_token(std::string_view what, std::string_view tok);

}  // namespace meshpro
