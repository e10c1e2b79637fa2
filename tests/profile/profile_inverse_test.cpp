#include "profile/profile_inverse.h"

#include <gtest/gtest.h>

#include "geometry/canonical_frame.h"
#include "geometry/primitive_shapes.h"
#include "geometry/triangle_distance.h"
#include "profile/spherical_profile.h"

namespace supple {
namespace {

TEST(ProfileInverse, RecoveredPointsLieOnTheInputSurface) {
  // a closed, bumpy, off-centre, rotated mesh in arbitrary input coordinates
  Mesh m = make_uv_sphere(16, 30, 3.0, 0.2);
  append_mesh(m, make_icosphere(2, Vec3(4, 1, -1), 0.8));  // a second component
  for (Vec3& v : m.vertices) v = Vec3(1.5 * v.x() + 10, v.y() - 3, 0.7 * v.z() + 2 * v.x());
  const CanonicalFrame frame = estimate_canonical_frame(m);
  ProfileOptions o;
  o.rows = o.cols = 48;
  const ImageStack p = convert_to_profile(to_canonical(m, frame), o);
  for (ProfileChannel c : {ProfileChannel::ray, ProfileChannel::longitude, ProfileChannel::latitude}) {
    const auto pts = profile_points(p, c);
    ASSERT_GT(pts.size(), 200u) << channel_name(c);
    double worst = 0;
    for (std::size_t k = 0; k < pts.size(); k += 3)
      worst = std::max(worst, distance_to_mesh_brute_force(frame.to_input(pts[k]), m));
    EXPECT_LT(worst / frame.radius, 1e-5) << channel_name(c);
  }
  EXPECT_EQ(profile_points(p).size(), profile_points(p, ProfileChannel::ray).size() +
                                          profile_points(p, ProfileChannel::longitude).size() +
                                          profile_points(p, ProfileChannel::latitude).size());
}

TEST(ProfileInverse, EmptyImageGivesNoPoints) {
  EXPECT_TRUE(profile_points(ImageStack(3, 8, 8)).empty());
}

}  // namespace
}  // namespace supple
