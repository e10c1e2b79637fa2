#pragma once
// A point cloud: positions and, when the source has them, unit normals (same count or empty).
#include <vector>

#include "core/mesh.h"

namespace supple {

struct PointCloud {
  std::vector<Vec3> points;   ///< #P positions
  std::vector<Vec3> normals;  ///< #P unit normals, or empty
};

}  // namespace supple
