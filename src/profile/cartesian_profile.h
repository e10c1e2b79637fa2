#pragma once
// Cartesian baseline P_xyz (MV-CNN style): three orthographic depth images of a canonical mesh.
// Channel k looks down axis k from +infinity: rows span axis (k+1) % 3, cols axis (k+2) % 3, both
// over [-1, 1] with pixel centres at -1 + 2 (i + 0.5) / n; the value is (1 + w) / 2 of the
// largest coordinate w along axis k among the surface points on that line, 0 where empty.
#include <vector>

#include "core/image_stack.h"
#include "core/mesh.h"
#include "profile/profile_grid.h"

namespace supple {

struct CartesianOptions {
  int rows = 256, cols = 256;
};

/// [3, rows, cols] depth images. Exact line-triangle intersections by scan conversion.
ImageStack convert_to_cartesian(const Mesh& canonical, const CartesianOptions& options = {});

/// Continuous position of a canonical point in channel k: {x = column, y = row}, pixel i's
/// centre at i.
inline PixelPosition cartesian_pixel(int k, const Vec3& p, int rows, int cols) {
  return {(p[(k + 2) % 3] + 1) / 2 * cols - 0.5, (p[(k + 1) % 3] + 1) / 2 * rows - 0.5};
}

/// Canonical points of the non-empty pixels of channel k (0..2).
std::vector<Vec3> cartesian_points(const ImageStack& depth, int channel);

}  // namespace supple
