#include "skeleton/bone_offsets.h"

#include "category/category_layout.h"

namespace supple {

std::vector<BoneOffset> measured_bone_offsets(const std::string& category) {
  if (category == category_name(Category::quadruped))
    return {
        {"left_ear1", -0.1562},
        {"right_ear1", -0.1562},
        {"head", -0.1979},
    };
  return {};
}

int offset_along_bones(Skeleton& s, const std::vector<BoneOffset>& offsets) {
  const std::vector<Joint> before = s.joints;
  const int n = int(before.size());
  int moved = 0;
  for (const BoneOffset& o : offsets) {
    const int j = s.find_joint(o.joint);
    if (j < 0 || before[j].parent < 0 || before[j].parent >= n) continue;
    const Vec3 bone = before[j].pos - before[before[j].parent].pos;
    if (bone.squaredNorm() <= 0) continue;
    s.joints[j].pos = before[j].pos + o.fraction * bone;
    ++moved;
  }
  return moved;
}

}  // namespace supple
