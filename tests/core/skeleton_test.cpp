#include "core/skeleton.h"

#include <gtest/gtest.h>

namespace supple {
namespace {

TEST(Skeleton, FindJointIsTheFirstJointOfThatNameOrMinusOne) {
  Skeleton s;
  s.joints = {{"pelvis", -1}, {"left_hip", 0}, {"right_hip", 0}, {"left_hip", 0}};
  EXPECT_EQ(s.find_joint("pelvis"), 0);
  EXPECT_EQ(s.find_joint("right_hip"), 2);
  EXPECT_EQ(s.find_joint("left_hip"), 1);
  EXPECT_EQ(s.find_joint("left_knee"), -1);
  EXPECT_EQ(s.find_joint(""), -1);
  EXPECT_EQ(Skeleton{}.find_joint("pelvis"), -1);
}

}  // namespace
}  // namespace supple
