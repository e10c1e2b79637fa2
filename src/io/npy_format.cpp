#include "io/npy_format.h"

#include <cstring>
#include <regex>

#include "core/errors.h"

namespace supple {

std::string encode_npy(const ImageStack& im) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(im.channels) + ", " +
                       std::to_string(im.rows) + ", " + std::to_string(im.cols) + "), }";
  const std::size_t base = 10;  // magic (6) + version (2) + header length (2)
  while ((base + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += char(1);
  out += char(0);
  out += char(header.size() & 0xff);
  out += char((header.size() >> 8) & 0xff);
  out += header;
  const std::size_t n = im.data.size() * sizeof(float);
  const std::size_t start = out.size();
  out.resize(start + n);
  std::memcpy(&out[start], im.data.data(), n);  // x86-64 and aarch64 are little-endian
  return out;
}

ImageStack decode_npy(const std::string& b, const std::string& name) {
  if (b.size() < 10 || b.compare(0, 6, "\x93NUMPY") != 0) throw InputError(name, "not a .npy file");
  const std::size_t hlen = std::size_t(std::uint8_t(b[8])) | (std::size_t(std::uint8_t(b[9])) << 8);
  if (b[6] != 1 || 10 + hlen > b.size()) throw InputError(name, "unsupported or truncated .npy header");
  const std::string header = b.substr(10, hlen);
  std::smatch m;
  if (header.find("'<f4'") == std::string::npos || header.find("'fortran_order': False") == std::string::npos ||
      !std::regex_search(header, m, std::regex(R"(\((\d+), (\d+), (\d+)\))")))
    throw InputError(name, "expected a float32 C-order array of 3 dimensions");
  const long c = std::stol(m[1]), r = std::stol(m[2]), w = std::stol(m[3]);
  if (c <= 0 || r <= 0 || w <= 0 || c > 1024 || r > 65536 || w > 65536)
    throw InputError(name, "array shape out of range");
  ImageStack im{int(c), int(r), int(w)};
  const std::size_t n = im.data.size() * sizeof(float);
  if (b.size() != 10 + hlen + n) throw InputError(name, "data size does not match the shape (truncated?)");
  std::memcpy(im.data.data(), b.data() + 10 + hlen, n);
  return im;
}

}  // namespace supple
