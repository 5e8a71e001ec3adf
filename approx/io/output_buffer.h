#pragma once
// The buffer every writer fills. Text reals use the shortest representation that reads back to
// the same double (std::to_chars), which is what makes every text format round-trip
// bit-identically; binary values are stored little-endian. Writes go through a raw pointer into
// spare capacity: per-character appends to a std::string cost more than the number formatting on
// million-face meshes.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <thread>

#include "approx/mesh/vec3.h"

namespace meshpro {

class OutputBuffer {
 public:
  explicit OutputBuffer(size_t reserve = 0) { out_.resize(std::max<size_t>(reserve, 256)); }
  OutputBuffer& operator<<(std::string_view s) {
    std::memcpy(room(s.size()), s.data(), s.size());
    used_ += s.size();
    return *this;
  }
  OutputBuffer& operator<<(char c) {
    *room(1) = c;
    ++used_;
    return *this;
  }
  OutputBuffer& real(double v) {
    if (v == 0) v = 0;  // write -0 as 0
    char* p = room(32);
    used_ += static_cast<size_t>(std::to_chars(p, p + 32, v).ptr - p);
    return *this;
  }
  OutputBuffer& integer(uint64_t v) {
    char* p = room(24);
    used_ += static_cast<size_t>(std::to_chars(p, p + 24, v).ptr - p);
    return *this;
  }
  // "x y z" with single spaces.
  OutputBuffer& point(const Vec3& p) {
    real(p.x) << ' ';
    real(p.y) << ' ';
    return real(p.z);
  }
  // A scalar in little-endian byte order.
  template <class T>
  OutputBuffer& binary(T value) {
    char* p = room(sizeof(T));
    std::memcpy(p, &value, sizeof(T));
    if (!host_is_little_endian()) std::reverse(p, p + sizeof(T));
    used_ += sizeof(T);
    return *this;
  }
  // Formats items [0, count) with emit(buffer, begin, end), on two threads from kParallelItems
  // items: the second half into a buffer of its own, appended when both are done.
  template <class Emit>
  OutputBuffer& items_in_parallel(size_t count, size_t bytes_per_item, Emit emit) {
    if (count < kParallelItems) {
      emit(*this, size_t{0}, count);
      return *this;
    }
    const size_t middle = count / 2;
    OutputBuffer second((count - middle) * bytes_per_item);
    std::exception_ptr failure;
    std::thread other([&] {
      try {
        emit(second, middle, count);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    emit(*this, size_t{0}, middle);
    other.join();
    if (failure) std::rethrow_exception(failure);
    return *this << std::string_view(second.out_.data(), second.used_);
  }
  static constexpr size_t kParallelItems = 50000;

  std::string take() {
    out_.resize(used_);
    used_ = 0;
    return std::move(out_);
  }

 private:
  static bool host_is_little_endian() {
    const uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }
  // Room for n more bytes at the end.
  char* room(size_t n) {
    if (used_ + n > out_.size()) out_.resize(std::max(out_.size() * 2, used_ + n));
    return &out_[used_];
  }
  std::string out_;
  size_t used_ = 0;
};

}  // namespace meshpro
