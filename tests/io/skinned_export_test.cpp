#include "io/skinned_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <map>
#include <sstream>

#include "../test_files.h"
#include "core/errors.h"
#include "geometry/primitive_shapes.h"
#include "io/mesh_reader.h"

namespace supple {
namespace {

using test::TempDir;

/// A bent three-bone chain inside a capped cylinder with a side branch.
struct Rigged {
  Mesh mesh;
  Skeleton skeleton;
  SkinWeights weights;
};

Rigged rigged() {
  Rigged r;
  CylinderOptions c;
  c.base = Vec3(0, 0, -1), c.axis = Vec3(0, 0, 2), c.radius = 0.25, c.segments = 24, c.stacks = 12;
  r.mesh = make_cylinder(c);
  r.skeleton.joints = {{"hips", -1, Vec3(0, 0, -0.8), true, 1},
                       {"spine", 0, Vec3(0.02, 0, -0.1), true, 1},
                       {"head", 1, Vec3(0, 0.03, 0.8), true, 1},
                       {"tail", 0, Vec3(0, -0.1, -0.95), true, 1}};
  r.weights = compute_skin_weights(r.mesh, r.skeleton);
  return r;
}

TEST(SkinnedExport, GlbRoundTripsThroughTheMeshReader) {
  const Rigged r = rigged();
  TempDir dir;
  const auto path = dir.write("rig.glb", encode_skinned_glb(r.mesh, r.skeleton, r.weights));
  const MeshAsset a = read_mesh_asset(path);
  EXPECT_EQ(a.mesh.num_faces(), r.mesh.num_faces());
  ASSERT_TRUE(a.skin.has_value());
  ASSERT_EQ(a.skin->joints.size(), r.skeleton.joints.size());
  std::map<std::string, const Joint*> by_name;
  for (const Joint& j : a.skin->joints) by_name[j.name] = &j;
  for (const Joint& want : r.skeleton.joints) {
    ASSERT_TRUE(by_name.count(want.name)) << want.name;
    const Joint& got = *by_name[want.name];
    EXPECT_LT((got.pos - want.pos).norm(), 1e-6) << want.name;
    const std::string parent = got.parent < 0 ? "" : a.skin->joints[got.parent].name;
    EXPECT_EQ(parent, want.parent < 0 ? "" : r.skeleton.joints[want.parent].name) << want.name;
  }
}

TEST(SkinnedExport, GlbHeaderAndChunksAreWellFormed) {
  const Rigged r = rigged();
  const std::string glb = encode_skinned_glb(r.mesh, r.skeleton, r.weights);
  ASSERT_GT(glb.size(), 28u);
  std::uint32_t header[5];
  std::memcpy(header, glb.data(), sizeof header);
  EXPECT_EQ(header[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], glb.size());
  EXPECT_EQ(header[4], 0x4E4F534Au);  // "JSON"
  const std::string json = glb.substr(20, header[3]);
  EXPECT_NE(json.find("\"JOINTS_0\""), std::string::npos);
  EXPECT_NE(json.find("\"WEIGHTS_0\""), std::string::npos);
  EXPECT_NE(json.find("\"inverseBindMatrices\""), std::string::npos);
}

/// Joint positions accumulated from a BVH's OFFSET lines.
std::map<std::string, Vec3> bvh_positions(const std::string& text, int* channels) {
  std::istringstream in(text);
  std::map<std::string, Vec3> out;
  std::vector<Vec3> stack;
  std::vector<std::string> names;
  std::string word, pending;
  *channels = 0;
  while (in >> word) {
    if (word == "ROOT" || word == "JOINT") in >> pending;
    else if (word == "End") in >> word, pending = "";
    else if (word == "{") stack.push_back(stack.empty() ? Vec3::Zero() : stack.back()), names.push_back(pending);
    else if (word == "}") stack.pop_back(), names.pop_back();
    else if (word == "OFFSET") {
      Vec3 o;
      in >> o.x() >> o.y() >> o.z();
      stack.back() += o;
      if (!names.back().empty()) out[names.back()] = stack.back();
    } else if (word == "CHANNELS") {
      int n;
      in >> n;
      *channels += n;
    } else if (word == "MOTION") break;
  }
  return out;
}

TEST(SkinnedExport, BvhOffsetsRebuildTheJointPositions) {
  const Rigged r = rigged();
  const std::string bvh = encode_bvh(r.skeleton);
  int channels = 0;
  const auto pos = bvh_positions(bvh, &channels);
  ASSERT_EQ(pos.size(), r.skeleton.joints.size());
  for (const Joint& j : r.skeleton.joints) EXPECT_LT((pos.at(j.name) - j.pos).norm(), 1e-7) << j.name;
  EXPECT_EQ(channels, 6 + 3 * 3);
  // the single frame has one value per channel
  const std::string frame = bvh.substr(bvh.find("Frame Time:"));
  std::istringstream f(frame.substr(frame.find('\n') + 1));
  int values = 0;
  double x;
  while (f >> x) ++values;
  EXPECT_EQ(values, channels);
}

TEST(SkinnedExport, RignetTextHasOneSkinLinePerVertex) {
  const Rigged r = rigged();
  const std::string rig = encode_rignet_rig(r.skeleton, &r.weights);
  std::istringstream in(rig);
  std::string line;
  std::size_t skins = 0, joints = 0, hier = 0, roots = 0;
  while (std::getline(in, line)) {
    skins += line.rfind("skin ", 0) == 0;
    joints += line.rfind("joints ", 0) == 0;
    hier += line.rfind("hier ", 0) == 0;
    roots += line.rfind("root ", 0) == 0;
  }
  EXPECT_EQ(skins, r.mesh.num_vertices());
  EXPECT_EQ(joints, 4u);
  EXPECT_EQ(hier, 3u);
  EXPECT_EQ(roots, 1u);
}

TEST(SkinnedExport, RejectsSkeletonsItCannotWrite) {
  Rigged r = rigged();
  Skeleton twice = r.skeleton;
  twice.joints[2].name = "spine";
  EXPECT_THROW(encode_bvh(twice), InvalidArgument);
  Skeleton cycle = r.skeleton;
  cycle.joints[1].parent = 2;
  EXPECT_THROW(encode_skinned_glb(r.mesh, cycle, r.weights), InvalidArgument);
  Skeleton two_roots = r.skeleton;
  two_roots.joints[3].parent = -1;
  EXPECT_THROW(encode_rignet_rig(two_roots), InvalidArgument);
  SkinWeights short_weights = r.weights;
  short_weights.joints.pop_back();
  EXPECT_THROW(encode_skinned_glb(r.mesh, r.skeleton, short_weights), InvalidArgument);
  EXPECT_THROW(encode_bvh(Skeleton{}), InvalidArgument);
}

}  // namespace
}  // namespace supple
