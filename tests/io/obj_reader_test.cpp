#include "io/obj_reader.h"

#include <gtest/gtest.h>

#include "../test_files.h"
#include "core/errors.h"

namespace supple {
namespace {

using test::TempDir;

void expect_error(const std::filesystem::path& p, const std::string& fragment) {
  test::expect_input_error([&] { read_obj_mesh(p, {}); }, p.string(), fragment);
}

TEST(ObjReader, PolygonsGroupsAndIndexStyles) {
  TempDir d;
  // a pentagon (3 triangles), a quad in another group with v/vt/vn indices, a relative-index
  // triangle, and a line and a point that carry no surface
  const auto p = d.write("mixed.obj",
                         "# comment\nv 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nvt 0 0\nvn 0 0 1\n"
                         "f 1 2 3 4 5\ng second\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                         "f 6/1/1 7/1/1 8/1/1 9/1/1\nf -3 -2 -1\nl 1 2\np 3\n");
  const Mesh m = read_obj_mesh(p, {});
  EXPECT_EQ(m.num_vertices(), 9u);
  ASSERT_EQ(m.num_faces(), 3u + 2u + 1u);
  double area = 0;
  for (std::size_t f = 0; f < 5; ++f) {
    const auto c = m.corners(f);
    area += 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  }
  EXPECT_NEAR(area, 2.0 + 1.0, 1e-9);  // the pentagon (shoelace: 2) and the unit quad
  const Triangle last = m.faces.back();
  EXPECT_EQ(last[0], 6);
  EXPECT_EQ(last[2], 8);
}

TEST(ObjReader, BrokenFilesNameTheLineAndTheProblem) {
  TempDir d;
  expect_error(d.write("two.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n"), "line 2: a vertex needs three coordinates");
  expect_error(d.write("word.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n"), "line 2: non-finite or non-numeric");
  expect_error(d.write("inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n"), "non-numeric vertex coordinate 'inf'");
  expect_error(d.write("huge.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n"), "vertex 1 has a non-finite coordinate");
  expect_error(d.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "line 4: face refers to vertex 0 of 3");
  expect_error(d.write("ahead.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"), "line 3: face refers to vertex 3 of 2");
  expect_error(d.write("back.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"), "face refers to vertex -4 of 3");
  expect_error(d.write("text.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"), "face index 'x' is not an integer");
  expect_error(d.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n"), "no triangle faces");
  // lone carriage returns end lines too: the face on line 4 is checked
  expect_error(d.write("cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 4\r"), "line 4: face refers to vertex 4 of 3");
}

// Fuzzing finding: a face index below LONG_MIN (strtol saturates) was negated, undefined behaviour.
TEST(ObjReader, FaceIndexBeyondTheRangeOfLong) {
  const auto p = std::filesystem::path(SUPPLE_SOURCE_DIR) / "tests/data/obj_face_index_long_min.obj";
  expect_error(p, "line 6: face refers to vertex -1888");
}

TEST(ObjReader, LimitsCountVerticesAndFaces) {
  TempDir d;
  const auto p = d.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n");
  MeshReadLimits lim;
  lim.max_faces = 1;
  EXPECT_THROW(read_obj_mesh(p, lim), InputError);
  lim = {};
  lim.max_vertices = 2;
  EXPECT_THROW(read_obj_mesh(p, lim), InputError);
}

// The shared MakeHuman mesh has quads and triangles: its triangle count is known.
TEST(ObjReader, RealMeshTriangleCount) {
  const auto p = std::filesystem::path(SUPPLE_SOURCE_DIR) / ".." / "shared" / "realdata" / "human_makehuman_cmu_mb" / "mesh.obj";
  if (!std::filesystem::exists(p)) GTEST_SKIP() << "../shared/realdata not present";
  const Mesh m = read_obj_mesh(p, {});
  EXPECT_EQ(m.num_vertices(), 13380u);
  EXPECT_EQ(m.num_faces(), 26756u);
}

}  // namespace
}  // namespace supple
