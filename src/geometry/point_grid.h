#pragma once
// Uniform spatial hash of 3D points for fixed-radius queries (any frame): points in one array,
// chained per cell, cells in an open-addressing table (no allocation per cell).
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace supple {

class PointGrid {
 public:
  /// cell: the cell edge length; queries must use a radius <= cell.
  explicit PointGrid(double cell) : inv_h_(1.0 / cell), slots_(1024, Slot{}) {}

  void insert(const Vec3& p) {
    if (2 * (used_ + 1) > slots_.size()) grow();
    const std::uint64_t k = key(cell_of(p));
    Slot& s = slot_for(k);
    if (s.head == kNone) ++used_, s.key = k;
    points_.push_back(p);
    next_.push_back(s.head);
    s.head = std::uint32_t(points_.size() - 1);
  }

  /// True when some stored point lies within r (r <= cell) of p.
  bool any_within(const Vec3& p, double r) const {
    const Eigen::Vector3i c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          for (std::uint32_t i = slot_for(key(c + Eigen::Vector3i(dx, dy, dz))).head; i != kNone; i = next_[i])
            if ((points_[i] - p).squaredNorm() <= r * r) return true;
    return false;
  }

 private:
  static constexpr std::uint32_t kNone = ~std::uint32_t(0);
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t head = kNone;  ///< newest point of the cell; kNone: an empty slot
  };

  Eigen::Vector3i cell_of(const Vec3& p) const {
    return Eigen::Vector3i(int(std::floor(p.x() * inv_h_)), int(std::floor(p.y() * inv_h_)), int(std::floor(p.z() * inv_h_)));
  }
  /// Packs 21 bits of each cell coordinate (cells of up to 2^21 per axis are unique).
  static std::uint64_t key(const Eigen::Vector3i& c) {
    const auto b = [](int v) { return std::uint64_t(std::uint32_t(v) & 0x1fffffu); };
    return (b(c.x()) << 42) | (b(c.y()) << 21) | b(c.z());
  }
  /// The slot holding `k`, or the empty slot where it would go (linear probing).
  template <class Self>
  static auto& probe(Self& self, std::uint64_t k) {
    const std::size_t mask = self.slots_.size() - 1;
    std::size_t i = std::size_t((k * 0x9E3779B97F4A7C15ull) >> 20) & mask;
    while (self.slots_[i].head != kNone && self.slots_[i].key != k) i = (i + 1) & mask;
    return self.slots_[i];
  }
  Slot& slot_for(std::uint64_t k) { return probe(*this, k); }
  const Slot& slot_for(std::uint64_t k) const { return probe(*this, k); }
  void grow() {
    std::vector<Slot> old(slots_.size() * 2, Slot{});
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.head != kNone) slot_for(s.key) = s;
  }

  double inv_h_;
  std::vector<Slot> slots_;  // size a power of two, at most half used
  std::size_t used_ = 0;
  std::vector<Vec3> points_;
  std::vector<std::uint32_t> next_;  // per point: the previous point of its cell
};

}  // namespace supple
