// assemble_apng OUT.png DELAY_MS FRAME.png...: joins PNG frames of one size into an animated
// PNG that loops forever. The frames' compressed image data is moved over unchanged (IDAT for
// the first frame, fdAT for the others), so no image is decoded or re-encoded.
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "approx/common/errors.h"
#include "approx/io/file_access.h"

namespace {
using meshpro::InputError;

struct Chunk {
  std::string type, data;
};

uint32_t read_u32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) | (uint32_t(uint8_t(s[at + 2])) << 8) |
         uint8_t(s[at + 3]);
}

std::string u32(uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }
std::string u16(uint16_t v) { return {char(v >> 8), char(v)}; }

std::vector<Chunk> read_chunks(const std::string& path) {
  const std::string png = meshpro::read_file(path);
  if (png.size() < 8 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) throw InputError(path + ": not a PNG file");
  std::vector<Chunk> chunks;
  for (size_t at = 8; at + 12 <= png.size();) {
    const uint32_t length = read_u32(png, at);
    if (at + 12 + length > png.size()) throw InputError(path + ": truncated chunk at byte " + std::to_string(at));
    chunks.push_back({png.substr(at + 4, 4), png.substr(at + 8, length)});
    at += 12 + length;
  }
  return chunks;
}

void write_chunk(std::string& out, const std::string& type, const std::string& data) {
  out += u32(static_cast<uint32_t>(data.size()));
  const std::string body = type + data;
  out += body;
  out +=
      u32(static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: assemble_apng OUT.png DELAY_MS FRAME.png...\n";
    return 1;
  }
  try {
    const int delay_ms = std::stoi(argv[2]);
    std::string out = "\x89PNG\r\n\x1a\n";
    std::string header;
    uint32_t sequence = 0;
    const int frames = argc - 3;
    for (int k = 0; k < frames; ++k) {
      const std::string path = argv[3 + k];
      const std::vector<Chunk> chunks = read_chunks(path);
      if (chunks.empty() || chunks.front().type != "IHDR") throw InputError(path + ": no IHDR chunk first");
      if (k == 0) {
        header = chunks.front().data;
        write_chunk(out, "IHDR", header);
        write_chunk(out, "acTL", u32(static_cast<uint32_t>(frames)) + u32(0));
      } else if (chunks.front().data != header) {
        throw InputError(path + ": its size or pixel format differs from the first frame's");
      }
      // fcTL: sequence, width, height, x and y offsets, delay as a fraction of a second,
      // dispose (none) and blend (source: each frame replaces the last).
      write_chunk(out, "fcTL",
                  u32(sequence++) + header.substr(0, 8) + u32(0) + u32(0) + u16(static_cast<uint16_t>(delay_ms)) +
                      u16(1000) + std::string(1, '\0') + std::string(1, '\0'));
      for (const Chunk& c : chunks)
        if (c.type == "IDAT") {
          if (k == 0)
            write_chunk(out, "IDAT", c.data);
          else
            write_chunk(out, "fdAT", u32(sequence++) + c.data);
        }
    }
    write_chunk(out, "IEND", "");
    meshpro::write_file_atomically(argv[1], out);
    return 0;
  } catch (const meshpro::Error& e) {
    std::cerr << "assemble_apng: error: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "assemble_apng: error: " << e.what() << "\n";
    return 1;
  }
}
