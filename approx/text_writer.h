#pragma once
// Appends numbers to a text buffer. Reals use the shortest representation that reads back to
// the same double (std::to_chars), which is what makes every text format round-trip bit-identically.
// Writes go through a raw pointer into spare capacity: per-character appends to a std::string cost
// more than the number formatting on million-face meshes.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "approx/vec3.h"

namespace meshpro {

class TextWriter {
 public:
  explicit TextWriter(size_t reserve = 0) { out_.resize(std::max<size_t>(reserve, 256)); }
  TextWriter& operator<<(std::string_view s) {
    std::memcpy(room(s.size()), s.data(), s.size());
    used_ += s.size();
    return *this;
  }
  TextWriter& operator<<(char c) {
    *room(1) = c;
    ++used_;
    return *this;
  }
  TextWriter& real(double v) {
    if (v == 0) v = 0;  // write -0 as 0
    char* p = room(32);
    used_ += static_cast<size_t>(std::to_chars(p, p + 32, v).ptr - p);
    return *this;
  }
  TextWriter& integer(uint64_t v) {
    char* p = room(24);
    used_ += static_cast<size_t>(std::to_chars(p, p + 24, v).ptr - p);
    return *this;
  }
  // "x y z" with single spaces.
  TextWriter& point(const Vec3& p) {
    real(p.x) << ' ';
    real(p.y) << ' ';
    return real(p.z);
  }
  std::string take() {
    out_.resize(used_);
    used_ = 0;
    return std::move(out_);
  }

 private:
  // Room for n more bytes at the end.
  char* room(size_t n) {
    if (used_ + n > out_.size()) out_.resize(std::max(out_.size() * 2, used_ + n));
    return &out_[used_];
  }
  std::string out_;
  size_t used_ = 0;
};

}  // namespace meshpro
