#include "visual/profile_picture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "profile/cartesian_profile.h"
#include "profile/profile_grid.h"
#include "visual/colormap.h"
#include "visual/drawing.h"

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

TEST(ProfilePicture, SkeletonJointsLandOnTheirPixelsInEveryChannel) {
  ImageStack im(3, 16, 16);
  // rho 0.55, theta 0.3 pi, phi 1.4 pi: ray (col theta 4.3, row phi 10.7), longitude (col phi
  // 10.7, row rho 8.3), latitude (col rho 8.3, row theta 4.3)
  const Spherical s{0.55, 0.3 * M_PI, 1.4 * M_PI};
  Skeleton sk;
  sk.joints.push_back({"j", -1, to_cartesian(s), true, 1});
  PictureOptions o;
  o.gap = 3;
  const RgbImage pic = render_profile_with_skeleton(im, sk, {2}, o);
  const Rgb want = branch_color(2);
  const double qx[3] = {4.3, 10.7, 8.3}, qy[3] = {10.7, 8.3, 4.3};
  for (int c = 0; c < 3; ++c) {
    const PixelPosition q = channel_pixel(ProfileChannel(c), to_spherical(to_cartesian(s)), 16, 16);
    EXPECT_NEAR(q.x, qx[c], 1e-9) << c;
    EXPECT_NEAR(q.y, qy[c], 1e-9) << c;
    const int x = int(std::lround(qx[c])), y = int(std::lround(qy[c]));
    const std::uint8_t* p = &pic.rgb[(std::size_t(y) * pic.width + c * (16 + 3) + x) * 3];
    EXPECT_EQ(p[0], want[0]) << c;
    EXPECT_EQ(p[1], want[1]) << c;
    EXPECT_EQ(p[2], want[2]) << c;
  }
}

// On P_xyz depth images: channel k rows axis (k+1) % 3, cols axis (k+2) % 3, over [-1, 1].
TEST(ProfilePicture, SkeletonJointsLandOnTheirPixelsOfTheDepthImages) {
  ImageStack im(3, 16, 16);
  const Vec3 p(0.25, -0.5, 0.75);  // x 10.5, y 3.5, z 13.5 pixels from the first centre
  Skeleton sk;
  sk.joints.push_back({"j", -1, p, true, 1});
  PictureOptions o;
  o.gap = 3;
  const RgbImage pic = render_profile_with_skeleton(im, sk, {2}, o, ProfileVariant::cartesian);
  const Rgb want = branch_color(2);
  const double at[3] = {(p.x() + 1) * 8 - 0.5, (p.y() + 1) * 8 - 0.5, (p.z() + 1) * 8 - 0.5};
  for (int c = 0; c < 3; ++c) {
    const PixelPosition q = cartesian_pixel(c, p, 16, 16);
    EXPECT_NEAR(q.y, at[(c + 1) % 3], 1e-12) << c;
    EXPECT_NEAR(q.x, at[(c + 2) % 3], 1e-12) << c;
    const int x = int(std::lround(q.x)), y = int(std::lround(q.y));
    const std::uint8_t* px = &pic.rgb[(std::size_t(y) * pic.width + c * (16 + 3) + x) * 3];
    EXPECT_EQ(px[0], want[0]) << c;
    EXPECT_EQ(px[1], want[1]) << c;
    EXPECT_EQ(px[2], want[2]) << c;
  }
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
