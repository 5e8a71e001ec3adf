#pragma once
// Appends numbers to a text buffer. Reals use the shortest representation that reads back to
// the same double (std::to_chars), which is what makes every text format round-trip bit-identically.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "approx/vec3.h"

namespace meshpro {

class TextWriter {
 public:
  explicit TextWriter(size_t reserve = 0) { out_.reserve(reserve); }
  TextWriter& operator<<(std::string_view s) { out_.append(s); return *this; }
  TextWriter& operator<<(char c) { out_.push_back(c); return *this; }
  TextWriter& real(double v) {
    char buf[32];
    if (v == 0) v = 0;  // write -0 as 0
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, static_cast<size_t>(r.ptr - buf));
    return *this;
  }
  TextWriter& integer(uint64_t v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, static_cast<size_t>(r.ptr - buf));
    return *this;
  }
  // "x y z" with single spaces.
  TextWriter& point(const Vec3& p) {
    real(p.x); out_.push_back(' ');
    real(p.y); out_.push_back(' ');
    return real(p.z);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

}  // namespace meshpro
