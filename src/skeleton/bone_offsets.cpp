#include "skeleton/bone_offsets.h"

#include "category/category_layout.h"

namespace supple {

std::vector<BoneOffset> measured_bone_offsets(const std::string& category) {
  if (category == category_name(Category::quadruped))
    return {
        {"left_ear1", -0.1562, 0.0929},
        {"right_ear1", -0.1562, 0.0929},
        {"left_ear2", 0, 0.1387},
        {"right_ear2", 0, 0.1387},
        {"head", -0.1979, 0},
    };
  if (category == category_name(Category::body))
    return {
        {"left_foot", 0, 0.0360},
        {"right_foot", 0, 0.0360},
        {"left_wrist", 0, 0.0104},
        {"right_wrist", 0, 0.0104},
    };
  return {};
}

int apply_bone_offsets(Skeleton& s, const std::vector<BoneOffset>& offsets) {
  const std::vector<Joint> before = s.joints;
  const int n = int(before.size());
  int moved = 0;
  for (const BoneOffset& o : offsets) {
    const int j = s.find_joint(o.joint);
    if (j < 0 || before[j].parent < 0 || before[j].parent >= n) continue;
    const Vec3 bone = before[j].pos - before[before[j].parent].pos;
    const double length = bone.norm();
    if (length <= 0) continue;
    Vec3 step = o.along * bone;
    const int partner = s.find_joint(mirrored_name(o.joint));
    if (o.apart != 0 && partner >= 0 && partner != j) {
      const Vec3 away = before[j].pos - before[partner].pos;
      const Vec3 across = away - away.dot(bone) / (length * length) * bone;
      if (across.norm() > 1e-12) step += o.apart * length * across.normalized();
    }
    s.joints[j].pos = before[j].pos + step;
    ++moved;
  }
  return moved;
}

}  // namespace supple
