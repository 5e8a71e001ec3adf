#pragma once
// Writing rendered frames: PNG, JPEG or PPM, chosen by the file's extension, written through a
// temporary and renamed like every meshpro output.
#include <cstdint>
#include <string>
#include <vector>

namespace meshpro::viewer {

enum class ImageFormat { Png, Jpeg, Ppm };

// Throws UsageError for an extension other than .png, .jpg, .jpeg, .ppm (either case).
ImageFormat image_format_for(const std::string& path);

// `rgb`: width x height pixels, 3 bytes each, the top row first. Throws OutputError.
void write_image(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

// "image0.png", "image1.png", ...: the first that does not exist in `folder`.
std::string first_unused_image_name(const std::string& folder = ".");

}  // namespace meshpro::viewer
