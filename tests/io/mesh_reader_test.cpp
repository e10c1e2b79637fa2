#include "io/mesh_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>

#include "../test_files.h"
#include "core/errors.h"

namespace supple {
namespace {

using test::TempDir;

std::string binary_stl(int triangles, int declared) {
  std::string s(80, ' ');
  s.resize(84);
  std::memcpy(&s[80], &declared, 4);
  for (int t = 0; t < triangles; ++t) {
    float f[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, float(t)};
    s.append(reinterpret_cast<char*>(f), 48);
    s.append(2, '\0');
  }
  return s;
}

std::string binary_ply(bool truncate) {
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  s.append(reinterpret_cast<const char*>(v), sizeof v);
  for (int f = 0; f < 2; ++f) {
    s += char(3);
    const int idx[3] = {0, 1 + f, 2 + f};
    s.append(reinterpret_cast<const char*>(idx), sizeof idx);
  }
  if (truncate) s.resize(s.size() - 20);
  return s;
}

/// Expects read_mesh to throw an InputError whose message names the file.
void expect_input_error(const std::filesystem::path& p, const std::string& fragment = "") {
  test::expect_input_error([&] { read_mesh(p); }, p.string(), fragment);
}

TEST(MeshReader, ObjQuadsAreTriangulated) {
  TempDir d;
  const auto p = d.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3 4\nf 1 2 5\n");
  const Mesh m = read_mesh(p);
  EXPECT_EQ(m.num_faces(), 3u);
  EXPECT_EQ(m.num_vertices(), 5u);
}

TEST(MeshReader, ReadsEveryFormat) {
  TempDir d;
  const std::vector<std::pair<std::string, std::string>> files = {
      {"a.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"},
      {"b.ply", binary_ply(false)},
      {"c.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"},
      {"d.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
                "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"},
      {"e.stl", binary_stl(2, 2)},
  };
  for (const auto& [name, bytes] : files) {
    const Mesh m = read_mesh(d.write(name, bytes));
    EXPECT_EQ(m.num_faces(), 2u) << name;
    for (const Vec3& v : m.vertices) EXPECT_TRUE(v.allFinite());
  }
}

// A glTF with one triangle, skinned to two joints (root at the origin, child at (0, 1, 0)).
std::string skinned_gltf() {
  // buffer: 3 positions (36 B), 3 ushort indices + pad (8 B), 3 JOINTS_0 u8x4 (12 B),
  // 3 WEIGHTS_0 f32x4 (48 B), 2 inverse bind matrices (128 B)
  std::string buf;
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  buf.append(reinterpret_cast<const char*>(pos), 36);
  const unsigned short idx[4] = {0, 1, 2, 0};
  buf.append(reinterpret_cast<const char*>(idx), 8);
  const unsigned char joints[12] = {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
  buf.append(reinterpret_cast<const char*>(joints), 12);
  const float w[12] = {0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0, 0.5f, 0.5f, 0, 0};
  buf.append(reinterpret_cast<const char*>(w), 48);
  const float ibm[32] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  buf.append(reinterpret_cast<const char*>(ibm), 128);
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (std::size_t i = 0; i < buf.size(); i += 3) {
    unsigned v = (unsigned char)buf[i] << 16;
    if (i + 1 < buf.size()) v |= (unsigned char)buf[i + 1] << 8;
    if (i + 2 < buf.size()) v |= (unsigned char)buf[i + 2];
    enc += b64[(v >> 18) & 63];
    enc += b64[(v >> 12) & 63];
    enc += i + 1 < buf.size() ? b64[(v >> 6) & 63] : '=';
    enc += i + 2 < buf.size() ? b64[v & 63] : '=';
  }
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],
 "nodes":[{"name":"mesh","mesh":0,"skin":0},{"name":"root","children":[2]},{"name":"child","translation":[0,1,0]}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":2,"WEIGHTS_0":3},"indices":1}]}],
 "skins":[{"joints":[1,2],"inverseBindMatrices":4}],
 "buffers":[{"byteLength":)" + std::to_string(buf.size()) + R"(,"uri":"data:application/octet-stream;base64,)" + enc + R"("}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6},
   {"buffer":0,"byteOffset":44,"byteLength":12},{"buffer":0,"byteOffset":56,"byteLength":48},
   {"buffer":0,"byteOffset":104,"byteLength":128}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"},
   {"bufferView":2,"componentType":5121,"count":3,"type":"VEC4"},
   {"bufferView":3,"componentType":5126,"count":3,"type":"VEC4"},
   {"bufferView":4,"componentType":5126,"count":2,"type":"MAT4"}]})";
}

TEST(MeshReader, ValidBinaryPlyThatAssimpMisreadsStillLoads) {
  // a generated, decimated body: 617 vertices, 1256 triangles, every index in range; assimp 5.2
  // rejects it ("mFaces[4]::mIndices[0] is out of range"), Open3D's reader takes over
  const Mesh m = read_mesh(std::filesystem::path(SUPPLE_SOURCE_DIR) / "tests/data/valid_binary_ply_assimp_misreads.ply");
  EXPECT_EQ(m.num_vertices(), 617u);
  EXPECT_EQ(m.num_faces(), 1256u);
  EXPECT_EQ(m.faces[4], (Triangle{3, 7, 8}));
}

TEST(MeshReader, GltfSkinGivesBindPoseJoints) {
  TempDir d;
  const MeshAsset a = read_mesh_asset(d.write("skinned.gltf", skinned_gltf()));
  EXPECT_EQ(a.mesh.num_faces(), 1u);
  ASSERT_TRUE(a.skin.has_value());
  ASSERT_EQ(a.skin->joints.size(), 2u);
  EXPECT_EQ(a.skin->joints[0].name, "root");
  EXPECT_EQ(a.skin->joints[0].parent, -1);
  EXPECT_EQ(a.skin->joints[1].name, "child");
  EXPECT_EQ(a.skin->joints[1].parent, 0);
  EXPECT_NEAR((a.skin->joints[1].pos - Vec3(0, 1, 0)).norm(), 0, 1e-6);
}

TEST(MeshReader, UnskinnedFileHasNoSkin) {
  TempDir d;
  EXPECT_FALSE(read_mesh_asset(d.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")).skin.has_value());
}

TEST(MeshReader, AcceptsMessyMeshes) {
  TempDir d;
  // degenerate, duplicate, flipped faces; a non-manifold edge shared by three faces; two components
  const auto p = d.write("messy.obj",
                         "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nv 5 5 5\nv 6 5 5\nv 5 6 5\n"
                         "f 1 2 3\nf 1 2 3\nf 3 2 1\nf 1 1 2\nf 1 2 4\nf 1 2 5\nf 6 7 8\n");
  EXPECT_EQ(read_mesh(p).num_faces(), 7u);
}

TEST(MeshReader, BrokenFilesGiveInputErrors) {
  TempDir d;
  expect_input_error(d.path() / "missing.obj", "no such file");
  expect_input_error(d.write("empty.obj", ""), "empty file");
  expect_input_error(d.write("garbage.ply", std::string("\x01\x02\xff\xfe garbage \x00\x13", 16)));
  expect_input_error(d.write("trunc.ply", binary_ply(true)));
  expect_input_error(d.write("trunc.stl", binary_stl(1, 40)));
  expect_input_error(d.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "non-finite");
  expect_input_error(d.write("inf.off", "OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n"));
  expect_input_error(d.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
  expect_input_error(d.write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  expect_input_error(d.write("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  expect_input_error(d.path(), "not a regular file");
}

TEST(MeshReader, LimitsAreEnforced) {
  TempDir d;
  const auto p = d.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  MeshReadLimits lim;
  lim.max_vertices = 2;
  EXPECT_THROW(read_mesh(p, lim), InputError);
  lim = {};
  lim.max_file_bytes = 4;
  EXPECT_THROW(read_mesh(p, lim), InputError);
}

// Fuzzing finding: assimp read out of bounds on a binary PLY whose vertex element is empty and
// has no coordinates; PLY meshes now need x, y, z and faces before assimp sees them.
TEST(MeshReader, PlyWithoutCoordinatesOrFacesIsRefused) {
  expect_input_error(std::filesystem::path(SUPPLE_SOURCE_DIR) / "tests/data/ply_no_vertices_no_faces.ply",
                     "lack x, y or z");
  TempDir d;
  expect_input_error(d.write("points.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                           "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
                     "3 vertices and 0 faces: no surface");
}

}  // namespace
}  // namespace supple
