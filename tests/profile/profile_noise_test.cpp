#include "profile/profile_noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace supple {
namespace {

ImageStack half_full() {
  ImageStack im(3, 64, 64);
  for (std::size_t k = 0; k < im.data.size(); k += 2) im.data[k] = 0.5f;
  return im;
}

TEST(ProfileNoise, GaussianHasTheSetSpreadAndEmptyPixelsStayEmpty) {
  ImageStack im = half_full();
  ProfileNoiseOptions o;
  o.gaussian = 0.05;
  add_profile_noise(im, o, 1);
  double s2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < im.data.size(); ++k) {
    if (k % 2) {
      EXPECT_EQ(im.data[k], 0.f);
      continue;
    }
    s2 += (im.data[k] - 0.5) * (im.data[k] - 0.5);
    ++n;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.05, 0.003);
}

TEST(ProfileNoise, SaltAndPepperTouchesTheSetFraction) {
  ImageStack im = half_full();
  ProfileNoiseOptions o;
  o.salt_pepper = 0.1;
  add_profile_noise(im, o, 2);
  int changed = 0, n = 0;
  for (std::size_t k = 0; k < im.data.size(); k += 2) changed += im.data[k] != 0.5f, ++n;
  EXPECT_NEAR(double(changed) / n, 0.1, 0.01);
}

TEST(ProfileNoise, PoissonKeepsTheMeanAndIsDeterministic) {
  ImageStack a = half_full(), b = half_full();
  ProfileNoiseOptions o;
  o.poisson = 0.1;
  add_profile_noise(a, o, 3);
  add_profile_noise(b, o, 3);
  EXPECT_EQ(a.data, b.data);
  double m = 0;
  int n = 0;
  for (std::size_t k = 0; k < a.data.size(); k += 2) m += a.data[k], ++n;
  EXPECT_NEAR(m / n, 0.5, 0.01);
}

}  // namespace
}  // namespace supple
