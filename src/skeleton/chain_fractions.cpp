#include "skeleton/chain_fractions.h"

#include "category/category_layout.h"

namespace supple {

std::vector<ChainFraction> measured_chain_fractions(const std::string& category) {
  if (category == category_name(Category::body))
    return {
        {"left_collar", 0.3949},
        {"right_collar", 0.3949},
        {"spine2", 0.3838},
        {"left_wrist", 0.7040},
        {"right_wrist", 0.7040},
    };
  if (category == category_name(Category::quadruped))
    return {
        {"left_ear2", 0.6},
        {"right_ear2", 0.6},
    };
  return {};
}

int place_at_chain_fractions(Skeleton& s, const std::vector<ChainFraction>& fractions,
                             const ChainFractionOptions& options) {
  const std::vector<Joint> before = s.joints;
  const std::vector<std::vector<int>> children = s.children();
  const int n = int(before.size());
  int moved = 0;
  for (const ChainFraction& f : fractions) {
    const int j = s.find_joint(f.joint);
    if (j < 0 || before[j].parent < 0 || before[j].parent >= n || children[j].size() != 1) continue;
    const Vec3 p = before[before[j].parent].pos;
    const Vec3 line = before[children[j][0]].pos - p;
    const double length2 = line.squaredNorm();
    if (length2 <= 0) continue;
    const double at = (before[j].pos - p).dot(line) / length2;
    s.joints[j].pos = before[j].pos + options.weight * (f.fraction - at) * line;
    ++moved;
  }
  return moved;
}

}  // namespace supple
