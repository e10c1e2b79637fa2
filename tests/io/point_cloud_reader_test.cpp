#include "io/point_cloud_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "../test_files.h"
#include "core/errors.h"

namespace supple {
namespace {

using test::TempDir;

void expect_input_error(const std::filesystem::path& p, const std::string& fragment) {
  test::expect_input_error([&] { read_point_cloud(p); }, p.string(), fragment);
}

TEST(PointCloudReader, ReadsXyzPlyAndPcdWithAndWithoutNormals) {
  TempDir dir;
  const auto xyz = dir.write("a.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  const PointCloud a = read_point_cloud(xyz);
  ASSERT_EQ(a.points.size(), 4u);
  EXPECT_TRUE(a.normals.empty());
  EXPECT_EQ(a.points[3], Vec3(0, 0, 1));
  const auto xyzn = dir.write("b.xyzn", "0 0 0 0 0 2\n1 0 0 0 0 1\n");
  const PointCloud b = read_point_cloud(xyzn);
  ASSERT_EQ(b.normals.size(), 2u);
  EXPECT_NEAR((b.normals[0] - Vec3(0, 0, 1)).norm(), 0, 1e-12);  // normalized
  const auto ply = dir.write("c.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nend_header\n0 0 0\n1 2 3\n4 5 6\n");
  EXPECT_TRUE(is_point_cloud_file(ply));
  EXPECT_EQ(read_point_cloud(ply).points.size(), 3u);
  const auto pcd = dir.write("d.pcd", "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  const PointCloud d = read_point_cloud(pcd);
  ASSERT_EQ(d.points.size(), 2u);
  EXPECT_NEAR((d.points[1] - Vec3(4, 5, 6)).norm(), 0, 1e-6);
}

TEST(PointCloudReader, TellsMeshesFromClouds) {
  TempDir dir;
  const auto mesh = dir.write("m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_FALSE(is_point_cloud_file(mesh));
  EXPECT_FALSE(is_point_cloud_file(dir.path() / "x.obj"));
  EXPECT_TRUE(is_point_cloud_file(dir.path() / "scan.PCD"));
}

TEST(PointCloudReader, BrokenFilesGiveInputErrors) {
  TempDir dir;
  expect_input_error(dir.path() / "missing.xyz", "not found");
  expect_input_error(dir.write("empty.xyz", ""), "empty");
  expect_input_error(dir.write("nan.xyz", "0 0 0\nnan 1 2\n"), "non-finite");
  expect_input_error(dir.write("garbage.pcd", std::string("\x01\x02\x03 garbage \xff", 14)), "");
  expect_input_error(dir.write("truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
                                                "property float y\nproperty float z\nend_header\nabc"), "");
  PointReadLimits tight;
  tight.max_points = 2;
  const auto four = dir.write("four.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  EXPECT_THROW(read_point_cloud(four, tight), InputError);
}

}  // namespace
}  // namespace supple
