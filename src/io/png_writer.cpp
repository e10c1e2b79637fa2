#include "io/png_writer.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>

#include "core/errors.h"

namespace supple {

std::string encode_png(const RgbImage& im) {
  SUPPLE_CHECK(im.width > 0 && im.height > 0 && im.rgb.size() == std::size_t(im.width) * im.height * 3,
               "encode_png: empty or inconsistent picture");
  std::string out;
  auto sink = [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); };
  if (!stbi_write_png_to_func(sink, &out, im.width, im.height, 3, im.rgb.data(), im.width * 3))
    throw InvalidArgument("encode_png: encoder failed");
  return out;
}

}  // namespace supple
