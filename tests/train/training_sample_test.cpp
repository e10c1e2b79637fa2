#include "train/training_sample.h"

#include <gtest/gtest.h>

namespace supple {
namespace {

struct Shares {
  double partial = 0, holes = 0, none = 0;
};

Shares draw_shares(double partial_scan_share, int n) {
  SampleOptions o;
  o.partial_scan_share = partial_scan_share;
  Random rng(7);
  Shares s;
  for (int i = 0; i < n; ++i) {
    const AugmentOptions a = draw_augmentation(o, rng);
    s.partial += a.partial_scan;
    s.holes += a.holes > 0;
    s.none += !a.partial_scan && a.holes == 0 && a.normal_offset == 0 && a.extra_components == 0 &&
              a.delete_vertices == 0 && a.decimate == 0;
  }
  s.partial /= n, s.holes /= n, s.none /= n;
  return s;
}

TEST(TrainingSample, PartialScanShareTakesItsExtraFromTheUnaugmentedShapes) {
  const int n = 20000;  // binomial spread of a share: under 0.004
  const Shares base = draw_shares(0.1, n), more = draw_shares(0.3, n);
  EXPECT_NEAR(base.partial, 0.1, 0.015);
  EXPECT_NEAR(base.none, 0.3, 0.015);
  EXPECT_NEAR(more.partial, 0.3, 0.015);
  EXPECT_NEAR(more.none, 0.1, 0.015);
  EXPECT_DOUBLE_EQ(base.holes, more.holes);  // one draw decides: the other augmentations keep their shapes
  EXPECT_NEAR(base.holes, 0.15, 0.015);
}

}  // namespace
}  // namespace supple
