#include "synth/makehuman_clothes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "../test_files.h"
#include "core/random.h"
#include "synth/human_generator.h"

namespace supple {
namespace {

const std::filesystem::path kMakeHuman = std::filesystem::path(SUPPLE_SOURCE_DIR) / ".." / "shared" / "makehuman";

// A proxy of two triangles over base vertices 0..3, offsets along the axes; scales from the
// pairs (0, 1) in x, (0, 2) in y and (0, 3) in z.
constexpr const char* kProxy =
    "# test\nname square\nobj_file square.obj\nx_scale 0 1 2.0\ny_scale 0 2 1.0\nz_scale 0 3 1.0\nverts 0\n"
    "material none.mhmat\n"
    "0 1 2 0.5 0.25 0.25 0.1 0.0 0.0\n1 2 3 0.2 0.3 0.5 0.0 0.1 0.2\n3\n0 1 3 1.0 0.0 0.0 0.0 0.0 -0.1\n"
    "delete_verts\n1 - 3 5\n";
constexpr const char* kSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

std::vector<Vec3> base() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(2, 0, 0)};
}

TEST(MakeHumanClothes, ReadsAnchorsScalesFacesAndHiddenVertices) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "shoes09");
  dir.write("shoes09/square.mhclo", kProxy);
  dir.write("shoes09/square.obj", kSquare);
  const std::vector<ClothesProxy> c = load_clothes(dir.path(), 6);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].name, "square");
  EXPECT_EQ(c[0].kind, "shoes");
  ASSERT_EQ(c[0].anchors.size(), 4u);
  EXPECT_EQ(c[0].anchors[2].vertex, (std::array<int, 3>{3, 3, 3}));  // a rigid anchor
  EXPECT_EQ(c[0].faces.size(), 2u);                                   // the quad, triangulated
  EXPECT_EQ(c[0].hidden, (std::vector<int>{1, 2, 3, 5}));
  EXPECT_EQ(c[0].scale[0].b, 1);
  EXPECT_DOUBLE_EQ(c[0].scale[0].reference, 2.0);
}

// On the rest shape: the weighted sum plus the offset scaled per axis; moved rigidly, the
// fitted vertices move with it (the offsets turn with their anchors' frames).
TEST(MakeHumanClothes, FitsOnTheRestShapeAndFollowsARigidMotion) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "suit");
  dir.write("suit/square.mhclo", kProxy);
  dir.write("suit/square.obj", kSquare);
  const ClothesProxy p = load_clothes(dir.path(), 6)[0];
  const std::vector<Vec3> rest = base();
  const std::vector<Vec3> at_rest = fit_clothes(p, rest, rest);
  EXPECT_LT((at_rest[0] - Vec3(0.25 + 0.05, 0.25, 0)).norm(), 1e-12);  // x offset 0.1 at scale 1/2
  EXPECT_LT((at_rest[1] - Vec3(0.2, 0.3 + 0.1, 0.5 + 0.2)).norm(), 1e-12);
  EXPECT_LT((at_rest[2] - rest[3]).norm(), 1e-12);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 t(0.3, -1, 2);
  std::vector<Vec3> moved;
  for (const Vec3& v : rest) moved.push_back(R * v + t);
  const std::vector<Vec3> fitted = fit_clothes(p, rest, moved);
  for (std::size_t k = 0; k < fitted.size(); ++k) EXPECT_LT((fitted[k] - (R * at_rest[k] + t)).norm(), 1e-12) << k;
}

TEST(MakeHumanClothes, RejectsBrokenFiles) {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "suit");
  const auto load = [&] { load_clothes(dir.path(), 6); };
  const std::string good = kProxy;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  dir.write("suit/square.obj", kSquare);
  dir.write("suit/square.mhclo", with("1 2 3 0.2", "1 2 9 0.2"));
  test::expect_input_error(load, "square.mhclo", "out of range");
  dir.write("suit/square.mhclo", with("1 2 3 0.2 0.3 0.5 0.0 0.1 0.2", "1 2 3 0.2"));
  test::expect_input_error(load, "square.mhclo", "1 or 9 numbers");
  dir.write("suit/square.mhclo", with("1 - 3 5", "1 - 3 x"));
  test::expect_input_error(load, "square.mhclo", "bad vertex index");
  dir.write("suit/square.mhclo", with("x_scale 0 1 2.0", "x_scale 0 1 0"));
  test::expect_input_error(load, "square.mhclo", "bad x_scale");
  dir.write("suit/square.mhclo", with("obj_file square.obj\n", ""));
  test::expect_input_error(load, "square.mhclo", "no obj_file");
  dir.write("suit/square.mhclo", good);
  dir.write("suit/square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
  test::expect_input_error(load, "square.obj", "its .mhclo fits 4");
  dir.write("suit/square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 9\n");
  test::expect_input_error(load, "square.obj");
  std::filesystem::remove(dir.path() / "suit" / "square.obj");
  test::expect_input_error(load, "square.obj", "cannot read");
  std::filesystem::remove(dir.path() / "suit" / "square.mhclo");
  test::expect_input_error(load, dir.path().string(), "no .mhclo files");
  test::expect_input_error([&] { load_clothes(dir.path() / "none", 6); }, "none", "not found");
}

// The shared clothes all load; a clothed body has more than the body's surface, the same
// skeleton as the unclothed body of its seed, and the same seed gives the same mesh.
TEST(MakeHumanClothes, ClothedBodiesKeepTheirSkeleton) {
  if (!std::filesystem::exists(kMakeHuman / "base.obj")) GTEST_SKIP() << "../shared/makehuman not present";
  static const MakeHumanModel model = MakeHumanModel::load(kMakeHuman);
  const std::vector<ClothesProxy> all = load_clothes(kMakeHuman / "clothes", model.num_vertices());
  EXPECT_GE(all.size(), 19u);
  HumanGeneratorOptions dressed;
  dressed.clothed_share = 1;
  const HumanGenerator plain(model), clothed(model, dressed);
  for (std::uint64_t seed : {3u, 4u}) {
    const GeneratedShape a = plain.body(seed), b = clothed.body(seed), c = clothed.body(seed);
    ASSERT_EQ(a.skeleton.joints.size(), b.skeleton.joints.size());
    for (std::size_t j = 0; j < a.skeleton.joints.size(); ++j)
      EXPECT_EQ(a.skeleton.joints[j].pos, b.skeleton.joints[j].pos);
    EXPECT_NE(a.mesh.num_faces(), b.mesh.num_faces()) << seed;
    EXPECT_EQ(b.mesh.vertices, c.mesh.vertices);
  }
}

}  // namespace
}  // namespace supple
