#include "visual/profile_picture.h"

#include <gtest/gtest.h>

#include "visual/colormap.h"

namespace supple {
namespace {

TEST(ProfilePicture, ChannelsSideBySideWithBlackEmptyPixels) {
  ImageStack im(3, 4, 5);
  im.at(1, 2, 3) = 1.0f;
  PictureOptions o;
  o.gap = 2;
  const RgbImage pic = render_channels(im, o);
  EXPECT_EQ(pic.width, 3 * 5 + 2 * 2);
  EXPECT_EQ(pic.height, 4);
  auto px = [&](int x, int y) { return &pic.rgb[(std::size_t(y) * pic.width + x) * 3]; };
  EXPECT_EQ(px(0, 0)[0], 0);      // empty: black
  EXPECT_EQ(px(5, 0)[0], 255);    // gap: white
  const auto hot = jet_color(1.0);
  EXPECT_EQ(px(5 + 2 + 3, 2)[0], hot[0]);
}

TEST(Colormap, JetEndpoints) {
  const auto lo = jet_color(0), mid = jet_color(0.5), hi = jet_color(1);
  EXPECT_EQ(lo[0], 0);
  EXPECT_EQ(lo[2], 128);  // dark blue
  EXPECT_EQ(mid[1], 255);  // green at the middle
  EXPECT_EQ(hi[0], 128);  // dark red
  EXPECT_EQ(hi[2], 0);
}

}  // namespace
}  // namespace supple
