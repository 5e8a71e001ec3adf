#include "viewer/image_file.h"

#include <stb_image_write.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>

#include "approx/common/errors.h"
#include "approx/io/file_access.h"

namespace meshpro::viewer {

namespace {
void append_to_string(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}
}  // namespace

ImageFormat image_format_for(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "png") return ImageFormat::Png;
  if (ext == "jpg" || ext == "jpeg") return ImageFormat::Jpeg;
  if (ext == "ppm") return ImageFormat::Ppm;
  throw UsageError(path + ": unknown image format (use .png, .jpg, .jpeg or .ppm)");
}

void write_image(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3)
    throw OutputError(path + ": no image to write (" + std::to_string(width) + " x " + std::to_string(height) + ")");
  std::string encoded;
  bool ok = true;
  switch (image_format_for(path)) {
    case ImageFormat::Png:
      ok = stbi_write_png_to_func(append_to_string, &encoded, width, height, 3, rgb.data(), width * 3) != 0;
      break;
    case ImageFormat::Jpeg:
      ok = stbi_write_jpg_to_func(append_to_string, &encoded, width, height, 3, rgb.data(), 95) != 0;
      break;
    case ImageFormat::Ppm:
      encoded = "P6\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
      encoded.append(reinterpret_cast<const char*>(rgb.data()), rgb.size());
      break;
  }
  if (!ok) throw OutputError(path + ": the image could not be encoded");
  write_file_atomically(path, encoded);
}

std::string first_unused_image_name(const std::string& folder) {
  for (int n = 0;; ++n) {
    const std::string name = (folder == "." ? "" : folder + "/") + "image" + std::to_string(n) + ".png";
    struct stat st;
    if (::stat(name.c_str(), &st) != 0) return name;
  }
}

}  // namespace meshpro::viewer
