#include "profile/image_pooling.h"

#include "core/errors.h"

namespace supple {

ImageStack average_pool(const ImageStack& im, int k) {
  SUPPLE_CHECK(k >= 1 && im.rows % k == 0 && im.cols % k == 0, "average_pool: size must divide by the factor");
  if (k == 1) return im;
  ImageStack out(im.channels, im.rows / k, im.cols / k);
  for (int c = 0; c < im.channels; ++c)
    for (int i = 0; i < im.rows; ++i)
      for (int j = 0; j < im.cols; ++j) out.at(c, i / k, j / k) += im.at(c, i, j) / float(k * k);
  return out;
}

}  // namespace supple
