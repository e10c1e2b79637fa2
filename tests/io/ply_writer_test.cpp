#include "io/ply_writer.h"

#include <gtest/gtest.h>

#include "../test_files.h"
#include "geometry/primitive_shapes.h"
#include "io/mesh_reader.h"

namespace supple {
namespace {

TEST(PlyWriter, MeshRoundTripThroughTheReader) {
  test::TempDir d;
  const Mesh m = make_icosphere(2, Vec3(0.5, -1, 2), 3);
  const Mesh back = read_mesh(d.write("m.ply", encode_ply_mesh(m)));
  ASSERT_EQ(back.num_faces(), m.num_faces());
  ASSERT_EQ(back.num_vertices(), m.num_vertices());
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((back.vertices[back.faces[f][k]] - m.vertices[m.faces[f][k]]).norm(), 0, 1e-5);
}

TEST(PlyWriter, PointsHeaderAndSize) {
  const std::string s = encode_ply_points({Vec3(1, 2, 3), Vec3(4, 5, 6)});
  EXPECT_NE(s.find("element vertex 2\n"), std::string::npos);
  EXPECT_EQ(s.size() - (s.find("end_header\n") + 11), 24u);
}

}  // namespace
}  // namespace supple
