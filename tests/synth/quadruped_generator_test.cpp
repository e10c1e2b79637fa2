#include "synth/quadruped_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "../test_geometry.h"
#include "drawn_apart.h"

namespace supple {
namespace {

/// Summed lengths of the bones from each named joint to its parent.
double chain_length(const GeneratedShape& s, const CategoryLayout& l, std::initializer_list<const char*> joints) {
  double len = 0;
  for (const char* j : joints) len += (s.skeleton.joints[l.joint(j)].pos - s.skeleton.joints[l.parents[l.joint(j)]].pos).norm();
  return len;
}

/// Distance from a joint to the nearest mesh vertex (how deep under the surface it lies).
double joint_depth(const GeneratedShape& s, const CategoryLayout& l, const char* joint) {
  const Vec3 p = s.skeleton.joints[l.joint(joint)].pos;
  double d = 1e9;
  for (const Vec3& v : s.mesh.vertices) d = std::min(d, (v - p).norm());
  return d;
}

TEST(QuadrupedGenerator, EveryJointInsideAndDeterministic) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const GeneratedShape s = generate_quadruped(seed);
    ASSERT_EQ(s.skeleton.joints.size(), 38u);
    EXPECT_GT(s.mesh.num_vertices(), 3000u);
    EXPECT_LT(s.mesh.num_vertices(), 60000u);
    for (const Joint& j : s.skeleton.joints) EXPECT_TRUE(test::inside_by_ray_parity(s.mesh, j.pos)) << j.name << " seed " << seed;
  }
  EXPECT_EQ(generate_quadruped(9).mesh.vertices, generate_quadruped(9).mesh.vertices);
  EXPECT_NE(generate_quadruped(9).mesh.vertices, generate_quadruped(10).mesh.vertices);
}

TEST(QuadrupedGenerator, RestPoseStandsOnFourPaws) {
  QuadrupedGeneratorOptions o;
  o.pose_strength = 0;
  const GeneratedShape s = generate_quadruped(3, o);
  const CategoryLayout l = category_layout(Category::quadruped);
  double top = s.skeleton.joints[l.joint("spine6")].pos.y();
  for (const char* paw : {"front_left_paw", "front_right_paw", "hind_left_paw", "hind_right_paw"})
    EXPECT_LT(s.skeleton.joints[l.joint(paw)].pos.y(), 0.3 * top) << paw;
  EXPECT_GT(s.skeleton.joints[l.joint("head")].pos.z(), s.skeleton.joints[l.joint("pelvis")].pos.z());
}

// A quarter of the animals stand square, as rigged assets do: every leg within 15 degrees of
// vertical from its upper joint to its paw (walking legs swing up to 35 degrees each).
TEST(QuadrupedGenerator, SomeAnimalsStandSquareLikeRiggedAssets) {
  const CategoryLayout l = category_layout(Category::quadruped);
  const int n = 48;
  int square = 0;
  for (std::uint64_t seed = 1; seed <= std::uint64_t(n); ++seed) {
    const GeneratedShape s = generate_quadruped(seed);
    bool all = true;
    for (const std::string leg : {"front_left", "front_right", "hind_left", "hind_right"}) {
      const Vec3 d = s.skeleton.joints[l.joint(leg + "_paw")].pos - s.skeleton.joints[l.joint(leg + "_upper")].pos;
      all = all && -d.y() > std::cos(15 * M_PI / 180) * d.norm();
    }
    square += all;
  }
  EXPECT_GE(square, n / 6);
  EXPECT_LE(square, n / 2);
}

// Bushy tails come from their own random stream: with bushy_tail_share 0.5 the other animals are
// exactly the plain generator's; a bushy tail is at least as long, and its middle lies deeper
// under the surface (nearest vertex) than the plain tail's, by at least half.
TEST(QuadrupedGenerator, BushyTailsAreDrawnApartLongerAndThicker) {
  const CategoryLayout l = category_layout(Category::quadruped);
  QuadrupedGeneratorOptions bushy;
  bushy.bushy_tail_share = 0.5;
  const auto tail_length = [&](const GeneratedShape& s) {
    return chain_length(s, l, {"tail1", "tail2", "tail3", "tail4", "tail5", "tail6"});
  };
  const auto plain = [](std::uint64_t seed) { return generate_quadruped(seed); };
  const auto brushed = [&](std::uint64_t seed) { return generate_quadruped(seed, bushy); };
  test::expect_drawn_apart(10, plain, brushed, [&](const GeneratedShape& a, const GeneratedShape& b, std::uint64_t seed) {
    EXPECT_GE(tail_length(b), 0.999 * tail_length(a)) << "seed " << seed;
    EXPECT_GT(joint_depth(b, l, "tail3"), 1.5 * joint_depth(a, l, "tail3")) << "seed " << seed;
    for (const Joint& j : b.skeleton.joints) EXPECT_TRUE(test::inside_by_ray_parity(b.mesh, j.pos)) << j.name << " seed " << seed;
  });
}

// Stocky animals come from their own random stream too: with stocky_share 0.5 the others are
// exactly the plain generator's; a stocky animal's legs are shorter (at most 0.85 times, the
// same pose) and lie deeper under the surface, and every joint stays inside.
TEST(QuadrupedGenerator, StockyAnimalsAreDrawnApartShortLeggedAndThick) {
  const CategoryLayout l = category_layout(Category::quadruped);
  QuadrupedGeneratorOptions stocky;
  stocky.stocky_share = 0.5;
  const auto leg_length = [&](const GeneratedShape& s) {
    return chain_length(s, l, {"front_left_lower", "front_left_ankle", "front_left_paw"});
  };
  const auto plain = [](std::uint64_t seed) { return generate_quadruped(seed); };
  const auto stout = [&](std::uint64_t seed) { return generate_quadruped(seed, stocky); };
  test::expect_drawn_apart(10, plain, stout, [&](const GeneratedShape& a, const GeneratedShape& b, std::uint64_t seed) {
    EXPECT_LT(leg_length(b), 0.86 * leg_length(a)) << "seed " << seed;
    EXPECT_GT(joint_depth(b, l, "hind_left_lower"), 1.15 * joint_depth(a, l, "hind_left_lower")) << "seed " << seed;
    for (const Joint& j : b.skeleton.joints) EXPECT_TRUE(test::inside_by_ray_parity(b.mesh, j.pos)) << j.name << " seed " << seed;
  });
}

// Carried tails come from their own random stream too: with tail_carriage_share 0.5 the others
// are exactly the plain generator's; a carried tail turns, from its first bone to its last, about
// the animal's left axis: down by 40-130 degrees (hanging: tail2 and tail3 turn 60-110 down,
// tail4 and tail5 within 10 each way) or up by 90-170 (curled: tail2-tail5 turn 25-40 up each,
// 100-160 in all, with a few degrees aside), both kinds appear, and every joint stays inside.
TEST(QuadrupedGenerator, CarriedTailsAreDrawnApartHangingOrCurledUp) {
  const CategoryLayout l = category_layout(Category::quadruped);
  QuadrupedGeneratorOptions carried;
  carried.tail_carriage_share = 0.5;
  const auto at = [&](const GeneratedShape& s, const char* j) { return s.skeleton.joints[l.joint(j)].pos; };
  const auto plain = [](std::uint64_t seed) { return generate_quadruped(seed); };
  const auto drawn = [&](std::uint64_t seed) { return generate_quadruped(seed, carried); };
  int hanging = 0, curled = 0;
  test::expect_drawn_apart(16, plain, drawn, [&](const GeneratedShape&, const GeneratedShape& b, std::uint64_t seed) {
    const Vec3 first = (at(b, "tail2") - at(b, "tail1")).normalized(), last = (at(b, "tail6") - at(b, "tail5")).normalized();
    const Vec3 left = (at(b, "hind_left_upper") - at(b, "hind_right_upper")).normalized();
    const double turn = std::atan2(first.cross(last).dot(left), first.dot(last)) * 180 / M_PI;
    if (turn < 0) {
      ++hanging;
      EXPECT_GT(turn, -130) << "seed " << seed;
      EXPECT_LT(turn, -40) << "seed " << seed;
    } else {
      ++curled;
      EXPECT_GT(turn, 90) << "seed " << seed;
      EXPECT_LT(turn, 170) << "seed " << seed;
    }
    for (const Joint& j : b.skeleton.joints) EXPECT_TRUE(test::inside_by_ray_parity(b.mesh, j.pos)) << j.name << " seed " << seed;
  });
  EXPECT_GE(hanging, 1);
  EXPECT_GE(curled, 1);
}

// Varied animals come from their own random stream: with varied_share 0.5 the others are exactly
// the plain generator's; a varied animal keeps its pose but its legs' length relative to its
// spine changes by a factor within [1 / kVariedFactor, kVariedFactor] (the leg and body length
// factors; the spine's rise with the torso's radius is a few per mille), and every joint stays
// inside.
TEST(QuadrupedGenerator, VariedAnimalsAreDrawnApartWithinTheirFactors) {
  const CategoryLayout l = category_layout(Category::quadruped);
  QuadrupedGeneratorOptions varied;
  varied.varied_share = 0.5;
  const auto leg_to_spine = [&](const GeneratedShape& s) {
    return chain_length(s, l, {"front_left_lower", "front_left_ankle"}) /
           chain_length(s, l, {"spine1", "spine2", "spine3", "spine4", "spine5", "spine6"});
  };
  const auto plain = [](std::uint64_t seed) { return generate_quadruped(seed); };
  const auto drawn = [&](std::uint64_t seed) { return generate_quadruped(seed, varied); };
  int far = 0;
  test::expect_drawn_apart(10, plain, drawn, [&](const GeneratedShape& a, const GeneratedShape& b, std::uint64_t seed) {
    const double ratio = leg_to_spine(b) / leg_to_spine(a);
    EXPECT_GT(ratio, 0.99 / kVariedFactor) << "seed " << seed;
    EXPECT_LT(ratio, 1.01 * kVariedFactor) << "seed " << seed;
    if (std::abs(std::log(ratio)) > 0.05) ++far;
    for (const Joint& j : b.skeleton.joints) EXPECT_TRUE(test::inside_by_ray_parity(b.mesh, j.pos)) << j.name << " seed " << seed;
  });
  EXPECT_GE(far, 1);
}

}  // namespace
}  // namespace supple
