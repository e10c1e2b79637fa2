#pragma once
// PLY encoding of point sets (binary little-endian, float32 x y z).
#include <string>
#include <vector>

#include "core/mesh.h"

namespace supple {

std::string encode_ply_points(const std::vector<Vec3>& points);

/// Binary little-endian PLY of a triangle mesh (float32 x y z; int32 vertex_indices).
std::string encode_ply_mesh(const Mesh& mesh);

}  // namespace supple
