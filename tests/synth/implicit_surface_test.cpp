#include "synth/implicit_surface.h"

#include <gtest/gtest.h>

#include <map>

namespace supple {
namespace {

double signed_volume(const Mesh& m) {
  double v = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    v += c[0].dot(c[1].cross(c[2])) / 6.0;
  }
  return v;
}

TEST(ImplicitSurface, SphereIsClosedOutwardAndOnTheRadius) {
  ImplicitPrimitive s;
  s.a = s.b = Vec3(0.1, -0.2, 0.3);
  s.ra = s.rb = 0.5;
  ImplicitSurfaceOptions o;
  o.voxel = 0.02;
  const Mesh m = mesh_implicit_surface({s}, o);
  ASSERT_GT(m.num_faces(), 1000u);
  for (const Vec3& v : m.vertices) EXPECT_NEAR((v - s.a).norm(), 0.5, 0.01);
  std::map<std::pair<int, int>, int> edges;
  for (const Triangle& t : m.faces)
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [e, n] : edges) EXPECT_EQ(n, 2);
  EXPECT_NEAR(signed_volume(m), 4.0 / 3.0 * M_PI * 0.125, 0.01);  // positive: outward orientation
}

TEST(ImplicitSurface, SmoothUnionFillsTheJunction) {
  ImplicitPrimitive a, b;
  a.a = Vec3(0, 0, 0), a.b = Vec3(1, 0, 0), a.ra = a.rb = 0.1;
  b.a = Vec3(0, 0, 0), b.b = Vec3(0, 1, 0), b.ra = b.rb = 0.1;
  // in the corner between the capsules, the blended field is lower than the plain minimum
  const Vec3 p(0.12, 0.12, 0);
  EXPECT_LT(implicit_field({a, b}, 0.1, p), implicit_field({a, b}, 0.0, p) - 1e-3);
  EXPECT_LT(implicit_field({a, b}, 0.1, Vec3(0.5, 0, 0)), 0);
}

}  // namespace
}  // namespace supple
