#pragma once
// 8-bit RGB picture, row-major, top row first: rgb[(y * width + x) * 3 + channel].
#include <cstdint>
#include <vector>

namespace supple {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), rgb(std::size_t(w) * h * 3, 0) {}
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = &rgb[(std::size_t(y) * width + x) * 3];
    p[0] = r, p[1] = g, p[2] = b;
  }
};

}  // namespace supple
