#include "skeleton/extract_pipeline.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

#include "category/bone_lengths.h"
#include "category/category_layout.h"
#include "geometry/canonical_frame.h"
#include "geometry/primitive_shapes.h"
#include "profile/profile_grid.h"
#include "skeleton/metacarpal_row.h"
#include "../test_meshes.h"

namespace supple {
namespace {

using test::skewed_blob;

/// A network-free estimator: one joint at the view's surface point (P_r on each pixel's ray) of
/// the largest `extent` (by default the farthest from the centre), confident by `confidence` of
/// that point (view coordinates).
SkeletonEstimator farthest_point(std::function<double(const Vec3&)> confidence,
                                 std::function<double(const Vec3&)> extent = [](const Vec3& p) { return p.norm(); }) {
  return [confidence, extent](const ImageStack& profile, const SurfaceWinding*, AssemblyTrace*) {
    const float* ray = profile.channel(int(ProfileChannel::ray));
    const auto point = [&](int pixel) {
      Spherical s;
      s.rho = ray[pixel];
      s.phi = pixel_center(pixel / profile.cols, profile.rows, 2 * M_PI);
      s.theta = pixel_center(pixel % profile.cols, profile.cols, M_PI);
      return to_cartesian(s);
    };
    int best = 0;
    for (int p = 1; p < profile.rows * profile.cols; ++p)
      if (extent(point(p)) > extent(point(best))) best = p;
    Skeleton sk;
    Joint j;
    j.name = "tip";
    j.pos = point(best);
    j.confidence = confidence(j.pos);
    sk.joints.push_back(j);
    return sk;
  };
}

// The turn test keeps whichever view the estimator is surer of, and either way the joint comes
// back to the same place on the input.
TEST(ExtractPipeline, TurnTestKeepsTheMoreConfidentViewAndMapsItBack) {
  const Mesh m = skewed_blob();
  ExtractOptions o;
  o.mirror_pass = false;
  o.long_axis_turns.clear();
  o.turn_test = false;
  const ExtractResult plain = extract_skeleton(m, farthest_point([](const Vec3&) { return 0.5; }), o);
  const Vec3 tip = plain.canonical.joints[0].pos;  // canonical; its turned image lies elsewhere
  const Vec3 turned_tip = plain.frame.half_turn() * tip;
  ASSERT_GT((turned_tip - tip).norm(), 0.5);
  o.turn_test = true;
  for (const bool prefer_turned : {false, true}) {
    // more confident near the point the preferred view sees its tip at
    const Vec3 target = prefer_turned ? turned_tip : tip;
    const auto near_target = [target](const Vec3& p) { return 1.0 / (1.0 + (p - target).norm()); };
    const ExtractResult r = extract_skeleton(m, farthest_point(near_target), o);
    EXPECT_EQ(r.turned(), prefer_turned);
    EXPECT_NEAR((r.view - (prefer_turned ? r.frame.half_turn() : Mat3::Identity())).norm(), 0, 1e-12);
    // within two pixels of the 128-pixel maps
    EXPECT_LT((r.skeleton.joints[0].pos - plain.skeleton.joints[0].pos).norm(), 2 * 2 * M_PI / 128 * 3.0);
    EXPECT_LT((r.canonical.joints[0].pos - tip).norm(), 2 * 2 * M_PI / 128);
  }
}

// Without the turn test the first view is kept whatever the confidence.
TEST(ExtractPipeline, WithoutTheTurnTestTheFirstViewStays) {
  const Mesh m = skewed_blob();
  ExtractOptions o;
  o.mirror_pass = false;
  o.long_axis_turns.clear();
  o.turn_test = false;
  const ExtractResult r = extract_skeleton(m, farthest_point([](const Vec3& p) { return 0.5 + 0.4 * p.x(); }), o);
  EXPECT_FALSE(r.turned());
  EXPECT_NEAR((r.view - Mat3::Identity()).norm(), 0, 1e-12);
}

// Views turned about the long axis see the point farthest from that axis elsewhere in their
// images, and their estimates come back onto the first's (made surer of points farther from
// where the first view sees it, so a turned estimate brought back wrong would win); run one at a
// time or side by side, the skeleton is the same.
TEST(ExtractPipeline, TurnedViewsComeBackOntoTheFirstAndDoNotDependOnThreads) {
  const Mesh m = skewed_blob();
  const Vec3 axis = Vec3(1, 1, 1).normalized();  // the long axis in every view (lambda alignment)
  const auto off_axis = [axis](const Vec3& p) { return (p - p.dot(axis) * axis).norm(); };
  ExtractOptions o;
  o.turn_test = false;
  o.mirror_pass = false;
  o.long_axis_turns.clear();
  const Vec3 first = extract_skeleton(m, farthest_point([](const Vec3&) { return 0.5; }, off_axis), o).canonical.joints[0].pos;
  const SkeletonEstimator tip = farthest_point([first](const Vec3& p) { return 0.5 + 0.1 * (p - first).norm(); }, off_axis);
  const double pixel = 2 * M_PI / 128;
  for (const std::vector<double>& turns : {std::vector<double>{16, -16}, std::vector<double>{30}}) {
    o.long_axis_turns = turns;
    const ExtractResult r = extract_skeleton(m, tip, o);
    EXPECT_LT((r.canonical.joints[0].pos - first).norm(), 2 * pixel) << turns.size() << " turns";
    EXPECT_GT(r.canonical.joints[0].confidence, 0.5 + 0.05 * 0.1) << "a turned view's estimate took part";
  }
  const ExtractResult plain = extract_skeleton(m, tip, ExtractOptions{});
  ASSERT_GT((plain.frame.long_axis_turn(M_PI / 6) * first - first).norm(), 0.1);
  o.mirror_pass = true;
  o.long_axis_turns = {16, -16};
  const ExtractResult side_by_side = extract_skeleton(m, tip, o);
  ExtractResult alone;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    alone = extract_skeleton(m, tip, o);
  }
  EXPECT_EQ(alone.canonical.joints[0].pos, side_by_side.canonical.joints[0].pos);
  EXPECT_EQ(alone.canonical.joints[0].confidence, side_by_side.canonical.joints[0].confidence);
}

// Limb centring runs on the estimate in the canonical frame: a knee off its leg's axis inside a
// thin cylinder comes onto the axis, and stays without the option.
TEST(ExtractPipeline, CentresLimbJointsInTheirSectionsUnlessTurnedOff) {
  CylinderOptions leg_shape;
  leg_shape.base = Vec3(0, 0, -1);
  leg_shape.axis = Vec3(0, 0, 2);
  leg_shape.radius = 0.05;
  const Mesh m = make_cylinder(leg_shape);
  const CanonicalFrame frame = estimate_canonical_frame(m);
  const Vec3 origin = frame.to_canonical(Vec3::Zero());
  const Vec3 along = (frame.to_canonical(Vec3::UnitZ()) - origin).normalized();
  const Vec3 across = along.unitOrthogonal();
  const Vec3 knee = origin + 0.02 * across;
  const SkeletonEstimator leg = [&](const ImageStack&, const SurfaceWinding*, AssemblyTrace*) {
    Skeleton s;
    s.category = "body";
    s.joints = {{"left_hip", -1, origin + 0.5 * along, true, 1},
                {"left_knee", 0, knee, true, 1},
                {"left_ankle", 1, origin - 0.5 * along, true, 1}};
    return s;
  };
  ExtractOptions o;
  o.mirror_pass = false;
  o.long_axis_turns.clear();
  o.turn_test = false;
  const ExtractResult on = extract_skeleton(m, leg, o);
  const Vec3 moved = on.canonical.joints[1].pos - origin;
  // on the axis but for the knee's bend lead, toward the outside of its bend (+across)
  const double bend = 2 * std::atan2(0.02, 0.5);
  const Vec3 lean = bend_leads(Category::body)[category_layout(Category::body).joint("left_knee")].at(bend) * across;
  EXPECT_GT(lean.norm(), 0.005);
  EXPECT_LT((moved - moved.dot(along) * along - lean).norm(), 2e-3);
  EXPECT_NEAR(moved.dot(along), 0, 1e-9);  // and no further along it
  o.centre_limbs = false;
  const ExtractResult off = extract_skeleton(m, leg, o);
  EXPECT_LT((off.canonical.joints[1].pos - knee).norm(), 1e-12);
}

// The metacarpal row runs on a hand's estimate: inside a sphere (nothing to contain or centre)
// the bases come out as skeleton/metacarpal_row.h lays them, and stay without the option.
TEST(ExtractPipeline, LaysAHandsMetacarpalRowUnlessTurnedOff) {
  const Mesh m = make_icosphere(3);
  const CategoryLayout layout = category_layout(Category::hand);
  Skeleton hand;
  hand.category = "hand";
  for (int j = 0; j < layout.num_joints(); ++j)  // a fan in the xy plane, all within 0.5
    hand.joints.push_back({layout.joint_names[j], layout.parents[j], 0.5 * Vec3(std::sin(0.2 * j), std::cos(0.2 * j) * 0.9, 0.01 * j), true, 1});
  const SkeletonEstimator estimate = [&](const ImageStack&, const SurfaceWinding*, AssemblyTrace*) { return hand; };
  Skeleton laid = hand;
  ASSERT_TRUE(lay_metacarpal_row(laid));
  ExtractOptions o;
  o.mirror_pass = false;
  o.long_axis_turns.clear();
  o.turn_test = false;
  const ExtractResult on = extract_skeleton(m, estimate, o);
  o.metacarpal_row = false;
  const ExtractResult off = extract_skeleton(m, estimate, o);
  for (const char* finger : {"index0", "middle0", "ring0", "pinky0"}) {
    const int j = layout.joint(finger);
    EXPECT_GT((laid.joints[j].pos - hand.joints[j].pos).norm(), 1e-3) << finger;  // the row moves it
    EXPECT_LT((on.canonical.joints[j].pos - laid.joints[j].pos).norm(), 1e-12) << finger;
    EXPECT_LT((off.canonical.joints[j].pos - hand.joints[j].pos).norm(), 1e-12) << finger;
  }
}

}  // namespace
}  // namespace supple
