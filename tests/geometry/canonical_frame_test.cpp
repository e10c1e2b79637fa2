#include "geometry/canonical_frame.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"
#include "../test_geometry.h"
#include "../test_meshes.h"

namespace supple {
namespace {

using test::skewed_blob;

TEST(CanonicalFrame, LambdaIsTheRotationOfEquation5) {
  const Mat3 L = lambda_matrix();
  EXPECT_NEAR((L * L.transpose() - Mat3::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(L.determinant(), 1, 1e-12);
  EXPECT_NEAR((L * Vec3::UnitX() - Vec3::Ones() / std::sqrt(3.0)).norm(), 0, 1e-12);
}

TEST(CanonicalFrame, InvariantToRigidMotionAndScale) {
  const Mesh m = skewed_blob();
  const Mesh c0 = to_canonical(m, estimate_canonical_frame(m));
  Random rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 R = test::random_rotation(rng);
    const Vec3 t(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50));
    const double s = rng.uniform(0.01, 100);
    Mesh moved = m;
    for (Vec3& v : moved.vertices) v = s * (R * v) + t;
    const Mesh c1 = to_canonical(moved, estimate_canonical_frame(moved));
    double worst = 0;
    for (std::size_t k = 0; k < m.num_vertices(); ++k) worst = std::max(worst, (c0.vertices[k] - c1.vertices[k]).norm());
    EXPECT_LT(worst, 1e-5) << "trial " << trial;
  }
}

// The mirror image of the input (reflected along any principal axis, then moved) has the
// mirror image of the canonical vertices: the frame the networks see for a mirrored shape.
TEST(CanonicalFrame, MirroredInputGivesTheMirroredCanonicalShape) {
  const Mesh m = skewed_blob();
  const CanonicalFrame f = estimate_canonical_frame(m);
  const Mesh c0 = to_canonical(m, f);
  EXPECT_NEAR(f.mirror_normal().norm(), 1, 1e-12);
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 a = f.axes.col(axis);
    Mesh mirrored = m;
    for (Vec3& v : mirrored.vertices) v = v - 2 * (v - f.center).dot(a) * a + Vec3(3, -1, 2);
    const Mesh c1 = to_canonical(mirrored, estimate_canonical_frame(mirrored));
    double worst = 0;
    for (std::size_t k = 0; k < m.num_vertices(); ++k)
      worst = std::max(worst, (c1.vertices[k] - f.mirror_reflection() * c0.vertices[k]).norm());
    EXPECT_LT(worst, 1e-5) << "axis " << axis;
  }
}

// The half turn is the frame with the first and third axes' signs flipped (what the sign rule
// would give if those third moments pointed the other way).
TEST(CanonicalFrame, HalfTurnIsTheFrameWithTheFirstAndThirdAxesFlipped) {
  const Mesh m = skewed_blob();
  const CanonicalFrame f = estimate_canonical_frame(m);
  CanonicalFrame flipped = f;
  flipped.axes.col(0) *= -1;
  flipped.axes.col(2) *= -1;
  const Mat3 T = f.half_turn(), M = f.mirror_reflection();
  EXPECT_NEAR((T * T - Mat3::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR((T * T.transpose() - Mat3::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(T.determinant(), 1, 1e-12);
  EXPECT_NEAR((M * M - Mat3::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR((T * M - M * T).norm(), 0, 1e-12);  // the turned shape's mirror image is the mirror's turn
  double worst_turn = 0, moved = 0;
  for (const Vec3& v : m.vertices) {
    const Vec3 q = f.to_canonical(v);
    worst_turn = std::max(worst_turn, (T * q - flipped.to_canonical(v)).norm());
    moved = std::max(moved, (T * q - q).norm());
  }
  EXPECT_LT(worst_turn, 1e-12);
  EXPECT_GT(moved, 0.5);
}

// A turn about the long axis keeps the canonical first axis and turns the second by its angle.
TEST(CanonicalFrame, LongAxisTurnTurnsAboutTheFirstAxis) {
  const CanonicalFrame f = estimate_canonical_frame(skewed_blob());
  const Vec3 first = f.rotation() * f.axes.col(0), second = f.rotation() * f.axes.col(1);
  EXPECT_NEAR((first - Vec3(1, 1, 1).normalized()).norm(), 0, 1e-12);  // the lambda alignment
  const double angle = 0.3;
  const Mat3 R = f.long_axis_turn(angle);
  EXPECT_NEAR((R * R.transpose() - Mat3::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  EXPECT_NEAR((R * first - first).norm(), 0, 1e-12);
  EXPECT_NEAR((R * second).dot(second), std::cos(angle), 1e-12);
  EXPECT_NEAR((R * second).dot(first.cross(second)), std::sin(angle), 1e-12);  // right-handed
  EXPECT_NEAR((f.long_axis_turn(-angle) * R - Mat3::Identity()).norm(), 0, 1e-12);
}

TEST(CanonicalFrame, PointCloudFramesAreInvariantToo) {
  const std::vector<Vec3> pts = skewed_blob().vertices;
  const CanonicalFrame f0 = estimate_canonical_frame(pts);
  Random rng(7);
  const Mat3 R = test::random_rotation(rng);
  std::vector<Vec3> moved;
  for (const Vec3& p : pts) moved.push_back(3.5 * (R * p) + Vec3(1, -2, 7));
  const CanonicalFrame f1 = estimate_canonical_frame(moved);
  double worst = 0, outside = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    worst = std::max(worst, (f0.to_canonical(pts[k]) - f1.to_canonical(moved[k])).norm());
    outside = std::max(outside, f1.to_canonical(moved[k]).norm() - 1 / 1.1);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LE(outside, 1e-12);
  EXPECT_THROW(estimate_canonical_frame(std::vector<Vec3>(3, Vec3::Zero())), InvalidArgument);
}

TEST(CanonicalFrame, CanonicalMeshFitsInsideTheShrunkBall) {
  const Mesh m = skewed_blob();
  for (double eps : {0.0, 0.1, 0.3}) {
    CanonicalOptions o;
    o.epsilon = eps;
    const CanonicalFrame f = estimate_canonical_frame(m, o);
    const Mesh c = to_canonical(m, f);
    double rmax = 0;
    for (const Vec3& v : c.vertices) rmax = std::max(rmax, v.norm());
    EXPECT_LE(rmax, 1 / (1 + eps) + 1e-12);
    EXPECT_NEAR(rmax, 1 / (1 + eps), 1e-9);  // s is the largest vertex distance
  }
}

TEST(CanonicalFrame, AxesFollowTheSignRuleAndRoundTrip) {
  const Mesh m = skewed_blob();
  const CanonicalFrame f = estimate_canonical_frame(m);
  EXPECT_NEAR(f.axes.determinant(), 1, 1e-9);
  // the first axis is the long one (x, stretched by 2 and skewed toward +x)
  EXPECT_GT(f.axes.col(0).x(), 0.99);
  const Vec3 p(0.3, -2.0, 7.0);
  EXPECT_NEAR((f.to_input(f.to_canonical(p)) - p).norm(), 0, 1e-12);
  CanonicalOptions none;
  none.alignment = Alignment::none;
  EXPECT_TRUE(estimate_canonical_frame(m, none).rotation().isIdentity(0));
}

TEST(CanonicalFrame, RejectsMeshesWithoutArea) {
  Mesh m;
  EXPECT_THROW(estimate_canonical_frame(m), InvalidArgument);
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  m.faces = {{0, 1, 2}};
  EXPECT_THROW(estimate_canonical_frame(m), InvalidArgument);
}

}  // namespace
}  // namespace supple
