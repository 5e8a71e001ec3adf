// An image read as a height field, as the original meshpro did: one vertex per pixel, a quad
// between each 2x2 block of neighbouring pixels. The grid spans x in [0, 1] along the longer image
// side (y likewise scaled, image row 0 at the top), and the height is z = 0.1 x luminance, with
// luminance in [0, 1] from Rec. 709 weights.
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"

namespace meshpro {

namespace {
// No image may make more than this many vertices.
constexpr uint64_t kMaxPixels = uint64_t{1} << 26;

struct Luminance {
  int width = 0, height = 0;
  std::vector<double> values;  // row-major, in [0, 1]
};

bool is_binary_pnm(std::string_view data) {
  return data.size() >= 2 && data[0] == 'P' && (data[1] == '5' || data[1] == '6');
}

// Binary PGM and PPM (P5, P6) are decoded here, not by stb: stb 2.27 ignores the maximum value (a
// PGM of maximum 15 comes out nearly black), reads 16-bit samples in the wrong byte order, and
// converting the channels of a 16-bit one reads past its buffer (found by fuzz_image).
Luminance decode_binary_pnm(std::string_view data, const std::string& name) {
  size_t pos = 2;
  auto number = [&](const char* what) {
    for (;;) {
      while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
      if (pos >= data.size() || data[pos] != '#') break;
      while (pos < data.size() && data[pos] != '\n' && data[pos] != '\r') ++pos;
    }
    if (pos >= data.size() || !std::isdigit(static_cast<unsigned char>(data[pos])))
      throw InputError(name + ": PNM header: expected the " + what + " at byte " + std::to_string(pos));
    uint64_t value = 0;
    while (pos < data.size() && std::isdigit(static_cast<unsigned char>(data[pos]))) {
      value = value * 10 + (data[pos++] - '0');
      if (value > (uint64_t{1} << 31)) throw InputError(name + ": PNM header: the " + what + " is too large");
    }
    return value;
  };
  const uint64_t width = number("width"), height = number("height"), maximum = number("maximum value");
  if (maximum == 0 || maximum > 65535)
    throw InputError(name + ": PNM header: maximum value " + std::to_string(maximum) + " is outside 1-65535");
  if (pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[pos])))
    throw InputError(name + ": PNM header: no whitespace after the maximum value");
  ++pos;  // exactly one whitespace byte, then the samples
  if (width * height > kMaxPixels)
    throw InputError(name + ": image of " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixels is too large for a height field");
  const int channels = data[1] == '6' ? 3 : 1;
  const int sample_bytes = maximum > 255 ? 2 : 1;
  if (data.size() - pos < width * height * channels * sample_bytes)
    throw InputError(name + ": the header declares " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixels but the file is only " + std::to_string(data.size()) + " bytes");
  Luminance image{static_cast<int>(width), static_cast<int>(height), {}};
  image.values.reserve(width * height);
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data()) + pos;
  auto sample = [&]() {
    // 16-bit samples are big-endian.
    const unsigned value = sample_bytes == 2 ? (unsigned(bytes[0]) << 8) | bytes[1] : bytes[0];
    bytes += sample_bytes;
    return std::min(1.0, double(value) / double(maximum));
  };
  for (uint64_t i = 0; i < width * height; ++i) {
    if (channels == 1) {
      image.values.push_back(sample());
    } else {
      const double r = sample(), g = sample(), b = sample();
      image.values.push_back(0.2126 * r + 0.7152 * g + 0.0722 * b);
    }
  }
  return image;
}

// PNG and JPEG through stb, in their own channel count (asking stb to convert channels is what
// broke on 16-bit PNM). Only those two: stb also decodes TGA, PSD, GIF and others, whatever the
// file's extension, and pads a short TGA with zeros (a 50-byte file became 64M pixels; found by
// fuzz_image).
Luminance decode_with_stb(std::string_view data, const std::string& name) {
  if (data.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw InputError(name + ": image file too large");
  const bool png = data.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8);
  const bool jpeg = data.substr(0, 3) == "\xff\xd8\xff";
  if (!png && !jpeg) throw InputError(name + ": cannot decode image: not a PNG, JPEG or binary PGM/PPM file");
  int width = 0, height = 0, channels = 0;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  if (!stbi_info_from_memory(bytes, static_cast<int>(data.size()), &width, &height, &channels))
    throw InputError(name + ": cannot decode image: " + stbi_failure_reason());
  const uint64_t pixel_count = uint64_t(width) * uint64_t(height);
  if (pixel_count > kMaxPixels)
    throw InputError(name + ": image of " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixels is too large for a height field");
  // Deflate expands at most 1032 times, and a JPEG spends at least a few bits on each 8 x 8 block:
  // a header declaring more pixels than that is a truncated or forged file, which stb's JPEG
  // decoder would fill rather than refuse.
  if (pixel_count > 1100 * uint64_t(data.size()))
    throw InputError(name + ": the header declares " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixels, more than a file of " + std::to_string(data.size()) + " bytes can hold");
  std::unique_ptr<unsigned char, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes, static_cast<int>(data.size()), &width, &height, &channels, 0), stbi_image_free);
  if (!pixels) throw InputError(name + ": cannot decode image: " + stbi_failure_reason());
  Luminance image{width, height, {}};
  image.values.reserve(size_t(width) * height);
  for (size_t i = 0; i < size_t(width) * height; ++i) {
    const unsigned char* p = pixels.get() + size_t(channels) * i;
    // Grey (with or without alpha) or colour (with or without alpha); alpha is ignored.
    image.values.push_back(channels < 3 ? p[0] / 255.0 : (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0);
  }
  return image;
}
}  // namespace

PolygonSoup parse_height_field(std::string_view data, const std::string& name) {
  const Luminance image = is_binary_pnm(data) ? decode_binary_pnm(data, name) : decode_with_stb(data, name);
  const int width = image.width, height = image.height;
  if (width < 2 || height < 2) throw InputError(name + ": a height field needs an image of at least 2 x 2 pixels");
  const double scale = 1.0 / (std::max(width, height) - 1);
  PolygonSoup soup;
  soup.points.reserve(size_t(width) * height);
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col)
      soup.points.push_back({col * scale, (height - 1 - row) * scale, 0.1 * image.values[size_t(row) * width + col]});
  for (int row = 0; row + 1 < height; ++row)
    for (int col = 0; col + 1 < width; ++col) {
      const uint32_t a = static_cast<uint32_t>(row * width + col);
      // Counter-clockwise seen from +z (rows grow downward in y).
      for (uint32_t v : {a + width, a + width + 1, a + 1, a}) soup.face_vertices.push_back(v);
      soup.close_face();
    }
  return soup;
}

}  // namespace meshpro
