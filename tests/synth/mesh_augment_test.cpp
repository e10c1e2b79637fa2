#include "synth/mesh_augment.h"

#include <gtest/gtest.h>

#include <map>

#include "core/errors.h"
#include "geometry/primitive_shapes.h"
#include "geometry/surface_sampling.h"

namespace supple {
namespace {

int boundary_edges(const Mesh& m) {
  std::map<std::pair<int, int>, int> e;
  for (const Triangle& t : m.faces)
    for (int k = 0; k < 3; ++k) ++e[std::minmax(t[k], t[(k + 1) % 3])];
  int n = 0;
  for (const auto& [k, c] : e) n += c == 1;
  return n;
}

TEST(MeshAugment, SubdivisionMultipliesFacesByFourAndStaysOnTheSphere) {
  const Mesh m = make_icosphere(2);
  const Mesh s = loop_subdivide(m);
  EXPECT_EQ(s.num_faces(), 4 * m.num_faces());
  EXPECT_EQ(boundary_edges(s), 0);
  for (const Vec3& v : s.vertices) EXPECT_NEAR(v.norm(), 1.0, 0.05);
}

TEST(MeshAugment, HolesReduceAreaAndAddBoundaryEdges) {
  const Mesh m = make_icosphere(4);
  Mesh h = m;
  Skeleton none;
  AugmentOptions o;
  o.holes = 0.1;
  augment_shape(h, none, o, 1);
  EXPECT_NEAR(double(h.num_faces()) / m.num_faces(), 0.9, 0.01);
  EXPECT_LT(surface_area(h), 0.92 * surface_area(m));
  EXPECT_GT(boundary_edges(h), 20);
}

TEST(MeshAugment, NormalOffsetsMoveVerticesAlongNormalsByTheSetAmount) {
  const Mesh m = make_icosphere(3);
  Mesh o = m;
  Skeleton none;
  AugmentOptions opt;
  opt.normal_offset = 0.01;  // of the diagonal, 2 sqrt(3) for the unit sphere's box ~ 3.46
  augment_shape(o, none, opt, 2);
  const double limit = 0.01 * (2 * std::sqrt(3.0)) * 1.001;
  double largest = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const Vec3 d = o.vertices[v] - m.vertices[v];
    EXPECT_NEAR(d.cross(m.vertices[v].normalized()).norm(), 0, 1e-3);  // along the (radial) normal
    largest = std::max(largest, d.norm());
  }
  EXPECT_LE(largest, limit);
  EXPECT_GT(largest, 0.8 * limit);
}

TEST(MeshAugment, DecimationReducesAndExtraComponentsAdd) {
  const Mesh m = make_icosphere(5);
  const Mesh d = decimate_by_clustering(m, 0.1);
  EXPECT_LT(d.num_faces(), m.num_faces() / 4);
  EXPECT_GT(d.num_faces(), 100u);
  Mesh e = make_icosphere(2);
  Skeleton none;
  AugmentOptions o;
  o.extra_components = 3;
  augment_shape(e, none, o, 4);
  EXPECT_EQ(e.num_faces(), make_icosphere(2).num_faces() + 3 * make_icosphere(1).num_faces());
}

TEST(MeshAugment, PartialScanKeepsOneSideAndRigidMovesTheSkeletonToo) {
  const Mesh m = make_icosphere(4);
  Mesh p = m;
  Skeleton s;
  s.joints.push_back({"a", -1, Vec3(0.2, 0, 0), true, 1});
  AugmentOptions o;
  o.partial_scan = true;
  augment_shape(p, s, o, 5);
  EXPECT_NEAR(double(p.num_faces()) / m.num_faces(), 0.5, 0.08);
  Mesh r = m;
  AugmentOptions rigid;
  rigid.rigid = true;
  augment_shape(r, s, rigid, 6);
  // the joint keeps its distance to the centre relative to the radius
  const Vec3 c = (r.vertices[0] + r.vertices[3]) / 2;  // vertices 0 and 3 are antipodal on the icosahedron
  const double radius = (r.vertices[0] - c).norm();
  EXPECT_NEAR((s.joints[0].pos - c).norm() / radius, 0.2, 1e-9);
}

TEST(MeshAugment, ParsesOptionsAndRejectsBadOnes) {
  const AugmentOptions o = parse_augment_options("subdivide=1,holes=0.2,partial_scan");
  EXPECT_EQ(o.subdivide, 1);
  EXPECT_DOUBLE_EQ(o.holes, 0.2);
  EXPECT_TRUE(o.partial_scan);
  EXPECT_FALSE(o.rigid);
  EXPECT_THROW(parse_augment_options("holes=2"), InvalidArgument);
  EXPECT_THROW(parse_augment_options("wings=1"), InvalidArgument);
  EXPECT_THROW(parse_augment_options("holes=abc"), InvalidArgument);
}

}  // namespace
}  // namespace supple
