#include "category/bone_lengths.h"

#include <gtest/gtest.h>

namespace supple {
namespace {

TEST(BoneLengths, OnePerJointPositiveAndEqualForMirrorImages) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    const std::vector<BoneLength> b = bone_lengths(c);
    ASSERT_EQ(int(b.size()), layout.num_joints()) << category_name(c);
    EXPECT_EQ(b[layout.root].median, 0.0);
    const std::vector<int> mirror = mirror_joints(layout);
    for (int j = 0; j < layout.num_joints(); ++j) {
      if (j == layout.root) continue;
      EXPECT_GT(b[j].median, 0.0) << layout.joint_names[j];
      EXPECT_GT(b[j].spread, 0.0) << layout.joint_names[j];
      EXPECT_LT(b[j].median, 1.0) << layout.joint_names[j];  // inside the unit ball
      EXPECT_EQ(b[j].median, b[mirror[j]].median) << layout.joint_names[j];
      EXPECT_EQ(b[j].spread, b[mirror[j]].spread) << layout.joint_names[j];
    }
  }
}

TEST(BoneLengths, ABodysLimbsAreLongerThanItsTrunkSegments) {
  const CategoryLayout l = category_layout(Category::body);
  const std::vector<BoneLength> b = bone_lengths(Category::body);
  // thigh and shin against a spine segment, upper arm against the hand
  EXPECT_GT(b[l.joint("left_knee")].median, 2 * b[l.joint("spine2")].median);
  EXPECT_GT(b[l.joint("left_ankle")].median, 2 * b[l.joint("spine2")].median);
  EXPECT_GT(b[l.joint("left_elbow")].median, b[l.joint("left_hand")].median);
}

TEST(BoneLengths, ZScoreCountsSpreadsFromTheMedianWithTheSpreadFloored) {
  EXPECT_DOUBLE_EQ(bone_z({0.2, 0.05}, 0.3), 2.0);
  EXPECT_DOUBLE_EQ(bone_z({0.2, 0.05}, 0.1), -2.0);
  EXPECT_DOUBLE_EQ(bone_z({0.2, 0.0}, 0.201), (0.201 - 0.2) / kBoneSpreadFloor);
}

}  // namespace
}  // namespace supple
