#pragma once
// PNG encoding (stb_image_write).
#include <string>

#include "core/rgb_image.h"

namespace supple {

/// PNG file bytes of the picture. Throws InvalidArgument for an empty picture.
std::string encode_png(const RgbImage& image);

}  // namespace supple
