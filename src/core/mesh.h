#pragma once
// Triangle mesh as plain arrays. Coordinates are in whatever frame the producer documents
// (input coordinates after loading, canonical coordinates after canonicalization).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace supple {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using Mat3 = Eigen::Matrix3d;
using Triangle = std::array<int, 3>;

struct Mesh {
  std::vector<Vec3> vertices;    ///< #V positions
  std::vector<Triangle> faces;   ///< #F vertex index triples (counter-clockwise, not enforced)

  std::size_t num_vertices() const { return vertices.size(); }
  std::size_t num_faces() const { return faces.size(); }
  /// The three corners of face f.
  std::array<Vec3, 3> corners(std::size_t f) const {
    const Triangle& t = faces[f];
    return {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
  }
};

}  // namespace supple
