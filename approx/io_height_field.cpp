// An image read as a height field, as the original meshpro did: one vertex per pixel, a quad
// between each 2x2 block of neighbouring pixels. The grid spans x in [0, 1] along the longer image
// side (y likewise scaled, image row 0 at the top), and the height is z = 0.1 x luminance, with
// luminance in [0, 1] from Rec. 709 weights.
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "approx/errors.h"
#include "approx/io.h"

namespace meshpro {

PolygonSoup parse_height_field(std::string_view data, const std::string& name) {
  int width = 0, height = 0, channels = 0;
  if (data.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw InputError(name + ": image file too large");
  // Check the declared size before decoding: a binary PNM must hold every pixel (stb would pad a
  // short file with zeros), and no image may make more than kMaxPixels vertices.
  constexpr uint64_t kMaxPixels = uint64_t{1} << 26;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  if (!stbi_info_from_memory(bytes, static_cast<int>(data.size()), &width, &height, &channels))
    throw InputError(name + ": cannot decode image: " + stbi_failure_reason());
  const uint64_t pixel_count = uint64_t(width) * uint64_t(height);
  if (pixel_count > kMaxPixels)
    throw InputError(name + ": image of " + std::to_string(width) + " x " + std::to_string(height) + " pixels is too large for a height field");
  if (data.size() >= 2 && data[0] == 'P' && (data[1] == '5' || data[1] == '6') && data.size() < pixel_count * (data[1] == '6' ? 3 : 1))
    throw InputError(name + ": the header declares " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixels but the file is only " + std::to_string(data.size()) + " bytes");
  std::unique_ptr<unsigned char, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes, static_cast<int>(data.size()), &width, &height, &channels, 3),
      stbi_image_free);
  if (!pixels) throw InputError(name + ": cannot decode image: " + stbi_failure_reason());
  if (width < 2 || height < 2) throw InputError(name + ": a height field needs an image of at least 2 x 2 pixels");
  const double scale = 1.0 / (std::max(width, height) - 1);
  PolygonSoup soup;
  soup.points.reserve(size_t(width) * height);
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      const unsigned char* p = pixels.get() + 3 * (size_t(row) * width + col);
      const double luminance = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
      soup.points.push_back({col * scale, (height - 1 - row) * scale, 0.1 * luminance});
    }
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
