#include "skeleton/collapsed_tips.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace supple
