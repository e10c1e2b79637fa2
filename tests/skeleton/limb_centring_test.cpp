#include "skeleton/limb_centring.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "category/bone_lengths.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"

namespace supple {
namespace {

/// A closed cylinder along z from -0.5 to 0.5 of the given radius, its x stretched by `stretch`
/// (an elliptic section for stretch != 1).
Mesh limb(double radius, double stretch = 1, int segments = 256) {
  CylinderOptions o;
  o.radius = radius;
  o.segments = segments;
  o.stacks = 8;
  Mesh m = make_cylinder(o);
  for (Vec3& v : m.vertices) v.x() *= stretch;
  return m;
}

double off_axis(const Vec3& p) { return std::hypot(p.x(), p.y()); }

TEST(LimbCentring, OneStepReachesTheCentreOfACircle) {
  const Mesh m = limb(0.1);
  Random rng(7);
  for (int i = 0; i < 50; ++i) {
    const double a = rng.uniform(0, 2 * M_PI), r = rng.uniform(0, 0.07), z = rng.uniform(-0.3, 0.3);
    const Vec3 p(r * std::cos(a), r * std::sin(a), z);
    const Vec3 c = cross_section_centre(m, p, Vec3(0, 0, 2));
    EXPECT_LT(off_axis(c), 1e-4) << "from " << p.transpose();
    EXPECT_NEAR(c.z(), z, 1e-12);  // across the axis only
  }
}

TEST(LimbCentring, StepsConvergeToTheCentreOfAnEllipse) {
  const Mesh m = limb(0.1, 2);  // semi-axes 0.2 and 0.1
  LimbCentringOptions o;
  o.max_hit = 0.5;
  Vec3 p(0.12, -0.05, 0.1);
  double before = off_axis(p);
  const Vec3 first = cross_section_centre(m, p, Vec3::UnitZ(), o);
  EXPECT_GT(off_axis(first), 1e-3);  // one step is not the centre: the section is no circle
  for (int round = 0; round < 40; ++round) {
    p = cross_section_centre(m, p, Vec3::UnitZ(), o);
    EXPECT_LE(off_axis(p), before + 1e-12);
    before = off_axis(p);
  }
  EXPECT_LT(off_axis(p), 1e-4);
}

TEST(LimbCentring, TooFewRaysHittingLeavesThePoint) {
  const Mesh m = limb(0.1);
  const Vec3 outside(0.5, 0, 0);  // beyond max_hit from every side of the cylinder
  EXPECT_EQ(cross_section_centre(m, outside, Vec3::UnitZ()), outside);
  LimbCentringOptions tight;
  tight.max_hit = 0.05;  // the wall is 0.1 away from the axis
  EXPECT_EQ(cross_section_centre(m, Vec3(0, 0, 0), Vec3::UnitZ(), tight), Vec3(0, 0, 0));
}

/// A leg from a hip at the top of the cylinder down to an ankle near its bottom, the knee off
/// the axis by `knee_off`, plus a collar hanging below the knee (not an axial joint).
Skeleton leg(double knee_off) {
  Skeleton s;
  s.category = "body";
  s.joints = {{"left_hip", -1, Vec3(0.005, 0, 0.4), true, 1},
              {"left_knee", 0, Vec3(knee_off, 0, 0), true, 1},
              {"left_ankle", 1, Vec3(0, 0.01, -0.4), true, 1},
              {"left_collar", 1, Vec3(0.02, 0.01, -0.2), true, 1}};
  return s;
}

/// A joint's bend lead (bend_leads) in `skeleton`, toward the outside of its bend.
Vec3 lean(const Skeleton& s, int j, int child) {
  const Vec3 in = (s.joints[j].pos - s.joints[s.joints[j].parent].pos).normalized();
  const Vec3 out = (s.joints[child].pos - s.joints[j].pos).normalized();
  const CategoryLayout layout = category_layout(Category::body);
  const BendLead lead = bend_leads(Category::body)[layout.joint(s.joints[j].name)];
  return lead.at(std::acos(in.dot(out))) * (in - out).normalized();
}

TEST(LimbCentring, AxialJointsMoveAcrossTheirBonesOnly) {
  const Mesh m = limb(0.05);
  Skeleton s = leg(0.02);
  s.joints.pop_back();  // the knee's one child: the ankle
  const Skeleton before = s;
  EXPECT_EQ(centre_joints_in_limbs(s, m), 2);  // the knee and the ankle; the hip has no parent
  EXPECT_EQ(s.joints[0].pos, before.joints[0].pos);
  // the ankle has no child, so no bend and no lead; the knee ends its lead from the axis
  EXPECT_LT(off_axis(s.joints[2].pos), 1e-3);
  const Vec3 knee_lean = lean(before, 1, 2);
  EXPECT_GT(knee_lean.norm(), 0.005);
  EXPECT_LT(off_axis(s.joints[1].pos - knee_lean), 1e-3);
  // the knee stays in the plane normal to the mean direction of its two bones
  const Vec3 axis = (before.joints[1].pos - before.joints[0].pos).normalized() +
                    (before.joints[2].pos - before.joints[1].pos).normalized();
  EXPECT_NEAR((s.joints[1].pos - before.joints[1].pos).dot(axis), 0, 1e-12);
}

TEST(LimbCentring, OtherJointsAndMovesBeyondTheReachStay) {
  const Mesh m = limb(0.05);
  Skeleton s = leg(0.045);  // the knee 0.045 off the axis, beyond the default reach of 0.04
  const Skeleton before = s;
  EXPECT_EQ(centre_joints_in_limbs(s, m), 1);  // the ankle alone
  EXPECT_EQ(s.joints[1].pos, before.joints[1].pos);
  EXPECT_EQ(s.joints[3].pos, before.joints[3].pos);  // a collar is not centred
  s = before;
  s.category = "";
  EXPECT_EQ(centre_joints_in_limbs(s, m), 0);
}

// An elbow bent by a right angle inside a ball: every plane through it cuts the ball in a circle
// centred at the ball's centre's projection on the plane, and the elbow ends its bend lead from
// there, toward the point of the elbow (away from the shoulder and from the wrist).
TEST(LimbCentring, ABentJointEndsItsLeadOutsideTheCentre) {
  const Vec3 ball(0.02, -0.01, 0.005);
  const Mesh m = make_icosphere(6, ball, 0.1);
  Skeleton s;
  s.category = "body";
  s.joints = {{"left_shoulder", -1, Vec3(0, 0.4, 0), true, 1},
              {"left_elbow", 0, Vec3(0, 0, 0), true, 1},
              {"left_wrist", 1, Vec3(0.4, 0, 0), true, 1}};
  const Skeleton before = s;
  EXPECT_EQ(centre_joints_in_limbs(s, m), 1);  // the elbow; the wrist has no child here
  const Vec3 axis = Vec3(1, -1, 0).normalized();  // the bisector of the two bones
  const Vec3 in_plane = ball - ball.dot(axis) * axis;  // the ball's centre projected on the plane
  const Vec3 expected = in_plane + bend_leads(Category::body)[category_layout(Category::body).joint("left_elbow")].at(M_PI / 2) *
                                       Vec3(-1, -1, 0).normalized();
  EXPECT_LT((s.joints[1].pos - expected).norm(), 5e-4);
  EXPECT_GT((s.joints[1].pos - in_plane).norm(), 0.01);  // the lead is no rounding
  EXPECT_EQ(s.joints[2].pos, before.joints[2].pos);
}

// Leads only where a joint is centred and has a child to bend toward, equal for mirror images.
TEST(LimbCentring, BendLeadsOnlyOnAxialJoints) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    const std::vector<BendLead> leads = bend_leads(c);
    ASSERT_EQ(int(leads.size()), layout.num_joints()) << category_name(c);
    const std::vector<std::string> axial = axial_joints(c);
    const std::vector<int> mirror = mirror_joints(layout);
    int with_lead = 0;
    for (int j = 0; j < layout.num_joints(); ++j) {
      const bool leads_off = leads[j].base != 0 || leads[j].per_radian != 0;
      with_lead += leads_off;
      const bool has_child = std::count(layout.parents.begin(), layout.parents.end(), j) == 1;
      if (leads_off) {
        EXPECT_NE(std::find(axial.begin(), axial.end(), layout.joint_names[j]), axial.end()) << layout.joint_names[j];
        EXPECT_TRUE(has_child) << layout.joint_names[j];
        EXPECT_LT(std::abs(leads[j].at(M_PI / 2)), 0.05) << layout.joint_names[j];  // within a limb's radius
      }
      EXPECT_EQ(leads[j].base, leads[mirror[j]].base) << layout.joint_names[j];
      EXPECT_EQ(leads[j].per_radian, leads[mirror[j]].per_radian) << layout.joint_names[j];
    }
    EXPECT_GT(with_lead, 0) << category_name(c);
  }
}

TEST(LimbCentring, AxialJointsAreLayoutJoints) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    EXPECT_FALSE(axial_joints(c).empty());
    for (const std::string& name : axial_joints(c)) {
      const int j = layout.find_joint(name);
      ASSERT_GE(j, 0) << name;
      EXPECT_GE(layout.parents[j], 0) << name;
    }
  }
}

}  // namespace
}  // namespace supple
