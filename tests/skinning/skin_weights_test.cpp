#include "skinning/skin_weights.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "geometry/primitive_shapes.h"

namespace supple {
namespace {

Skeleton chain(const std::vector<Vec3>& points) {
  Skeleton s;
  for (std::size_t k = 0; k < points.size(); ++k) s.joints.push_back({"j" + std::to_string(k), int(k) - 1, points[k], true, 1});
  return s;
}

void expect_valid(const SkinWeights& w, std::size_t vertices, int joints) {
  ASSERT_EQ(w.joints.size(), vertices);
  ASSERT_EQ(w.weights.size(), vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    float sum = 0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(w.weights[v][i], 0.0f);
      EXPECT_GE(w.joints[v][i], 0);
      EXPECT_LT(w.joints[v][i], joints);
      if (i) {
        EXPECT_LE(w.weights[v][i], w.weights[v][i - 1] + 1e-6f);  // largest first, up to rounding
      }
      sum += w.weights[v][i];
    }
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
}

/// Weight of joint j at vertex v.
float weight_of(const SkinWeights& w, std::size_t v, int j) {
  for (int i = 0; i < 4; ++i)
    if (w.joints[v][i] == j && w.weights[v][i] > 0) return w.weights[v][i];
  return 0;
}

TEST(SkinWeights, ChainAlongACylinderBindsEachPartToItsBone) {
  CylinderOptions c;
  c.base = Vec3(0, 0, -1), c.axis = Vec3(0, 0, 2), c.radius = 0.2;
  const Mesh m = make_cylinder(c);
  const Skeleton s = chain({{0, 0, -0.9}, {0, 0, 0}, {0, 0, 0.9}});
  const SkinWeights w = compute_skin_weights(m, s);
  expect_valid(w, m.num_vertices(), 3);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double z = m.vertices[v].z();
    if (z < -0.4) {
      EXPECT_GT(weight_of(w, v, 0), 0.8f) << z;  // bone 0 -> 1
    } else if (z > 0.2 && z < 0.7) {
      EXPECT_GT(weight_of(w, v, 1), 0.8f) << z;  // bone 1 -> 2
    } else if (z > 0.99) {
      EXPECT_GT(weight_of(w, v, 2), 0.5f) << z;  // the leaf's bone beyond joint 2
    }
  }
}

TEST(SkinWeights, DistancesRunThroughTheShapeNotAcrossGaps) {
  // a thick left column (bone at x = -0.45) and a thin right one (bone at x = 0.15), 0.1 apart,
  // joined at the bottom: the left column's inner face is nearer the right bone in space
  Mesh m;
  CylinderOptions l, r, bar;
  l.base = Vec3(-0.45, 0, -1), l.axis = Vec3(0, 0, 2), l.radius = 0.4;
  r.base = Vec3(0.15, 0, -1), r.axis = Vec3(0, 0, 2), r.radius = 0.1;
  bar.base = Vec3(-0.45, 0, -1), bar.axis = Vec3(0.6, 0, 0), bar.radius = 0.1;
  append_mesh(m, make_cylinder(l));
  append_mesh(m, make_cylinder(r));
  append_mesh(m, make_cylinder(bar));
  Skeleton s;
  s.joints = {{"root", -1, Vec3(-0.15, 0, -1), true, 1}, {"left", 0, Vec3(-0.45, 0, -0.7), true, 1},
              {"left_tip", 1, Vec3(-0.45, 0, 0.95), true, 1}, {"right", 0, Vec3(0.15, 0, -0.7), true, 1},
              {"right_tip", 3, Vec3(0.15, 0, 0.95), true, 1}};
  const SkinWeights w = compute_skin_weights(m, s);
  expect_valid(w, m.num_vertices(), 5);
  int checked = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.vertices[v];
    if (p.x() < -0.06 || p.x() > -0.04 || p.z() < 0 || p.z() > 0.6) continue;  // the left column's inner face
    ASSERT_GT(std::abs(p.x() - -0.45), std::abs(p.x() - 0.15));  // the set-up: Euclidean would pick the right bone
    EXPECT_GT(weight_of(w, v, 1) + weight_of(w, v, 2), 0.9f) << p.transpose();  // the left column's bones
    EXPECT_LT(weight_of(w, v, 3) + weight_of(w, v, 4), 0.02f) << p.transpose();

    ++checked;
  }
  EXPECT_GT(checked, 3);
}

TEST(SkinWeights, HolesAndLooseComponentsStillGetValidWeights) {
  CylinderOptions c;
  c.base = Vec3(0, 0, -1), c.axis = Vec3(0, 0, 2), c.radius = 0.2;
  Mesh m = make_cylinder(c);
  std::vector<Triangle> kept;
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    if (f % 5) kept.push_back(m.faces[f]);  // a fifth of the faces gone
  m.faces = kept;
  append_mesh(m, make_icosphere(1, Vec3(3, 0, 0.8), 0.1));  // far from everything
  const Skeleton s = chain({{0, 0, -0.9}, {0, 0, 0}, {0, 0, 0.9}});
  const SkinWeights w = compute_skin_weights(m, s);
  expect_valid(w, m.num_vertices(), 3);
  // the loose sphere follows the nearest bone in space: joint 2's (0.9 -> 1.35 along z)
  EXPECT_GT(weight_of(w, m.num_vertices() - 1, 2), 0.3f);
}

TEST(SkinWeights, DeterministicAndChecksItsArguments) {
  const Mesh m = make_icosphere(2);
  const Skeleton s = chain({{0, 0, -0.5}, {0, 0, 0.5}});
  const SkinWeights a = compute_skin_weights(m, s), b = compute_skin_weights(m, s);
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_THROW(compute_skin_weights(m, Skeleton{}), InvalidArgument);
  SkinOptions o;
  o.max_influences = 5;
  EXPECT_THROW(compute_skin_weights(m, s, o), InvalidArgument);
}

}  // namespace
}  // namespace supple
