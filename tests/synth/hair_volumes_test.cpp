#include "synth/hair_volumes.h"

#include <gtest/gtest.h>

#include <set>

#include "../test_geometry.h"

namespace supple {
namespace {

constexpr std::size_t kShellVertices = 642;  // an icosahedron subdivided three times

/// Six times the enclosed volume of the shells (positive when every face winds outward).
double six_volume(const Mesh& m) {
  double v = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    v += c[0].dot(c[1].cross(c[2]));
  }
  return v;
}

// A head turned and moved off the origin: half-extents 1 (side), 1.4 (up), 1.2 (forward).
HeadFrame tilted_head() {
  HeadFrame h;
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(0.3, 0.2, 1).normalized()).toRotationMatrix();
  h.centre = Vec3(0.5, 17, -2);
  h.up = R * Vec3::UnitY();
  h.forward = R * Vec3::UnitZ();
  h.half = Vec3(1.0, 1.4, 1.2);
  h.fall_room = 5;
  return h;
}

// Over many draws: the crown and both sides of the head lie under the hair, the face never
// does, the shells wind outward, long hair stays within the fall room, and every style (the
// cap alone, with long hair or a ponytail, with two buns) occurs.
TEST(HairVolumes, CapCoversTheCrownNotTheFace) {
  const HeadFrame h = tilted_head();
  const Vec3 side = h.up.cross(h.forward);
  std::set<std::size_t> shells;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Random rng(seed);
    const Mesh hair = hair_volumes(h, rng);
    ASSERT_EQ(hair.num_vertices() % kShellVertices, 0u);
    shells.insert(hair.num_vertices() / kShellVertices);
    EXPECT_GT(six_volume(hair), 0) << seed;
    EXPECT_TRUE(test::inside_by_ray_parity(hair, h.centre + 0.95 * h.half.y() * h.up)) << seed;
    for (double s : {-1.0, 1.0}) EXPECT_TRUE(test::inside_by_ray_parity(hair, h.centre + s * 0.95 * h.half.x() * side)) << seed;
    EXPECT_FALSE(test::inside_by_ray_parity(hair, h.centre + 0.95 * h.half.z() * h.forward)) << seed;
    for (const Vec3& v : hair.vertices) EXPECT_LT((v - h.centre).dot(h.down), h.fall_room + 0.5 * h.half.z()) << seed;
  }
  EXPECT_EQ(shells, (std::set<std::size_t>{1, 2, 3}));
}

TEST(HairVolumes, DeterministicByRandomStream) {
  Random a(5), b(5), c(6);
  const HeadFrame h = tilted_head();
  EXPECT_EQ(hair_volumes(h, a).vertices, hair_volumes(h, b).vertices);
  Random a2(5);
  EXPECT_NE(hair_volumes(h, a2).vertices, hair_volumes(h, c).vertices);
}

}  // namespace
}  // namespace supple
