#include "skeleton/metacarpal_row.h"

#include <array>
#include <string>

namespace supple {

namespace {

constexpr std::array<const char*, 4> kFingers = {"index", "middle", "ring", "pinky"};

}  // namespace

bool lay_metacarpal_row(Skeleton& s, const MetacarpalRowOptions& options) {
  if (s.category != "hand") return false;
  const int wrist = s.find_joint("wrist");
  std::array<int, 4> base{}, knuckle{};
  for (std::size_t f = 0; f < kFingers.size(); ++f) {
    base[f] = s.find_joint(std::string(kFingers[f]) + "0");
    knuckle[f] = s.find_joint(std::string(kFingers[f]) + "1");
    if (base[f] < 0 || knuckle[f] < 0) return false;
  }
  if (wrist < 0) return false;
  Vec3 knuckle_centre = Vec3::Zero(), base_centre = Vec3::Zero();
  for (std::size_t f = 0; f < kFingers.size(); ++f) {
    knuckle_centre += s.joints[knuckle[f]].pos / double(kFingers.size());
    base_centre += s.joints[base[f]].pos / double(kFingers.size());
  }
  const Vec3 w = s.joints[wrist].pos;
  const Vec3 u = knuckle_centre - w, v = s.joints[knuckle.back()].pos - s.joints[knuckle.front()].pos;
  const Vec3 normal = u.cross(v);
  if (normal.squaredNorm() <= 1e-24 * u.squaredNorm() * v.squaredNorm()) return false;
  const Vec3 n = normal.normalized();
  const Vec3 centre = w + options.along * u + options.across * v + n * n.dot(base_centre - w);
  for (std::size_t f = 0; f < kFingers.size(); ++f)
    s.joints[base[f]].pos = centre + options.spread * (s.joints[knuckle[f]].pos - knuckle_centre);
  return true;
}

}  // namespace supple
