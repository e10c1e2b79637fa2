#include "visual/profile_picture.h"

#include <cmath>

#include "core/errors.h"
#include "profile/cartesian_profile.h"
#include "profile/profile_grid.h"
#include "visual/colormap.h"
#include "visual/drawing.h"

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

RgbImage render_profile_with_skeleton(const ImageStack& profile, const Skeleton& skel, const std::vector<int>& branch,
                                      const PictureOptions& o, ProfileVariant images) {
  const bool cartesian = images == ProfileVariant::cartesian;
  SUPPLE_CHECK(profile.channels == 3, "render_profile_with_skeleton: a SUPPLE image has 3 channels");
  RgbImage pic = render_channels(profile, o);
  const int cw = profile.cols * o.scale;
  const int dot = std::max(1, o.scale);
  for (int c = 0; c < 3; ++c) {
    const auto channel = ProfileChannel(c);
    auto at = [&](const Vec3& p) {
      const PixelPosition q = cartesian ? cartesian_pixel(c, p, profile.rows, profile.cols)
                                        : channel_pixel(channel, to_spherical(p), profile.rows, profile.cols);
      return PixelPosition{c * (cw + o.gap) + (q.x + 0.5) * o.scale - 0.5, (q.y + 0.5) * o.scale - 0.5};
    };
    for (const Joint& j : skel.joints) {
      if (j.parent < 0) continue;
      const PixelPosition a = at(skel.joints[j.parent].pos), b = at(j.pos);
      // phi runs along rows in the ray channel and along columns in the longitude channel
      const double phi_step = cartesian ? 0 : c == 0 ? std::abs(a.y - b.y) : c == 1 ? std::abs(a.x - b.x) : 0;
      if (phi_step > 0.5 * cw) continue;
      draw_line(pic, a.x, a.y, b.x, b.y, Rgb{255, 255, 255});
    }
    for (std::size_t k = 0; k < skel.joints.size(); ++k) {
      const PixelPosition p = at(skel.joints[k].pos);
      draw_disc(pic, p.x, p.y, dot + 1, Rgb{255, 255, 255});
      draw_disc(pic, p.x, p.y, dot, branch_color(k < branch.size() ? branch[k] : -1));
    }
  }
  return pic;
}

}  // namespace supple
