#include "io/ply_writer.h"

#include <cstring>

namespace supple {

std::string encode_ply_points(const std::vector<Vec3>& points) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by supple\nelement vertex " +
                    std::to_string(points.size()) + "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const std::size_t start = out.size();
  out.resize(start + points.size() * 12);
  char* dst = &out[start];
  for (const Vec3& p : points) {
    const float f[3] = {float(p.x()), float(p.y()), float(p.z())};
    std::memcpy(dst, f, 12);
    dst += 12;
  }
  return out;
}

std::string encode_ply_mesh(const Mesh& mesh) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by supple\nelement vertex " +
                    std::to_string(mesh.num_vertices()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(mesh.num_faces()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const std::size_t start = out.size();
  out.resize(start + mesh.num_vertices() * 12 + mesh.num_faces() * 13);
  char* dst = &out[start];
  for (const Vec3& p : mesh.vertices) {
    const float f[3] = {float(p.x()), float(p.y()), float(p.z())};
    std::memcpy(dst, f, 12);
    dst += 12;
  }
  for (const Triangle& t : mesh.faces) {
    *dst++ = 3;
    std::memcpy(dst, t.data(), 12);
    dst += 12;
  }
  return out;
}

}  // namespace supple
