#pragma once
// A stack of same-sized float32 images stored channel-major, row-major: data[(c * rows + r) * cols + col].
#include <cstddef>
#include <vector>

namespace supple {

struct ImageStack {
  int channels = 0, rows = 0, cols = 0;
  std::vector<float> data;  ///< [channels, rows, cols]

  ImageStack() = default;
  ImageStack(int c, int r, int w) : channels(c), rows(r), cols(w), data(std::size_t(c) * r * w, 0.f) {}

  float& at(int c, int r, int col) { return data[(std::size_t(c) * rows + r) * cols + col]; }
  float at(int c, int r, int col) const { return data[(std::size_t(c) * rows + r) * cols + col]; }
  float* channel(int c) { return data.data() + std::size_t(c) * rows * cols; }
  const float* channel(int c) const { return data.data() + std::size_t(c) * rows * cols; }
};

}  // namespace supple
