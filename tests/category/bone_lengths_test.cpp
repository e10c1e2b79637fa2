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

// One bend limit per joint, a cosine; -1 exactly where the parent is the root (no parent bone);
// equal for mirror images; the hind leg's hock folds (an animal's ankle bends back on its lower
// leg) while the tail and the spine stay near straight.
TEST(BoneLengths, BendLimitsPerJointWithTheRootsChildrenFree) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    const std::vector<double> bends = bend_limits(c);
    ASSERT_EQ(int(bends.size()), layout.num_joints()) << category_name(c);
    const std::vector<int> mirror = mirror_joints(layout);
    for (int j = 0; j < layout.num_joints(); ++j) {
      EXPECT_GE(bends[j], -1.0) << layout.joint_names[j];
      EXPECT_LE(bends[j], 1.0) << layout.joint_names[j];
      EXPECT_EQ(bends[j], bends[mirror[j]]) << layout.joint_names[j];
      if (j == layout.root || layout.parents[j] == layout.root) {
        EXPECT_EQ(bends[j], -1.0) << layout.joint_names[j];
      }
    }
  }
  const CategoryLayout q = category_layout(Category::quadruped);
  const std::vector<double> bends = bend_limits(Category::quadruped);
  EXPECT_LT(bends[q.joint("hind_left_ankle")], -0.5);
  EXPECT_GT(bends[q.joint("tail4")], 0.5);
  EXPECT_GT(bends[q.joint("spine3")], 0.9);
}

// A separation exactly where a joint and its mirror image share their parent, the same for both,
// and shorter than the pair's bones reach apart; the body's collars nearer than its hips.
TEST(BoneLengths, PairSeparationsForTheMirrorPairsThatShareTheirParent) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    const std::vector<BoneLength> s = pair_separations(c), b = bone_lengths(c);
    ASSERT_EQ(int(s.size()), layout.num_joints()) << category_name(c);
    const std::vector<int> mirror = mirror_joints(layout);
    int pairs = 0;
    for (int j = 0; j < layout.num_joints(); ++j) {
      const bool shared = mirror[j] != j && layout.parents[j] >= 0 && layout.parents[j] == layout.parents[mirror[j]];
      EXPECT_EQ(s[j].median > 0, shared) << layout.joint_names[j];
      if (!shared) continue;
      ++pairs;
      EXPECT_EQ(s[j].median, s[mirror[j]].median) << layout.joint_names[j];
      EXPECT_GT(s[j].spread, 0.0) << layout.joint_names[j];
      EXPECT_LT(s[j].median, 2 * b[j].median + 1e-9) << layout.joint_names[j];
    }
    EXPECT_EQ(pairs, c == Category::hand ? 0 : c == Category::body ? 4 : 6) << category_name(c);
  }
  const CategoryLayout l = category_layout(Category::body);
  const std::vector<BoneLength> s = pair_separations(Category::body);
  EXPECT_LT(s[l.joint("left_collar")].median, 0.5 * s[l.joint("left_hip")].median);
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
