#include "geometry/winding_number.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"

namespace supple {
namespace {

/// The exact generalized winding number: each triangle's signed solid angle (Van Oosterom and
/// Strackee) over 4 pi, by brute force.
double exact_winding(const Mesh& m, const Vec3& p) {
  double w = 0;
  for (std::size_t f = 0; f < m.num_faces(); ++f) {
    const auto c = m.corners(f);
    const Vec3 a = c[0] - p, b = c[1] - p, d = c[2] - p;
    const double la = a.norm(), lb = b.norm(), ld = d.norm();
    const double num = a.dot(b.cross(d));
    const double den = la * lb * ld + a.dot(b) * ld + b.dot(d) * la + d.dot(a) * lb;
    w += 2 * std::atan2(num, den);
  }
  return w / (4 * M_PI);
}

TEST(SurfaceWinding, OneInsideASphereZeroOutsideMinusOneFlippedAndTheNearestSample) {
  const Mesh sphere = make_icosphere(3, Vec3(0.1, -0.2, 0.3), 0.5);
  const SurfaceWinding w(sphere);
  for (const Vec3& p : {Vec3(0.1, -0.2, 0.3), Vec3(0.4, -0.2, 0.3), Vec3(0.1, 0.05, 0.1)}) EXPECT_NEAR(w(p), 1.0, 0.03) << p.transpose();
  for (const Vec3& p : {Vec3(1.2, 0, 0), Vec3(0.1, -0.2, -0.5), Vec3(-3, 2, 1)}) EXPECT_NEAR(w(p), 0.0, 0.03) << p.transpose();
  // the nearest sample: 0.2 from a point 0.3 from the centre, within a sample spacing
  const double spacing = std::sqrt(M_PI / 4096);  // area pi r^2 * 4 / samples, r = 0.5
  EXPECT_NEAR(w.query(Vec3(0.4, -0.2, 0.3)).nearest, 0.2, spacing);
  Mesh flipped = sphere;
  for (Triangle& t : flipped.faces) std::swap(t[1], t[2]);
  EXPECT_NEAR(SurfaceWinding(flipped)(Vec3(0.1, -0.2, 0.3)), -1.0, 0.03);
}

// An open hemisphere: its centre sees half the sphere, w = 1/2 exactly.
TEST(SurfaceWinding, HalfAtTheCentreOfAnOpenHemisphere) {
  const Mesh sphere = make_icosphere(4);
  std::vector<Triangle> upper;
  for (std::size_t f = 0; f < sphere.num_faces(); ++f) {
    const auto c = sphere.corners(f);
    if ((c[0] + c[1] + c[2]).z() > 0) upper.push_back(sphere.faces[f]);
  }
  const Mesh cap = compact_mesh(sphere.vertices, upper);
  EXPECT_NEAR(SurfaceWinding(cap)(Vec3::Zero()), 0.5, 0.03);
}

// A thin limb: inside a tube of radius 0.04 (a tenth of its length), about 1, and 0 beside it;
// and the sampled value agrees with the exact one over random points that lie at least two
// sample spacings from the surface.
TEST(SurfaceWinding, ThinTubeAndAgreementWithTheExactSum) {
  CylinderOptions o;
  o.radius = 0.04;
  o.base = Vec3(0, 0, -0.2);
  o.axis = Vec3(0, 0, 0.4);
  Mesh m = make_cylinder(o);
  append_mesh(m, make_icosphere(3, Vec3(0.3, 0, 0), 0.15));
  const SurfaceWinding w(m);
  EXPECT_NEAR(w(Vec3(0, 0, 0.05)), 1.0, 0.1);
  EXPECT_NEAR(w(Vec3(0.1, 0, 0.05)), 0.0, 0.1);
  Random rng(7);
  int compared = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(rng.uniform(-0.3, 0.6), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
    const double r_tube = std::hypot(p.x(), p.y()), r_ball = (p - Vec3(0.3, 0, 0)).norm();
    const bool near_tube = std::abs(r_tube - 0.04) < 0.02 && std::abs(p.z()) < 0.22;
    const bool near_ball = std::abs(r_ball - 0.15) < 0.02;
    if (near_tube || near_ball || (std::abs(std::abs(p.z()) - 0.2) < 0.02 && r_tube < 0.06)) continue;
    EXPECT_NEAR(w(p), exact_winding(m, p), 0.1) << p.transpose();
    ++compared;
  }
  EXPECT_GT(compared, 300);
}

TEST(SurfaceWinding, RejectsAMeshWithoutArea) {
  Mesh flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.faces = {Triangle{0, 1, 2}};
  EXPECT_THROW(SurfaceWinding{flat}, InvalidArgument);
}

}  // namespace
}  // namespace supple
