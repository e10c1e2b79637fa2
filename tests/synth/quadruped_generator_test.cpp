#include "synth/quadruped_generator.h"

#include <gtest/gtest.h>

#include "../test_geometry.h"

namespace supple {
namespace {

TEST(QuadrupedGenerator, EveryJointInsideAndDeterministic) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const GeneratedShape s = generate_quadruped(seed);
    ASSERT_EQ(s.skeleton.joints.size(), 33u);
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

}  // namespace
}  // namespace supple
