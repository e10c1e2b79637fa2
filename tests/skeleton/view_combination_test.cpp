#include "skeleton/view_combination.h"

#include <gtest/gtest.h>

#include "category/bone_lengths.h"
#include "category/category_layout.h"

namespace supple {
namespace {

Skeleton three_joints(const Vec3& left, const Vec3& right) {
  Skeleton s;
  s.joints = {{"pelvis", -1, Vec3(0, 0, 0), true, 0.8}, {"left_hip", 0, left, true, 0.6}, {"right_hip", 0, right, true, 0.4}};
  return s;
}

TEST(ViewCombination, AveragesJointsAndMatchesLeftAndRight) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  // the second pass labels the hips the other way round, and is off by 0.02 in y
  Skeleton second = three_joints(Vec3(-1, 0.02, 0), Vec3(1, 0.02, 0));
  second.joints[0].pos = Vec3(0, 0.02, 0);
  const Skeleton avg = combine_view_estimates({first, second});
  EXPECT_LT((avg.joints[0].pos - Vec3(0, 0.01, 0)).norm(), 1e-12);
  EXPECT_LT((avg.joints[1].pos - Vec3(1, 0.01, 0)).norm(), 1e-12);
  EXPECT_LT((avg.joints[2].pos - Vec3(-1, 0.01, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(avg.joints[1].confidence, 0.5);  // (0.6 + the matched right hip's 0.4) / 2
  EXPECT_EQ(avg.joints[2].parent, 0);
}

// Estimates farther apart than kViewAgreement (within kViewReading): the more confident one, not
// the average.
TEST(ViewCombination, KeepsTheMoreConfidentWhereThePassesDisagree) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  Skeleton second = three_joints(Vec3(1, 0.1, 0), Vec3(-1, 0.1, 0));
  second.joints[1].confidence = 0.9;  // above the first's 0.6
  const Skeleton out = combine_view_estimates({first, second});
  EXPECT_EQ(out.joints[1].pos, Vec3(1, 0.1, 0));
  EXPECT_DOUBLE_EQ(out.joints[1].confidence, 0.9);
  EXPECT_EQ(out.joints[2].pos, Vec3(-1, 0, 0));  // the first's 0.4 ties the second's: the first stays
}

// A knee parsed onto its ankle makes one bone too long and the next none: the other pass's knee,
// at the prior lengths, wins although less confident.
TEST(ViewCombination, WhereThePassesDisagreeBonesThatFitThePriorsWin) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<BoneLength> priors = bone_lengths(Category::body);
  const double knee = priors[layout.joint("left_knee")].median, ankle = priors[layout.joint("left_ankle")].median;
  Skeleton first;
  first.category = "body";
  first.joints = {{"left_hip", -1, Vec3(0, 0, 0), true, 0.9},
                  {"left_knee", 0, Vec3(0, -knee - ankle, 0), true, 0.6},
                  {"left_ankle", 1, Vec3(0, -knee - ankle, 0), true, 0.9}};
  Skeleton second = first;
  second.joints[1].pos = Vec3(0, -knee, 0);
  second.joints[1].confidence = 0.4;
  EXPECT_EQ(combine_view_estimates({first, second}).joints[1].pos, Vec3(0, -knee, 0));
  first.category = second.category = "";  // no priors: the more confident
  EXPECT_EQ(combine_view_estimates({first, second}).joints[1].pos, Vec3(0, -knee - ankle, 0));
}

// Of three views, the two that agree outvote a more confident third; their average is kept.
TEST(ViewCombination, TheEstimateMostViewsAgreeWithWins) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  Skeleton second = three_joints(Vec3(1, 0.3, 0), Vec3(-1, 0, 0));
  second.joints[1].confidence = 0.9;
  Skeleton third = three_joints(Vec3(1, 0.02, 0), Vec3(-1, 0, 0));
  third.joints[1].confidence = 0.2;
  EXPECT_EQ(combine_view_estimates({first, second}).joints[1].pos, Vec3(1, 0.3, 0));  // two: the more confident
  for (const std::vector<Skeleton>& order : {std::vector<Skeleton>{first, second, third}, std::vector<Skeleton>{first, third, second}}) {
    const Skeleton out = combine_view_estimates(order);
    EXPECT_LT((out.joints[1].pos - Vec3(1, 0.01, 0)).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(out.joints[1].confidence, 0.4);  // (0.6 + 0.2) / 2
    EXPECT_LT((out.joints[2].pos - Vec3(-1, 0, 0)).norm(), 1e-12);  // all three agree
  }
  EXPECT_TRUE(combine_view_estimates({}).joints.empty());
}

// Two views that read the shape otherwise (every joint 0.5 off) would outvote the first joint by
// joint; their median joint lies beyond kViewReading, so they take no part.
TEST(ViewCombination, EstimatesThatReadTheShapeOtherwiseTakeNoPart) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  Skeleton other = three_joints(Vec3(1, 0.5, 0), Vec3(-1, 0.5, 0));
  other.joints[0].pos = Vec3(0, 0.5, 0);
  const Skeleton kept = combine_view_estimates({first, other, other});
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(kept.joints[j].pos, first.joints[j].pos) << j;
  ViewCombineOptions any;
  any.reading = 1;
  const Skeleton outvoted = combine_view_estimates({first, other, other}, any);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(outvoted.joints[j].pos, other.joints[j].pos) << j;
}

TEST(ViewCombination, KeepsTheFirstWhenTheSkeletonsDiffer) {
  const Skeleton first = three_joints(Vec3(1, 0, 0), Vec3(-1, 0, 0));
  Skeleton second = three_joints(Vec3(5, 0, 0), Vec3(-5, 0, 0));
  second.joints[2].name = "joint_2";
  EXPECT_EQ(combine_view_estimates({first, second}).joints[1].pos, first.joints[1].pos);
  second.joints.pop_back();
  EXPECT_EQ(combine_view_estimates({first, second}).joints.size(), 3u);
}

/// Pelvis, hips, knees and ankles: the left leg at x = +1, the right at x = -1, y down the leg.
Skeleton two_legs() {
  Skeleton s;
  s.joints = {{"pelvis", -1, Vec3(0, 0, 0), true, 0.9},     {"left_hip", 0, Vec3(1, 0, 0), true, 0.8},
              {"right_hip", 0, Vec3(-1, 0, 0), true, 0.7},  {"left_knee", 1, Vec3(1, -1, 0), true, 0.6},
              {"right_knee", 2, Vec3(-1, -1, 0), true, 0.5}, {"left_ankle", 3, Vec3(1, -2, 0), true, 0.4},
              {"right_ankle", 4, Vec3(-1, -2, 0), true, 0.3}};
  return s;
}

TEST(ViewCombination, UncrossingLeavesUncrossedChainsAlone) {
  Skeleton s = two_legs();
  uncross_mirror_pairs(s);
  const Skeleton legs = two_legs();
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    EXPECT_EQ(s.joints[j].pos, legs.joints[j].pos) << s.joints[j].name;
    EXPECT_EQ(s.joints[j].confidence, legs.joints[j].confidence) << s.joints[j].name;
  }
}

// Knees on the wrong legs: they swap, and then the ankles, which hung from the crossed knees,
// are checked against the mended knees (parents first).
TEST(ViewCombination, CrossedChainsSwapParentsFirst) {
  for (bool ankles_crossed_too : {false, true}) {
    Skeleton s = two_legs();
    std::swap(s.joints[3].pos, s.joints[4].pos);  // the knees
    if (ankles_crossed_too) std::swap(s.joints[5].pos, s.joints[6].pos);
    uncross_mirror_pairs(s);
    for (const Joint& j : s.joints) {
      if (j.name.rfind("left_", 0) == 0) {
        EXPECT_GT(j.pos.x(), 0) << j.name << " ankles crossed " << ankles_crossed_too;
      } else if (j.name.rfind("right_", 0) == 0) {
        EXPECT_LT(j.pos.x(), 0) << j.name << " ankles crossed " << ankles_crossed_too;
      }
    }
    EXPECT_DOUBLE_EQ(s.joints[3].confidence, 0.5);  // the confidence goes with the position
    EXPECT_DOUBLE_EQ(s.joints[4].confidence, 0.6);
  }
}

// Pairs sharing a parent (the hips) have no crossing to mend; nor do names without a partner.
TEST(ViewCombination, UncrossingSkipsPairsOfOneParentAndUnpairedNames) {
  Skeleton hips = three_joints(Vec3(-1, 0, 0), Vec3(1, 0, 0));  // the other way round, both on the pelvis
  uncross_mirror_pairs(hips);
  EXPECT_EQ(hips.joints[1].pos, Vec3(-1, 0, 0));
  Skeleton s = two_legs();
  s.joints[4].name = "joint_4";  // the right leg below the hip loses its names
  s.joints[6].name = "joint_6";
  std::swap(s.joints[3].pos, s.joints[4].pos);
  const Skeleton before = s;
  uncross_mirror_pairs(s);
  for (std::size_t j = 0; j < s.joints.size(); ++j) EXPECT_EQ(s.joints[j].pos, before.joints[j].pos) << s.joints[j].name;
}

// A hand laid out straight, each finger's joints 0.1 apart along y, the fingers 0.2 apart in x.
Skeleton straight_hand() {
  const CategoryLayout layout = category_layout(Category::hand);
  Skeleton s;
  s.category = "hand";
  for (int j = 0; j < layout.num_joints(); ++j) s.joints.push_back({layout.joint_names[j], layout.parents[j], Vec3::Zero(), true, 0.5});
  for (int b = 0; b < layout.num_branches(); ++b)
    for (std::size_t k = 0; k < layout.branches[b].joints.size(); ++k)
      s.joints[layout.branches[b].joints[k]].pos = Vec3(0.2 * b, 0.1 * double(k + 1), 0);
  return s;
}

// Two of three views put the middle fingertip on the ring fingertip: joint by joint that would
// merge them; the ring tip, which all three views agree on, is placed first, and the middle tip
// takes the one view that keeps it off the ring finger. Without the rule (or without a layout)
// the two tips merge.
TEST(ViewCombination, FingersKeepApart) {
  const Skeleton hand = straight_hand();
  const int middle = hand.find_joint("middle4"), ring = hand.find_joint("ring4");
  Skeleton merged = hand;
  merged.joints[middle].pos = hand.joints[ring].pos + Vec3(0.01, 0, 0);
  const Skeleton apart = combine_view_estimates({hand, merged, merged});
  for (std::size_t j = 0; j < hand.joints.size(); ++j)
    EXPECT_LT((apart.joints[j].pos - hand.joints[j].pos).norm(), 1e-12) << hand.joints[j].name;
  ViewCombineOptions off;
  off.keep_like_apart = false;
  EXPECT_LT((combine_view_estimates({hand, merged, merged}, off).joints[middle].pos - merged.joints[middle].pos).norm(), 1e-12);
  Skeleton a = hand, b = merged;
  a.category = b.category = "";
  EXPECT_LT((combine_view_estimates({a, b, b}).joints[middle].pos - merged.joints[middle].pos).norm(), 1e-12);
}

// With no view that keeps it off, a joint keeps its best estimate; a finger's first joint (a
// metacarpal base, near its neighbours by nature) is never moved off another's.
TEST(ViewCombination, FingersWithoutAnotherEstimateAndBasesStay) {
  const Skeleton hand = straight_hand();
  const int middle = hand.find_joint("middle4"), ring = hand.find_joint("ring4");
  Skeleton merged = hand;
  merged.joints[middle].pos = hand.joints[ring].pos + Vec3(0.01, 0, 0);
  EXPECT_LT((combine_view_estimates({merged, merged}).joints[middle].pos - merged.joints[middle].pos).norm(), 1e-12);
  const int base = hand.find_joint("middle0"), ring_base = hand.find_joint("ring0");
  Skeleton bases = hand;
  bases.joints[base].pos = hand.joints[ring_base].pos + Vec3(0.01, 0, 0);
  EXPECT_LT((combine_view_estimates({hand, bases, bases}).joints[base].pos - bases.joints[base].pos).norm(), 1e-12);
}

}  // namespace
}  // namespace supple
