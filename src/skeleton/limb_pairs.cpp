#include "skeleton/limb_pairs.h"

#include <string>

#include "category/category_layout.h"

namespace supple {

LimbPairs find_limb_pairs(const Skeleton& s) {
  const int n = int(s.joints.size());
  LimbPairs out;
  out.partner.assign(std::size_t(n), -1);
  out.midline.assign(std::size_t(n), 0);
  for (int j = 0; j < n; ++j) {
    const std::string image = mirrored_name(s.joints[j].name);
    out.midline[j] = image == s.joints[j].name;
    if (!out.midline[j]) out.partner[j] = s.find_joint(image);
  }
  for (int a = 0; a < n; ++a) {
    const Joint& ja = s.joints[a];
    const int b = out.partner[a];
    if (b < 0 || ja.name.find("left") == std::string::npos || ja.parent < 0 || ja.parent >= n) continue;
    if (out.midline[ja.parent] && s.joints[b].parent == ja.parent) out.roots.push_back({a, b});
  }
  return out;
}

}  // namespace supple
