#include "visual/profile_picture.h"

#include "core/errors.h"
#include "visual/colormap.h"

namespace supple {

RgbImage render_channels(const ImageStack& im, const PictureOptions& o) {
  SUPPLE_CHECK(im.channels > 0 && im.rows > 0 && im.cols > 0 && o.scale > 0 && o.gap >= 0,
               "render_channels: empty image or bad options");
  const int cw = im.cols * o.scale, ch = im.rows * o.scale;
  RgbImage pic(im.channels * cw + (im.channels - 1) * o.gap, ch);
  std::fill(pic.rgb.begin(), pic.rgb.end(), std::uint8_t(255));
  for (int c = 0; c < im.channels; ++c)
    for (int y = 0; y < ch; ++y)
      for (int x = 0; x < cw; ++x) {
        const float v = im.at(c, y / o.scale, x / o.scale);
        const auto rgb = v == 0 ? std::array<std::uint8_t, 3>{0, 0, 0} : jet_color(v);
        pic.set(c * (cw + o.gap) + x, y, rgb[0], rgb[1], rgb[2]);
      }
  return pic;
}

}  // namespace supple
