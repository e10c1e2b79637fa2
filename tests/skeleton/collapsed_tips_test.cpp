#include "skeleton/collapsed_tips.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "category/bone_lengths.h"
#include "category/category_layout.h"

namespace supple {
namespace {

double prior(const std::string& name) {
  const CategoryLayout layout = category_layout(Category::quadruped);
  return bone_lengths(Category::quadruped)[layout.joint(name)].median;
}

/// A head at the origin and a left ear from (0, 0.1, 0) with its two outer joints `gap` apart
/// along +y (collapsed for a small gap).
Skeleton ear(double gap) {
  Skeleton s;
  s.category = "quadruped";
  s.joints = {{"head", -1, Vec3::Zero(), true, 1},
              {"left_ear1", 0, Vec3(0, 0.1, 0), true, 1},
              {"left_ear2", 1, Vec3(0, 0.1 + gap, 0), true, 1},
              {"left_ear3", 2, Vec3(0, 0.1 + 2 * gap, 0), true, 1}};
  return s;
}

/// The head's sphere (radius 0.09) and an ear tube of radius 0.01 along +y from y = 0.1 to `top`,
/// closed by one cap point on the axis 0.005 beyond it (the farthest point from the ear's base).
std::vector<Vec3> head_and_ear(double top) {
  std::vector<Vec3> pts;
  for (int i = 1; i < 12; ++i)
    for (int k = 0; k < 24; ++k) {
      const double t = M_PI * i / 12, p = 2 * M_PI * k / 24;
      pts.emplace_back(0.09 * std::sin(t) * std::cos(p), 0.09 * std::cos(t), 0.09 * std::sin(t) * std::sin(p));
    }
  for (int i = 0; i <= 20; ++i)
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * M_PI * k / 16;
      pts.emplace_back(0.01 * std::cos(a), 0.1 + (top - 0.1) * i / 20, 0.01 * std::sin(a));
    }
  pts.emplace_back(0, top + 0.005, 0);
  return pts;
}

TEST(CollapsedTips, LaysACollapsedEarAlongItsSurfaceAtThePriorLengths) {
  Skeleton s = ear(0.001);
  EXPECT_EQ(stretch_collapsed_tips(s, head_and_ear(0.2)), 2);
  const double l2 = prior("left_ear2"), l3 = prior("left_ear3");
  EXPECT_LT((s.joints[1].pos - Vec3(0, 0.1, 0)).norm(), 1e-15);  // the anchor stays
  EXPECT_LT((s.joints[2].pos - Vec3(0, 0.1 + l2, 0)).norm(), 1e-12);
  EXPECT_LT((s.joints[3].pos - Vec3(0, 0.1 + l2 + l3, 0)).norm(), 1e-12);
}

TEST(CollapsedTips, AShortEarEndsShortOfItsTip) {
  Skeleton s = ear(0.001);
  CollapsedTipOptions o;
  stretch_collapsed_tips(s, head_and_ear(0.125), o);  // the cap at 0.13: 0.03 from the base
  const double l2 = prior("left_ear2"), l3 = prior("left_ear3"), reach = o.reach * 0.03;
  ASSERT_LT(reach, l2 + l3);
  EXPECT_NEAR(s.joints[3].pos.y(), 0.1 + reach, 1e-12);
  EXPECT_NEAR(s.joints[2].pos.y(), 0.1 + reach * l2 / (l2 + l3), 1e-12);
}

TEST(CollapsedTips, AnEarOfItsPriorLengthsStays) {
  Skeleton s = ear(0.6 * prior("left_ear3"));
  const Skeleton before = s;
  EXPECT_EQ(stretch_collapsed_tips(s, head_and_ear(0.2)), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_EQ(s.joints[j].pos, before.joints[j].pos);
}

TEST(CollapsedTips, SurfaceOutsideTheOnwardConeDoesNotCount) {
  Skeleton s = ear(0.001);
  std::vector<Vec3> sideways;  // a spike from the ear's base along +x, 90 degrees off head -> ear1
  for (int i = 1; i <= 20; ++i) sideways.emplace_back(0.005 * i, 0.1, 0);
  EXPECT_EQ(stretch_collapsed_tips(s, sideways), 0);
  EXPECT_EQ(s.joints[3].pos, ear(0.001).joints[3].pos);
}

TEST(CollapsedTips, OtherCategoriesAndUnknownNamesAreLeftAlone) {
  Skeleton s = ear(0.001);
  s.category = "robot";
  EXPECT_EQ(stretch_collapsed_tips(s, head_and_ear(0.2)), 0);
  s.category = "quadruped";
  for (Joint& j : s.joints) j.name = "j_" + j.name;
  EXPECT_EQ(stretch_collapsed_tips(s, head_and_ear(0.2)), 0);
  EXPECT_TRUE(stretches_collapsed_tips("quadruped"));
  EXPECT_FALSE(stretches_collapsed_tips("body"));
  EXPECT_FALSE(stretches_collapsed_tips("hand"));
}

/// A pelvis at the origin and a straight tail along -z, tail k at z = -0.04 k.
Skeleton tail() {
  Skeleton s;
  s.category = "quadruped";
  s.joints = {{"pelvis", -1, Vec3::Zero(), true, 1}};
  for (int k = 1; k <= 6; ++k) s.joints.push_back({"tail" + std::to_string(k), k - 1, Vec3(0, 0, -0.04 * k), true, 1});
  return s;
}

/// A tube of radius 0.02 along -z from z = 0 to `end` (rings every 0.02), closed by a round cap
/// about (0, 0, end): rings every 15 degrees and its pole on the axis 0.02 beyond.
std::vector<Vec3> tail_tube(double end) {
  const auto ring = [](std::vector<Vec3>& pts, double radius, double z) {
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * M_PI * k / 16;
      pts.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  };
  std::vector<Vec3> pts;
  for (int i = 0; i * 0.02 <= -end + 1e-12; ++i) ring(pts, 0.02, -0.02 * i);
  for (int deg = 15; deg < 90; deg += 15) ring(pts, 0.02 * std::cos(deg * M_PI / 180), end - 0.02 * std::sin(deg * M_PI / 180));
  pts.emplace_back(0, 0, end - 0.02);
  return pts;
}

TEST(TailEnd, TheLastJointMovesToOneRadiusInsideTheTip) {
  Skeleton s = tail();
  ASSERT_TRUE(reach_tail_end(s, tail_tube(-0.4)));
  // the tip at z = -0.42, tail5 at -0.2, the radius 0.02: tail6 at -0.4 on the axis; tail2-5
  // spread to equal bones from tail1 (z = -0.04) to there
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.4)).norm(), 1e-12);
  for (int k = 0; k <= 1; ++k) EXPECT_EQ(s.joints[k].pos, tail().joints[k].pos);
  for (int k = 2; k <= 5; ++k) EXPECT_LT((s.joints[k].pos - Vec3(0, 0, -0.04 - 0.072 * (k - 1))).norm(), 1e-12) << k;
}

TEST(TailEnd, TheCapsCentreGivesTheRadiusNotTheLeafsDistanceToTheSurface) {
  Skeleton s = tail();
  s.joints[6].pos = Vec3(0.015, 0, -0.24);  // off the axis: 0.005 from the tube's wall
  ASSERT_TRUE(reach_tail_end(s, tail_tube(-0.4)));
  // the cap's centre, on the ray from tail5 to the tip at z = -0.42
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.4)).norm(), 1e-9);
  // with no fit (a window that holds only the pole) the leaf goes its distance short of the tip
  s = tail();
  s.joints[6].pos = Vec3(0.015, 0, -0.24);
  TailEndOptions pole_only;
  pole_only.cap_window = 0.01;
  ASSERT_TRUE(reach_tail_end(s, tail_tube(-0.4), pole_only));
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.415)).norm(), 1e-9);
}

TEST(TailEnd, ATailAtOrPastItsEndStays) {
  Skeleton s = tail();
  EXPECT_FALSE(reach_tail_end(s, tail_tube(-0.2)));  // the tip at z = -0.22, tail6 at -0.24
  EXPECT_EQ(s.joints[6].pos, tail().joints[6].pos);
}

TEST(TailEnd, TheSpreadFollowsABentTail) {
  Skeleton s = tail();
  // tail1-4 bunched along -z, then 0.1 down to tail5 and 0.04 across (+x) to tail6
  for (int k = 1; k <= 4; ++k) s.joints[k].pos = Vec3(0, 0, -0.04 - 0.02 * (k - 1));
  s.joints[5].pos = Vec3(0, 0, -0.2), s.joints[6].pos = Vec3(0.04, 0, -0.2);
  // the tail's surface: a ring of radius 0.02 about tail6 and its end 0.16 across (one point
  // near the tip: no cap to fit, the leaf goes one radius short of it)
  const std::vector<Vec3> pts = {{0.04, 0.02, -0.2}, {0.04, -0.02, -0.2}, {0.04, 0, -0.18}, {0.04, 0, -0.22}, {0.16, 0, -0.2}};
  ASSERT_TRUE(reach_tail_end(s, pts));
  EXPECT_LT((s.joints[6].pos - Vec3(0.14, 0, -0.2)).norm(), 1e-12);
  // the chain from tail1: 0.06 and 0.1 down, then 0.14 across (0.3 long): bones of 0.06
  EXPECT_LT((s.joints[2].pos - Vec3(0, 0, -0.10)).norm(), 1e-12);
  EXPECT_LT((s.joints[3].pos - Vec3(0, 0, -0.16)).norm(), 1e-12);
  EXPECT_LT((s.joints[4].pos - Vec3(0.02, 0, -0.2)).norm(), 1e-12);
  EXPECT_LT((s.joints[5].pos - Vec3(0.08, 0, -0.2)).norm(), 1e-12);
}

TEST(TailEnd, SurfaceOfAnotherBoneDoesNotCount) {
  Skeleton s = tail();
  // a leg beside the tail, x = 0.2, down to z = -1: its surface lies farther out in the cone
  s.joints.push_back({"hind_left_upper", 0, Vec3(0.2, 0, -0.2), true, 1});
  s.joints.push_back({"hind_left_lower", 7, Vec3(0.2, 0, -1.0), true, 1});
  std::vector<Vec3> pts = tail_tube(-0.4);
  for (int i = 0; i <= 40; ++i) pts.emplace_back(0.2, 0, -0.2 - 0.02 * i);
  ASSERT_TRUE(reach_tail_end(s, pts));
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.4)).norm(), 1e-12);
}

TEST(TailEnd, SurfaceOutsideTheBonesConeDoesNotCount) {
  Skeleton s = tail();
  std::vector<Vec3> pts = tail_tube(-0.4);
  for (int i = 1; i <= 10; ++i) pts.emplace_back(0.1 * i, 0, -0.23);  // sideways from tail6's bone
  ASSERT_TRUE(reach_tail_end(s, pts));
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.4)).norm(), 1e-12);
}

TEST(TailEnd, OtherCategoriesAndTaillessSkeletonsAreLeftAlone) {
  Skeleton s = tail();
  s.category = "body";
  EXPECT_FALSE(reach_tail_end(s, tail_tube(-0.4)));
  s = ear(0.001);
  EXPECT_FALSE(reach_tail_end(s, head_and_ear(0.2)));
  EXPECT_FALSE(reach_tail_end(s, {}));
}

/// No bound on the move (the tail's moves below exceed the default's 0.04).
LeafReachOptions anywhere() {
  LeafReachOptions o;
  o.max_move = 1;
  return o;
}

TEST(LeafReach, ALeafMovesToItsFractionOfTheReachBeyondItsParent) {
  // tail6's bone from tail5 (z = -0.2) along -z; the surface reaches z = -0.42: 0.22 beyond
  Skeleton s = tail();
  EXPECT_EQ(place_leaves_by_reach(s, tail_tube(-0.4), {{"tail6", 0.5}}, anywhere()), 1);
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.31)).norm(), 1e-12);
  for (int k = 0; k <= 5; ++k) EXPECT_EQ(s.joints[k].pos, tail().joints[k].pos);
  s = tail();
  place_leaves_by_reach(s, tail_tube(-0.4), {{"tail6", 0.1}});  // back toward its parent
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.222)).norm(), 1e-12);
}

TEST(LeafReach, SurfaceOfAnotherBoneDoesNotCount) {
  Skeleton s = tail();
  s.joints.push_back({"hind_left_upper", 0, Vec3(0.2, 0, -0.2), true, 1});
  s.joints.push_back({"hind_left_lower", 7, Vec3(0.2, 0, -1.0), true, 1});
  std::vector<Vec3> pts = tail_tube(-0.4);
  for (int i = 0; i <= 40; ++i) pts.emplace_back(0.2, 0, -0.2 - 0.02 * i);  // a leg beside the tail, in the cone
  place_leaves_by_reach(s, pts, {{"tail6", 0.5}}, anywhere());
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.31)).norm(), 1e-12);
}

TEST(LeafReach, SurfaceOutsideTheConeDoesNotCount) {
  Skeleton s = tail();
  std::vector<Vec3> pts = tail_tube(-0.4);
  // nearest tail6's bone and 0.3 beyond its parent along it, but 0.7 and more across
  for (int i = 0; i < 10; ++i) pts.emplace_back(0.7 + 0.1 * i, 0, -0.5);
  place_leaves_by_reach(s, pts, {{"tail6", 0.5}}, anywhere());
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.31)).norm(), 1e-12);
  LeafReachOptions no_cone = anywhere();
  no_cone.cone = -1;
  place_leaves_by_reach(s = tail(), pts, {{"tail6", 0.5}}, no_cone);  // they count
  EXPECT_LT((s.joints[6].pos - Vec3(0, 0, -0.35)).norm(), 1e-12);
}

TEST(LeafReach, ALeafThatWouldMoveTooFarStays) {
  Skeleton s = tail();
  LeafReachOptions near;
  near.max_move = 0.06;  // the move to z = -0.31 is 0.07
  EXPECT_EQ(place_leaves_by_reach(s, tail_tube(-0.4), {{"tail6", 0.5}}, near), 0);
  EXPECT_EQ(s.joints[6].pos, tail().joints[6].pos);
}

TEST(LeafReach, InnerJointsUnknownNamesAndNoSurfaceAreLeftAlone) {
  Skeleton s = tail();
  EXPECT_EQ(place_leaves_by_reach(s, tail_tube(-0.4), {{"tail5", 0.5}, {"pelvis", 0.5}, {"nowhere", 0.5}}), 0);
  EXPECT_EQ(place_leaves_by_reach(s, {}, {{"tail6", 0.5}}), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_EQ(s.joints[j].pos, tail().joints[j].pos);
}

TEST(LeafReach, TheMeasuredReachesNameLeavesOfTheirLayout) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    for (const LeafReach& r : measured_leaf_reaches(category_name(c))) {
      const int j = layout.find_joint(r.joint);
      ASSERT_GE(j, 0) << r.joint;
      EXPECT_GE(layout.parents[j], 0) << r.joint;
      for (int k = 0; k < layout.num_joints(); ++k) EXPECT_NE(layout.parents[k], j) << r.joint;
      EXPECT_GT(r.fraction, 0) << r.joint;
      EXPECT_LT(r.fraction, 1) << r.joint;
    }
  }
  EXPECT_FALSE(measured_leaf_reaches("body").empty());
  EXPECT_TRUE(measured_leaf_reaches("quadruped").empty());
  EXPECT_TRUE(measured_leaf_reaches("robot").empty());
}

/// An ear's tip reach as the table gives it, with no bound on the move.
std::vector<TipReach> ear_tip(double fraction) { return {{"left_ear3", "left_ear1", fraction}}; }

TipReachOptions unbounded() {
  TipReachOptions o;
  o.max_move = 1;
  return o;
}

TEST(TipReach, AChainEndMovesToItsFractionOfTheWayToTheTipAndTheJointsBetweenFollow) {
  // the ear from y = 0.1 (ear1) to its tip at y = 0.305; ear2 halfway between ear1 and ear3
  Skeleton s = ear(0.05);
  EXPECT_EQ(place_at_tip_reach(s, head_and_ear(0.3), ear_tip(0.6), unbounded()), 1);
  EXPECT_LT((s.joints[3].pos - Vec3(0, 0.1 + 0.6 * 0.205, 0)).norm(), 1e-12);
  EXPECT_LT((s.joints[2].pos - Vec3(0, 0.1 + 0.3 * 0.205, 0)).norm(), 1e-12);
  for (int k = 0; k <= 1; ++k) EXPECT_EQ(s.joints[k].pos, ear(0.05).joints[k].pos);
}

TEST(TipReach, AnEndOffTheAxisComesOntoTheRayToTheTip) {
  Skeleton s = ear(0.05);
  s.joints[3].pos = Vec3(0.03, 0.2, 0);  // 17 degrees off the ear's axis
  const Vec3 line = s.joints[3].pos - s.joints[1].pos;
  const double f2 = (s.joints[2].pos - s.joints[1].pos).dot(line) / line.squaredNorm();
  ASSERT_EQ(place_at_tip_reach(s, head_and_ear(0.3), ear_tip(0.6), unbounded()), 1);
  const Vec3 end(0, 0.1 + 0.6 * 0.205, 0);
  EXPECT_LT((s.joints[3].pos - end).norm(), 1e-12);
  EXPECT_LT((s.joints[2].pos - (Vec3(0, 0.1, 0) + f2 * (end - Vec3(0, 0.1, 0)))).norm(), 1e-12);
}

TEST(TipReach, SurfaceOfAnotherBoneOrOutsideTheConeDoesNotCount) {
  Skeleton s = ear(0.05);
  s.joints.push_back({"right_ear1", 0, Vec3(0.3, 0.1, 0), true, 1});
  s.joints.push_back({"right_ear2", 4, Vec3(0.3, 0.5, 0), true, 1});
  std::vector<Vec3> pts = head_and_ear(0.3);
  for (int i = 0; i <= 20; ++i) pts.emplace_back(0.3, 0.1 + 0.02 * i, 0);  // the other ear, in the cone above y = 0.28
  for (int i = 0; i < 6; ++i) pts.emplace_back(-0.4 - 0.1 * i, 0.32, 0);  // nearest ear3's bone, past the tip, but sideways
  ASSERT_EQ(place_at_tip_reach(s, pts, ear_tip(0.6), unbounded()), 1);
  EXPECT_LT((s.joints[3].pos - Vec3(0, 0.1 + 0.6 * 0.205, 0)).norm(), 1e-12);
}

TEST(TipReach, AChainWhoseEndWouldMoveTooFarStays) {
  Skeleton s = ear(0.05);
  TipReachOptions near;
  near.max_move = 0.02;  // the move to y = 0.223 is 0.023
  EXPECT_EQ(place_at_tip_reach(s, head_and_ear(0.3), ear_tip(0.6), near), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_EQ(s.joints[j].pos, ear(0.05).joints[j].pos);
}

TEST(TipReach, UnknownNamesABaseNotAboveAndNoSurfaceAreLeftAlone) {
  Skeleton s = ear(0.05);
  EXPECT_EQ(place_at_tip_reach(s, head_and_ear(0.3),
                               {{"left_ear3", "right_ear1", 0.6}, {"left_ear1", "left_ear3", 0.6}, {"left_ear3", "left_ear3", 0.6},
                                {"nowhere", "left_ear1", 0.6}},
                               unbounded()),
            0);
  EXPECT_EQ(place_at_tip_reach(s, {}, ear_tip(0.6), unbounded()), 0);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_EQ(s.joints[j].pos, ear(0.05).joints[j].pos);
}

TEST(TipReach, TheMeasuredReachesNameChainsOfTheirLayout) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    for (const TipReach& r : measured_tip_reaches(category_name(c))) {
      const int j = layout.find_joint(r.joint), b = layout.find_joint(r.base);
      ASSERT_GE(j, 0) << r.joint;
      ASSERT_GE(b, 0) << r.base;
      int k = layout.parents[j];
      while (k >= 0 && k != b) k = layout.parents[k];
      EXPECT_EQ(k, b) << r.base << " above " << r.joint;
      EXPECT_GT(r.fraction, 0) << r.joint;
      EXPECT_LT(r.fraction, 1) << r.joint;
    }
  }
  EXPECT_EQ(measured_tip_reaches("quadruped").size(), 2u);
  EXPECT_TRUE(measured_tip_reaches("body").empty());
  EXPECT_TRUE(measured_tip_reaches("robot").empty());
}

}  // namespace
}  // namespace supple
