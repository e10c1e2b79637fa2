#include "skeleton/mirror_pass.h"

#include <gtest/gtest.h>

namespace supple {
namespace {

Skeleton three_joints(const Vec3& left, const Vec3& right) {
  Skeleton s;
  s.joints = {{"pelvis", -1, Vec3(0, 0, 0), true, 0.8}, {"left_hip", 0, left, true, 0.6}, {"right_hip", 0, right, true, 0.4}};
  return s;
}

TEST(MirrorPass, AveragesJointsAndMatchesLeftAndRight) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  // the second pass labels the hips the other way round, and is off by 0.02 in y
  Skeleton second = three_joints(Vec3(-1, 0.02, 0), Vec3(1, 0.02, 0));
  second.joints[0].pos = Vec3(0, 0.02, 0);
  const Skeleton avg = average_with_mirror_pass(first, second);
  EXPECT_LT((avg.joints[0].pos - Vec3(0, 0.01, 0)).norm(), 1e-12);
  EXPECT_LT((avg.joints[1].pos - Vec3(1, 0.01, 0)).norm(), 1e-12);
  EXPECT_LT((avg.joints[2].pos - Vec3(-1, 0.01, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(avg.joints[1].confidence, 0.5);  // (0.6 + the matched right hip's 0.4) / 2
  EXPECT_EQ(avg.joints[2].parent, 0);
}

// Estimates farther apart than kMirrorPassAgreement: the more confident one, not the average.
TEST(MirrorPass, KeepsTheMoreConfidentWhereThePassesDisagree) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  Skeleton second = three_joints(Vec3(1, 0.3, 0), Vec3(-1, 0.3, 0));
  second.joints[1].confidence = 0.9;  // above the first's 0.6
  const Skeleton out = average_with_mirror_pass(first, second);
  EXPECT_EQ(out.joints[1].pos, Vec3(1, 0.3, 0));
  EXPECT_DOUBLE_EQ(out.joints[1].confidence, 0.9);
  EXPECT_EQ(out.joints[2].pos, Vec3(-1, 0, 0));  // the first's 0.4 ties the second's: the first stays
}

TEST(MirrorPass, KeepsTheFirstWhenTheSkeletonsDiffer) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  Skeleton second = three_joints(Vec3(5, 0, 0), Vec3(-5, 0, 0));
  second.joints[2].name = "joint_2";
  EXPECT_EQ(average_with_mirror_pass(first, second).joints[1].pos, first.joints[1].pos);
  second.joints.pop_back();
  EXPECT_EQ(average_with_mirror_pass(first, second).joints.size(), 3u);
}

}  // namespace
}  // namespace supple
