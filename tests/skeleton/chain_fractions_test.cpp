#include "skeleton/chain_fractions.h"

#include <gtest/gtest.h>

#include "category/category_layout.h"

namespace supple {
namespace {

/// A chain root (origin) -> a (0, 0, 1) -> b (0, 0, 4) -> c (0, 0, 6).
Skeleton chain() {
  Skeleton s;
  s.joints.push_back({"root", -1, Vec3::Zero(), true, 1});
  s.joints.push_back({"a", 0, Vec3(0, 0, 1), true, 1});
  s.joints.push_back({"b", 1, Vec3(0, 0, 4), true, 1});
  s.joints.push_back({"c", 2, Vec3(0, 0, 6), true, 1});
  return s;
}

TEST(ChainFractions, AJointMovesOntoItsFractionAtFullWeight) {
  Skeleton s = chain();
  ChainFractionOptions full;
  full.weight = 1;
  EXPECT_EQ(place_at_chain_fractions(s, {{"a", 0.5}}, full), 1);  // a at 1/4 of root -> b
  EXPECT_TRUE(s.joints[1].pos.isApprox(Vec3(0, 0, 2)));
  EXPECT_EQ(s.joints[0].pos, Vec3::Zero());  // its neighbours stay
  EXPECT_EQ(s.joints[2].pos, Vec3(0, 0, 4));
}

TEST(ChainFractions, AJointMovesByItsWeightOfTheWayAndKeepsItsOffsetAcross) {
  Skeleton s = chain();
  s.joints[1].pos = Vec3(1, 0, 1);  // off the line root -> b by 1 in x, at 1/4 along it
  ChainFractionOptions half;
  half.weight = 0.5;
  place_at_chain_fractions(s, {{"a", 0.5}}, half);  // halfway from 1/4 to 1/2: 3/8 of 4
  EXPECT_TRUE(s.joints[1].pos.isApprox(Vec3(1, 0, 1.5)));
}

TEST(ChainFractions, EachJointMovesFromThePlacesBeforeAnyMoved) {
  Skeleton s = chain();
  ChainFractionOptions full;
  full.weight = 1;
  EXPECT_EQ(place_at_chain_fractions(s, {{"a", 0.5}, {"b", 0.5}}, full), 2);
  EXPECT_TRUE(s.joints[1].pos.isApprox(Vec3(0, 0, 2)));
  // b halfway between a's place before the move (z 1) and c (z 6)
  EXPECT_TRUE(s.joints[2].pos.isApprox(Vec3(0, 0, 3.5)));
}

TEST(ChainFractions, LeavesRootsEndsBranchesUnknownJointsAndZeroLinesAlone) {
  Skeleton s = chain();
  s.joints.push_back({"d", 1, Vec3(1, 0, 2), true, 1});  // a second child of a
  Skeleton zero = chain();
  zero.joints[2].pos = zero.joints[0].pos;  // b back at the root: a's line root -> b has no length
  for (Skeleton* t : {&s, &zero}) {
    const Skeleton before = *t;
    EXPECT_EQ(place_at_chain_fractions(*t, {{"root", 0.5}, {"c", 0.5}, {"nowhere", 0.5}, {"a", 0.5}}), 0);
    for (std::size_t j = 0; j < t->joints.size(); ++j) EXPECT_EQ(t->joints[j].pos, before.joints[j].pos);
  }
}

TEST(ChainFractions, TheMeasuredFractionsNameLayoutJointsWithAParentAndOneChild) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    for (const ChainFraction& f : measured_chain_fractions(category_name(c))) {
      const int j = layout.find_joint(f.joint);
      ASSERT_GE(j, 0) << f.joint;
      EXPECT_GE(layout.parents[j], 0) << f.joint;
      int children = 0;
      for (int k = 0; k < layout.num_joints(); ++k) children += layout.parents[k] == j;
      EXPECT_EQ(children, 1) << f.joint;
      EXPECT_GT(f.fraction, 0) << f.joint;
      EXPECT_LT(f.fraction, 1) << f.joint;
    }
  }
  EXPECT_FALSE(measured_chain_fractions("body").empty());
  EXPECT_TRUE(measured_chain_fractions("").empty());
  EXPECT_TRUE(measured_chain_fractions("robot").empty());
}

TEST(ChainFractions, ABodysWristComesNearerItsPlaceOnTheForearm) {
  const CategoryLayout layout = category_layout(Category::body);
  Skeleton s;
  s.category = "body";
  for (int j = 0; j < layout.num_joints(); ++j) s.joints.push_back({layout.joint_names[j], layout.parents[j], Vec3(0, 0.1 * j, 0), true, 1});
  const int wrist = s.find_joint("left_wrist"), elbow = s.joints[wrist].parent, hand = s.find_joint("left_hand");
  ASSERT_EQ(s.joints[hand].parent, wrist);
  s.joints[elbow].pos = Vec3(0, 0, 0);
  s.joints[hand].pos = Vec3(0, 0, 1);
  s.joints[wrist].pos = Vec3(0, 0, 0.9);  // far out toward the hand
  place_at_chain_fractions(s, measured_chain_fractions(s.category));
  EXPECT_GT(s.joints[wrist].pos.z(), 0.6);
  EXPECT_LT(s.joints[wrist].pos.z(), 0.8);
  EXPECT_DOUBLE_EQ(s.joints[wrist].pos.x(), 0);
}

}  // namespace
}  // namespace supple
