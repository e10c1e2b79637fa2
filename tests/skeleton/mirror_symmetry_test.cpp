#include "skeleton/mirror_symmetry.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "category/category_layout.h"

namespace supple {
namespace {

/// A body in its bind pose, symmetric about x = 0 (left limbs at +x), every confidence 0.5.
Skeleton bind_pose_body() {
  std::map<std::string, Vec3> at = {{"pelvis", {0, 1.0, 0}},  {"spine1", {0, 1.1, 0}}, {"spine2", {0, 1.2, 0}},
                                    {"spine3", {0, 1.35, 0}}, {"neck", {0, 1.5, 0}},  {"head", {0, 1.65, 0}}};
  for (const auto& [side, x] : {std::pair<std::string, double>{"left_", 1.0}, {"right_", -1.0}}) {
    at[side + "hip"] = {0.1 * x, 0.95, 0};
    at[side + "knee"] = {0.12 * x, 0.5, 0.03};
    at[side + "ankle"] = {0.13 * x, 0.08, 0};
    at[side + "foot"] = {0.14 * x, 0.02, 0.12};
    at[side + "collar"] = {0.05 * x, 1.4, 0};
    at[side + "shoulder"] = {0.18 * x, 1.42, 0};
    at[side + "elbow"] = {0.45 * x, 1.42, -0.02};
    at[side + "wrist"] = {0.7 * x, 1.42, 0};
    at[side + "hand"] = {0.8 * x, 1.42, 0};
  }
  const CategoryLayout layout = category_layout(Category::body);
  Skeleton s;
  s.category = "body";
  for (int j = 0; j < layout.num_joints(); ++j)
    s.joints.push_back({layout.joint_names[j], layout.parents[j], at.at(layout.joint_names[j]), true, 0.5});
  return s;
}

Vec3& pos(Skeleton& s, const std::string& name) { return s.joints[s.find_joint(name)].pos; }
double& confidence(Skeleton& s, const std::string& name) { return s.joints[s.find_joint(name)].confidence; }

const MirrorPlane kMidplane{Vec3::Zero(), Vec3::UnitX()};

TEST(MirrorSymmetry, ASymmetricSkeletonStaysAsItIs) {
  const Skeleton before = bind_pose_body();
  Skeleton s = before;
  EXPECT_EQ(symmetrize_skeleton(s, kMidplane), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    EXPECT_NEAR((s.joints[j].pos - before.joints[j].pos).norm(), 0, 1e-12) << s.joints[j].name;
    EXPECT_EQ(s.joints[j].parent, before.joints[j].parent);
    EXPECT_EQ(s.joints[j].name, before.joints[j].name);
  }
}

TEST(MirrorSymmetry, AgreeingChainsAreAveragedAndMidlineJointsProjected) {
  Skeleton s = bind_pose_body();
  pos(s, "left_elbow") += Vec3(0.01, 0.02, 0);
  pos(s, "right_elbow") += Vec3(0.01, 0, 0);  // its mirror image moves by -0.01 in x
  confidence(s, "left_wrist") = 0.9;
  pos(s, "neck").x() = 0.03;
  EXPECT_EQ(symmetrize_skeleton(s, kMidplane), 0);
  EXPECT_NEAR((pos(s, "left_elbow") - Vec3(0.45, 1.43, -0.02)).norm(), 0, 1e-12);
  EXPECT_NEAR((pos(s, "right_elbow") - Vec3(-0.45, 1.43, -0.02)).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(confidence(s, "left_wrist"), 0.7);
  EXPECT_DOUBLE_EQ(confidence(s, "right_wrist"), 0.7);
  EXPECT_NEAR((pos(s, "neck") - Vec3(0, 1.5, 0)).norm(), 0, 1e-12);
}

// A chain folded back onto its elbow, less confident than its partner, becomes the partner's
// mirror image; the other limbs are averaged (unchanged here).
TEST(MirrorSymmetry, AFoldedLessConfidentChainBecomesItsPartnersMirrorImage) {
  Skeleton s = bind_pose_body();
  pos(s, "right_wrist") = Vec3(-0.48, 1.38, -0.05);
  pos(s, "right_hand") = Vec3(-0.46, 1.44, 0);
  confidence(s, "right_wrist") = 0.2;
  pos(s, "left_hand") += Vec3(0.02, 0, 0);
  EXPECT_EQ(symmetrize_skeleton(s, kMidplane), 1);
  EXPECT_NEAR((pos(s, "right_wrist") - Vec3(-0.7, 1.42, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((pos(s, "right_hand") - Vec3(-0.82, 1.42, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((pos(s, "left_hand") - Vec3(0.82, 1.42, 0)).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(confidence(s, "right_wrist"), 0.5);
  EXPECT_NEAR((pos(s, "right_knee") - Vec3(-0.12, 0.5, 0.03)).norm(), 0, 1e-12);
}

// A sided joint whose partner is missing is no midline joint: it stays.
TEST(MirrorSymmetry, ALoneSidedJointStays) {
  Skeleton s;
  s.category = "body";
  s.joints = {{"pelvis", -1, Vec3(0.1, 1, 0), true, 1}, {"left_hip", 0, Vec3(0.2, 0.9, 0), true, 1},
              {"left_knee", 1, Vec3(0.25, 0.5, 0), true, 1}};
  EXPECT_EQ(symmetrize_skeleton(s, kMidplane), 0);
  EXPECT_NEAR((s.joints[0].pos - Vec3(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((s.joints[1].pos - Vec3(0.2, 0.9, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((s.joints[2].pos - Vec3(0.25, 0.5, 0)).norm(), 0, 1e-12);
}

// The plane may lie anywhere: a skeleton and its plane moved together give the moved result.
TEST(MirrorSymmetry, FollowsTheSkeletonAndPlaneMovedTogether) {
  Skeleton a = bind_pose_body();
  pos(a, "left_knee") = Vec3(0.3, 0.7, 0.2);
  confidence(a, "left_knee") = 0.1;
  Skeleton b = a;
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 t(0.5, -1, 2);
  for (Joint& j : b.joints) j.pos = R * j.pos + t;
  symmetrize_skeleton(a, kMidplane);
  symmetrize_skeleton(b, {t, R * Vec3::UnitX()});
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    EXPECT_NEAR((R * a.joints[j].pos + t - b.joints[j].pos).norm(), 0, 1e-9) << a.joints[j].name;
  EXPECT_NEAR((pos(a, "left_knee") - Vec3(0.12, 0.5, 0.03)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace supple
