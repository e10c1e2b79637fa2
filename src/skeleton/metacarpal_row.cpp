#include "skeleton/metacarpal_row.h"

#include <array>
#include <string>

#include "category/category_layout.h"

namespace supple {

bool lay_metacarpal_row(Skeleton& s, const MetacarpalRowOptions& options) {
  if (s.category != "hand") return false;
  const int wrist = s.find_joint("wrist");
  std::array<int, 4> base{}, knuckle{};
  for (std::size_t f = 0; f < kHandFingers.size(); ++f) {
    base[f] = s.find_joint(std::string(kHandFingers[f]) + "0");
    knuckle[f] = s.find_joint(std::string(kHandFingers[f]) + "1");
    if (base[f] < 0 || knuckle[f] < 0) return false;
  }
  if (wrist < 0) return false;
  Vec3 knuckle_centre = Vec3::Zero(), base_centre = Vec3::Zero();
  for (std::size_t f = 0; f < kHandFingers.size(); ++f) {
    knuckle_centre += s.joints[knuckle[f]].pos / double(kHandFingers.size());
    base_centre += s.joints[base[f]].pos / double(kHandFingers.size());
  }
  const Vec3 w = s.joints[wrist].pos;
  const Vec3 u = knuckle_centre - w, v = s.joints[knuckle.back()].pos - s.joints[knuckle.front()].pos;
  const Vec3 normal = u.cross(v);
  if (normal.squaredNorm() <= 1e-24 * u.squaredNorm() * v.squaredNorm()) return false;
  const Vec3 n = normal.normalized();
  const Vec3 centre = w + options.along * u + options.across * v + n * n.dot(base_centre - w);
  for (std::size_t f = 0; f < kHandFingers.size(); ++f)
    s.joints[base[f]].pos = centre + options.spread * (s.joints[knuckle[f]].pos - knuckle_centre);
  return true;
}

}  // namespace supple
