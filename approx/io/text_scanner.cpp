#include "approx/io/text_scanner.h"

#include <fast_float/fast_float.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace meshpro {

std::string describe_token(std::string_view what, std::string_view tok) {
  if (tok.empty()) return "expected " + std::string(what) + ", found the end of the line";
  std::string shown(tok.substr(0, 24));
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "expected " + std::string(what) + ", found '" + shown + (tok.size() > 24 ? "...'" : "'");
}

size_t TextScanner::line_of(const char* where) const {
  return 1 + static_cast<size_t>(std::count(begin_, std::min(where, end_), '\n'));
}

void TextScanner::fail_at(const char* where, const std::string& message) const {
  throw InputError(name_ + ":" + std::to_string(line_of(where)) + ": " + message);
}

namespace {
// A C99 hexadecimal float, as printf's %a writes an exact double ("-0x1.cf66949252defp-2"), which
// fast_float does not read: the whole token [first, last), by strtod, which reads it exactly.
bool hexadecimal_real(const char* first, const char* last, double& value) {
  const char* digits = first + (first < last && (*first == '-' || *first == '+'));
  if (last - digits < 3 || digits[0] != '0' || (digits[1] != 'x' && digits[1] != 'X')) return false;
  const std::string token(first, last);
  char* stop = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &stop);
  return stop == token.c_str() + token.size() && errno != ERANGE;
}
}  // namespace

double TextScanner::real(const char* what) {
  skip_spaces();
  const char* start = p_;
  const char* first = p_;
  if (first < end_ && *first == '+') ++first;  // fast_float rejects a leading '+'
  double value = 0;
  const auto result = fast_float::from_chars(first, end_, value);
  if (result.ec != std::errc() || (result.ptr < end_ && !is_space(*result.ptr))) {
    const char* e = start;
    while (e < end_ && !is_space(*e)) ++e;
    if (hexadecimal_real(start, e, value)) {
      if (!std::isfinite(value)) fail_at(start, std::string(what) + " is not finite");
      p_ = e;
      return value;
    }
    // fast_float refuses "nan"/"inf" spellings it does not know and overflow alike: name them.
    fail_at(start, describe_token(what, std::string_view(start, static_cast<size_t>(e - start))));
  }
  if (!std::isfinite(value)) fail_at(start, std::string(what) + " is not finite");
  p_ = result.ptr;
  return value;
}

Vec3 TextScanner::point(const char* what) {
  Vec3 v;
  v.x = real(what);
  v.y = real(what);
  v.z = real(what);
  return v;
}

int64_t TextScanner::integer(const char* what) {
  skip_spaces();
  const char* start = p_;
  const char* q = p_;
  bool negative = false;
  if (q < end_ && (*q == '-' || *q == '+')) negative = *q++ == '-';
  if (q >= end_ || *q < '0' || *q > '9') {
    const char* e = start;
    while (e < end_ && !is_space(*e)) ++e;
    fail_at(start, describe_token(what, std::string_view(start, static_cast<size_t>(e - start))));
  }
  uint64_t value = 0;
  while (q < end_ && *q >= '0' && *q <= '9') {
    if (value > (uint64_t{1} << 62)) fail_at(start, std::string(what) + " is too large");
    value = value * 10 + static_cast<uint64_t>(*q++ - '0');
  }
  if (q < end_ && !is_space(*q) && *q != '/') {
    const char* e = start;
    while (e < end_ && !is_space(*e)) ++e;
    fail_at(start, describe_token(what, std::string_view(start, static_cast<size_t>(e - start))));
  }
  p_ = q;
  return negative ? -static_cast<int64_t>(value) : static_cast<int64_t>(value);
}

uint64_t TextScanner::count(const char* what, uint64_t limit) {
  const char* start = (skip_spaces(), p_);
  const int64_t n = integer(what);
  if (n < 0) fail_at(start, std::string(what) + " is negative (" + std::to_string(n) + ")");
  if (static_cast<uint64_t>(n) > limit)
    fail_at(start, std::string(what) + " is " + std::to_string(n) + ", more than the file can hold");
  return static_cast<uint64_t>(n);
}

}  // namespace meshpro
