#pragma once
// The buffer every writer fills. Text reals use the shortest representation that reads back to
// the same double (std::to_chars), which is what makes every text format round-trip
// bit-identically, or C99 hexadecimal floats (printf's %a) when asked; binary values are stored
// little-endian. Writes go through a raw pointer into
// spare capacity: per-character appends to a std::string cost more than the number formatting on
// million-face meshes. The storage is never zero-filled (std::string's resize would touch every
// page twice), and what two threads formatted stays in two blocks, written out one after the
// other instead of copied into one.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "approx/mesh/vec3.h"

namespace meshpro {

// How text reals are written: the shortest decimal that reads back to the same double, or the
// double's own binary digits as a C99 hexadecimal float ("-0x1.8p+1"), which any C library reads.
enum class RealNotation { ShortestDecimal, Hexadecimal };

class OutputBuffer {
 public:
  explicit OutputBuffer(size_t reserve = 0, RealNotation notation = RealNotation::ShortestDecimal)
      : notation_(notation) {
    blocks_.emplace_back(std::max<size_t>(reserve, 256));
  }
  OutputBuffer& operator<<(std::string_view s) {
    std::memcpy(room(s.size()), s.data(), s.size());
    last().used += s.size();
    return *this;
  }
  OutputBuffer& operator<<(char c) {
    *room(1) = c;
    ++last().used;
    return *this;
  }
  OutputBuffer& real(double v) {
    if (v == 0) v = 0;  // write -0 as 0
    char* p = room(32);
    char* end;
    if (notation_ == RealNotation::Hexadecimal) {
      // std::to_chars writes the digits without C's "0x" prefix.
      char* q = p;
      if (v < 0) *q++ = '-', v = -v;
      *q++ = '0', *q++ = 'x';
      end = std::to_chars(q, p + 32, v, std::chars_format::hex).ptr;
    } else {
      end = std::to_chars(p, p + 32, v).ptr;
    }
    last().used += static_cast<size_t>(end - p);
    return *this;
  }
  OutputBuffer& integer(uint64_t v) {
    char* p = room(24);
    last().used += static_cast<size_t>(std::to_chars(p, p + 24, v).ptr - p);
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
    last().used += sizeof(T);
    return *this;
  }
  // Formats items [0, count) with emit(buffer, begin, end), on two threads from kParallelItems
  // items: the second half into a block of its own, which later writes continue.
  template <class Emit>
  OutputBuffer& items_in_parallel(size_t count, size_t bytes_per_item, Emit emit) {
    if (count < kParallelItems) {
      emit(*this, size_t{0}, count);
      return *this;
    }
    const size_t middle = count / 2;
    OutputBuffer second((count - middle) * bytes_per_item, notation_);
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
    for (Block& block : second.blocks_) blocks_.push_back(std::move(block));
    return *this;
  }
  static constexpr size_t kParallelItems = 50000;

  // The bytes, in order, as a few pieces.
  std::vector<std::string_view> pieces() const {
    std::vector<std::string_view> views;
    for (const Block& block : blocks_) views.emplace_back(block.data.get(), block.used);
    return views;
  }
  size_t size() const {
    size_t total = 0;
    for (const Block& block : blocks_) total += block.used;
    return total;
  }
  // The bytes as one string (a copy).
  std::string str() const {
    std::string all;
    all.reserve(size());
    for (const Block& block : blocks_) all.append(block.data.get(), block.used);
    return all;
  }

 private:
  static bool host_is_little_endian() {
    const uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }
  struct FreeBytes {
    void operator()(char* p) const { std::free(p); }
  };
  struct Block {
    explicit Block(size_t bytes) : data(allocate(bytes)), capacity(bytes) {}
    std::unique_ptr<char, FreeBytes> data;
    size_t used = 0;
    size_t capacity;
  };
  static char* allocate(size_t bytes) {
    char* p = static_cast<char*>(std::malloc(bytes));
    if (!p) throw std::bad_alloc();
    return p;
  }
  Block& last() { return blocks_.back(); }
  RealNotation notation_;
  // Room for n more bytes at the end. realloc moves large blocks by remapping pages, not copying.
  char* room(size_t n) {
    Block& b = last();
    if (b.used + n > b.capacity) {
      const size_t grown = std::max(b.capacity * 2, b.used + n);
      char* p = static_cast<char*>(std::realloc(b.data.get(), grown));
      if (!p) throw std::bad_alloc();
      (void)b.data.release();
      b.data.reset(p);
      b.capacity = grown;
    }
    return b.data.get() + b.used;
  }
  std::vector<Block> blocks_;
};

}  // namespace meshpro
