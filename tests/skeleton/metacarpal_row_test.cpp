#include "skeleton/metacarpal_row.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <stdexcept>
#include <string>

#include "category/category_layout.h"

namespace supple {
namespace {

const char* const kFingers[] = {"index", "middle", "ring", "pinky"};

Vec3& at(Skeleton& s, const std::string& name) {
  const int j = s.find_joint(name);
  if (j < 0) throw std::logic_error("no joint " + name);
  return s.joints[j].pos;
}

/// A hand of the layout in the xy plane: the wrist at the origin, the knuckles in a row at
/// y = 1 (x = -0.3, -0.1, 0.1, 0.3), the bases wherever `base` puts them, the other joints
/// beyond the knuckles.
Skeleton flat_hand(const std::function<Vec3(int)>& base) {
  const CategoryLayout layout = category_layout(Category::hand);
  Skeleton s;
  s.category = "hand";
  for (int j = 0; j < layout.num_joints(); ++j) s.joints.push_back({layout.joint_names[j], layout.parents[j], Vec3(0, 2 + 0.1 * j, 0), true, 1});
  at(s, "wrist") = Vec3::Zero();
  for (int f = 0; f < 4; ++f) {
    at(s, kFingers[f] + std::string("1")) = Vec3(-0.3 + 0.2 * f, 1, 0);
    at(s, kFingers[f] + std::string("0")) = base(f);
  }
  return s;
}

TEST(MetacarpalRow, LaysTheBasesAsTheKnucklesRowScaledAboutItsPlace) {
  // the maps' bases bunched at one point 0.05 out of the palm's plane (+z)
  Skeleton s = flat_hand([](int) { return Vec3(0.02, 0.3, 0.05); });
  MetacarpalRowOptions o;
  ASSERT_TRUE(lay_metacarpal_row(s, o));
  // u = (0, 1, 0), v = (0.6, 0, 0): the centre at (0.6 across, along, 0.05)
  for (int f = 0; f < 4; ++f) {
    const Vec3 want(0.6 * o.across + o.spread * (-0.3 + 0.2 * f), o.along, 0.05);
    EXPECT_LT((at(s, kFingers[f] + std::string("0")) - want).norm(), 1e-12) << kFingers[f];
  }
  EXPECT_EQ(at(s, "wrist"), Vec3::Zero());  // nothing else moves
  EXPECT_EQ(at(s, "index1"), Vec3(-0.3, 1, 0));
}

TEST(MetacarpalRow, KeepsTheMapsMeanOffsetOutOfThePalmOnly) {
  // bases spread in the palm's plane cancel out; only their mean z (out of the plane) stays
  Skeleton a = flat_hand([](int f) { return Vec3(0.5 * f, 0.1 * f, 0.02 * f); });
  Skeleton b = flat_hand([](int) { return Vec3(0, 0, 0.03); });
  ASSERT_TRUE(lay_metacarpal_row(a));
  ASSERT_TRUE(lay_metacarpal_row(b));
  for (const char* f : kFingers) EXPECT_LT((at(a, f + std::string("0")) - at(b, f + std::string("0"))).norm(), 1e-12) << f;
}

TEST(MetacarpalRow, MovesWithTheHandAndItsMirrorImage) {
  Skeleton s = flat_hand([](int f) { return Vec3(0.1 * f, 0.2, 0.04 - 0.01 * f); });
  // a turn, a scale, a shift, and a reflection of x: the row follows
  const Mat3 turn = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (const Mat3& map : {Mat3(1.7 * turn), Mat3(Vec3(-1, 1, 1).asDiagonal() * turn)}) {
    const Vec3 shift(0.3, -0.2, 0.5);
    Skeleton moved = s;
    for (Joint& j : moved.joints) j.pos = map * j.pos + shift;
    Skeleton laid = s;
    ASSERT_TRUE(lay_metacarpal_row(laid));
    ASSERT_TRUE(lay_metacarpal_row(moved));
    for (std::size_t j = 0; j < s.joints.size(); ++j)
      EXPECT_LT((moved.joints[j].pos - (map * laid.joints[j].pos + shift)).norm(), 1e-12) << s.joints[j].name;
  }
}

TEST(MetacarpalRow, LeavesOtherSkeletonsAlone) {
  Skeleton body = flat_hand([](int) { return Vec3(0, 0.3, 0); });
  body.category = "body";
  EXPECT_FALSE(lay_metacarpal_row(body));
  EXPECT_EQ(at(body, "index0"), Vec3(0, 0.3, 0));

  Skeleton missing = flat_hand([](int) { return Vec3(0, 0.3, 0); });
  missing.joints.erase(missing.joints.begin() + category_layout(Category::hand).joint("ring0"));
  EXPECT_FALSE(lay_metacarpal_row(missing));
  EXPECT_EQ(at(missing, "index0"), Vec3(0, 0.3, 0));

  // knuckles in a line through the wrist: no palm
  Skeleton line = flat_hand([](int) { return Vec3(0, 0.3, 0); });
  for (int f = 0; f < 4; ++f) at(line, kFingers[f] + std::string("1")) = Vec3(0, 1 + 0.1 * f, 0);
  EXPECT_FALSE(lay_metacarpal_row(line));
  EXPECT_EQ(at(line, "pinky0"), Vec3(0, 0.3, 0));
}

}  // namespace
}  // namespace supple
