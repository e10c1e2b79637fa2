#include "skeleton/bone_offsets.h"

#include <gtest/gtest.h>

#include "category/category_layout.h"

namespace supple {
namespace {

/// A chain root (origin) -> a (0, 0, 2) -> b (0, 0, 3).
Skeleton chain() {
  Skeleton s;
  s.joints.push_back({"root", -1, Vec3::Zero(), true, 1});
  s.joints.push_back({"a", 0, Vec3(0, 0, 2), true, 1});
  s.joints.push_back({"b", 1, Vec3(0, 0, 3), true, 1});
  return s;
}

/// A category's layout with its joints up the y axis, 0.1 apart in layout order.
Skeleton layout_skeleton(Category category) {
  const CategoryLayout layout = category_layout(category);
  Skeleton s;
  s.category = category_name(category);
  for (int j = 0; j < layout.num_joints(); ++j) s.joints.push_back({layout.joint_names[j], layout.parents[j], Vec3(0, 0.1 * j, 0), true, 1});
  return s;
}

TEST(BoneOffsets, MovesAJointByItsFractionOfItsBone) {
  Skeleton s = chain();
  EXPECT_EQ(apply_bone_offsets(s, {{"a", -0.25}}), 1);
  EXPECT_TRUE(s.joints[1].pos.isApprox(Vec3(0, 0, 1.5)));
  EXPECT_EQ(s.joints[2].pos, Vec3(0, 0, 3));  // its child stays
  EXPECT_EQ(s.joints[0].pos, Vec3::Zero());
}

TEST(BoneOffsets, EachJointMovesAlongTheBoneItWasExtractedWith) {
  Skeleton s = chain();
  s.joints[2].pos = Vec3(1, 0, 2);  // b off to the side of a
  EXPECT_EQ(apply_bone_offsets(s, {{"a", 0.5}, {"b", -0.5}}), 2);
  EXPECT_TRUE(s.joints[1].pos.isApprox(Vec3(0, 0, 3)));
  // b's bone from a's place before the move: (1, 0, 0)
  EXPECT_TRUE(s.joints[2].pos.isApprox(Vec3(0.5, 0, 2)));
}

/// Two mirror chains: root (origin) -> left_p (1, 0, 0) -> left_x (1, 0, 2), and the right side
/// mirrored in x.
Skeleton mirror_chains() {
  Skeleton s;
  s.joints.push_back({"root", -1, Vec3::Zero(), true, 1});
  s.joints.push_back({"left_p", 0, Vec3(1, 0, 0), true, 1});
  s.joints.push_back({"left_x", 1, Vec3(1, 0, 2), true, 1});
  s.joints.push_back({"right_p", 0, Vec3(-1, 0, 0), true, 1});
  s.joints.push_back({"right_x", 3, Vec3(-1, 0, 2), true, 1});
  return s;
}

TEST(BoneOffsets, MirrorPartnersMoveApartAcrossTheirBones) {
  Skeleton s = mirror_chains();
  // each 0.25 of its bone (length 2) away from the other, both from their places before
  EXPECT_EQ(apply_bone_offsets(s, {{"left_x", 0, 0.25}, {"right_x", 0.5, 0.25}}), 2);
  EXPECT_TRUE(s.joints[2].pos.isApprox(Vec3(1.5, 0, 2)));
  EXPECT_TRUE(s.joints[4].pos.isApprox(Vec3(-1.5, 0, 3)));  // and along its bone by 0.5 of it
  EXPECT_EQ(s.joints[1].pos, Vec3(1, 0, 0));
}

TEST(BoneOffsets, AJointInLineWithItsPartnerOrWithoutOneOnlyMovesAlong) {
  Skeleton s = mirror_chains();
  s.joints[4].pos = Vec3(1, 0, 1);  // right_x on left_x's bone
  apply_bone_offsets(s, {{"left_x", 0.5, 0.25}});
  EXPECT_TRUE(s.joints[2].pos.isApprox(Vec3(1, 0, 3)));
  Skeleton c = chain();
  apply_bone_offsets(c, {{"a", 0, 0.25}});
  EXPECT_EQ(c.joints[1].pos, Vec3(0, 0, 2));
}

TEST(BoneOffsets, LeavesRootsUnknownJointsAndZeroBonesAlone) {
  Skeleton s = chain();
  s.joints[2].pos = s.joints[1].pos;
  const Skeleton before = s;
  EXPECT_EQ(apply_bone_offsets(s, {{"root", 0.5}, {"nowhere", 0.5}, {"b", 0.5}}), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_EQ(s.joints[j].pos, before.joints[j].pos);
}

TEST(BoneOffsets, TheMeasuredOffsetsNameJointsWithParentsOfTheirLayout) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    for (const BoneOffset& o : measured_bone_offsets(category_name(c))) {
      const int j = layout.find_joint(o.joint);
      ASSERT_GE(j, 0) << o.joint;
      EXPECT_GE(layout.parents[j], 0) << o.joint;
      EXPECT_LT(std::abs(o.along), 0.5) << o.joint;
      EXPECT_LT(std::abs(o.apart), 0.5) << o.joint;
    }
  }
  EXPECT_FALSE(measured_bone_offsets("quadruped").empty());
  EXPECT_TRUE(measured_bone_offsets("").empty());
  EXPECT_TRUE(measured_bone_offsets("robot").empty());
}

TEST(BoneOffsets, AQuadrupedsEarBasesMoveTowardTheHead) {
  Skeleton s = layout_skeleton(Category::quadruped);
  const int head = s.find_joint("head"), ear = s.find_joint("left_ear1");
  ASSERT_EQ(s.joints[ear].parent, head);
  const double before = (s.joints[ear].pos - s.joints[head].pos).norm();
  apply_bone_offsets(s, measured_bone_offsets(s.category));
  EXPECT_LT((s.joints[ear].pos - s.joints[head].pos).norm(), before);
}

TEST(BoneOffsets, ABodysFeetMoveApart) {
  Skeleton s = layout_skeleton(Category::body);
  const int left = s.find_joint("left_foot"), right = s.find_joint("right_foot");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  s.joints[s.joints[left].parent].pos = Vec3(0.1, 0, 0);  // ankles 0.2 apart, feet ahead of them
  s.joints[s.joints[right].parent].pos = Vec3(-0.1, 0, 0);
  s.joints[left].pos = Vec3(0.1, 0, 0.15);
  s.joints[right].pos = Vec3(-0.1, 0, 0.15);
  apply_bone_offsets(s, measured_bone_offsets(s.category));
  EXPECT_GT(s.joints[left].pos.x() - s.joints[right].pos.x(), 0.2);
  EXPECT_NEAR(s.joints[left].pos.z(), 0.15, 1e-12);
}

}  // namespace
}  // namespace supple
