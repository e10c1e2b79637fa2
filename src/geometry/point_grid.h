#pragma once
// Uniform spatial hash of 3D points for fixed-radius queries (any frame).
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/mesh.h"

namespace supple {

class PointGrid {
 public:
  /// cell: the cell edge length; queries must use a radius <= cell.
  explicit PointGrid(double cell) : h_(cell) {}

  void insert(const Vec3& p) { cells_[key(cell_of(p))].push_back(p); }

  /// True when some stored point lies within r (r <= cell) of p.
  bool any_within(const Vec3& p, double r) const {
    const Eigen::Vector3i c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const Vec3& q : it->second)
            if ((q - p).squaredNorm() <= r * r) return true;
        }
    return false;
  }

 private:
  Eigen::Vector3i cell_of(const Vec3& p) const {
    return Eigen::Vector3i(int(std::floor(p.x() / h_)), int(std::floor(p.y() / h_)), int(std::floor(p.z() / h_)));
  }
  /// Packs 21 bits of each cell coordinate (cells of up to 2^21 per axis are unique).
  static std::uint64_t key(const Eigen::Vector3i& c) {
    const auto b = [](int v) { return std::uint64_t(std::uint32_t(v) & 0x1fffffu); };
    return (b(c.x()) << 42) | (b(c.y()) << 21) | b(c.z());
  }
  double h_;
  std::unordered_map<std::uint64_t, std::vector<Vec3>> cells_;
};

}  // namespace supple
