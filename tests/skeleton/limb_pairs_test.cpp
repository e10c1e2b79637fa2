#include "skeleton/limb_pairs.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "category/category_layout.h"

namespace supple {
namespace {

Skeleton layout_skeleton(Category category) {
  const CategoryLayout layout = category_layout(category);
  Skeleton s;
  for (int j = 0; j < layout.num_joints(); ++j) s.joints.push_back({layout.joint_names[j], layout.parents[j]});
  return s;
}

std::string name(const Skeleton& s, int j) { return s.joints[j].name; }

TEST(LimbPairs, BodyLimbsStartAtTheHipsAndTheCollars) {
  const Skeleton s = layout_skeleton(Category::body);
  const LimbPairs limbs = find_limb_pairs(s);
  std::vector<std::pair<std::string, std::string>> roots;
  for (const auto& [a, b] : limbs.roots) roots.push_back({name(s, a), name(s, b)});
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"left_hip", "right_hip"}, {"left_collar", "right_collar"}};
  EXPECT_EQ(roots, expected);
  for (int j = 0; j < int(s.joints.size()); ++j) {
    const bool sided = name(s, j).find("left") != std::string::npos || name(s, j).find("right") != std::string::npos;
    EXPECT_EQ(bool(limbs.midline[j]), !sided) << name(s, j);
    if (sided) {
      ASSERT_GE(limbs.partner[j], 0) << name(s, j);
      EXPECT_EQ(name(s, limbs.partner[j]), mirrored_name(name(s, j)));
      EXPECT_EQ(limbs.partner[limbs.partner[j]], j);
    } else {
      EXPECT_EQ(limbs.partner[j], -1) << name(s, j);
    }
  }
}

TEST(LimbPairs, ASidedJointWithoutItsPartnerHasNone) {
  Skeleton s = layout_skeleton(Category::body);
  const int right_knee = s.find_joint("right_knee");
  s.joints[right_knee].name = "knee_stump";  // now midline by name
  const LimbPairs limbs = find_limb_pairs(s);
  EXPECT_EQ(limbs.partner[s.find_joint("left_knee")], -1);
  EXPECT_TRUE(limbs.midline[right_knee]);
  EXPECT_EQ(limbs.roots.size(), 2u);  // the hips still pair: their children do not matter
}

TEST(LimbPairs, AChildOfASidedJointStartsNoLimb) {
  // fingers below a hand: their parent is sided, so they are not a limb pair's first joints
  Skeleton s;
  s.joints = {{"pelvis", -1}, {"left_hand", 0}, {"right_hand", 0}, {"left_thumb", 1}, {"right_thumb", 1}};
  const LimbPairs limbs = find_limb_pairs(s);
  ASSERT_EQ(limbs.roots.size(), 1u);
  EXPECT_EQ(limbs.roots[0], std::make_pair(1, 2));
  EXPECT_EQ(limbs.partner[3], 4);
}

TEST(LimbPairs, HandHasNoSides) {
  const Skeleton s = layout_skeleton(Category::hand);
  const LimbPairs limbs = find_limb_pairs(s);
  EXPECT_TRUE(limbs.roots.empty());
  for (int p : limbs.partner) EXPECT_EQ(p, -1);
}

}  // namespace
}  // namespace supple
