#include "skeleton/mirror_symmetry.h"

#include <string>
#include <utility>
#include <vector>

#include "skeleton/limb_pairs.h"

namespace supple {

int symmetrize_skeleton(Skeleton& s, const MirrorPlane& plane, const MirrorSymmetryOptions& options) {
  const int n = int(s.joints.size());
  const LimbPairs limbs = find_limb_pairs(s);
  const std::vector<int>& partner = limbs.partner;
  const std::vector<std::vector<int>> children = s.children();
  int replaced = 0;
  for (const auto& [a, b] : limbs.roots) {
    // the chains below a and b, joint by joint (partners by name)
    std::vector<std::pair<int, int>> pairs;
    for (std::vector<int> stack = {a}; !stack.empty();) {
      const int x = stack.back();
      stack.pop_back();
      if (partner[x] < 0) continue;
      pairs.push_back({x, partner[x]});
      for (int c : children[x]) stack.push_back(c);
    }
    double conf_a = 0, conf_b = 0;
    bool agree = true;
    for (const auto& [x, y] : pairs) {
      conf_a += s.joints[x].confidence, conf_b += s.joints[y].confidence;
      agree = agree && (s.joints[x].pos - plane.reflect(s.joints[y].pos)).norm() <= options.agree;
    }
    for (const auto& [x, y] : pairs) {
      Joint &jx = s.joints[x], &jy = s.joints[y];
      if (agree) {
        jx.pos = 0.5 * (jx.pos + plane.reflect(jy.pos));
        jx.confidence = jy.confidence = 0.5 * (jx.confidence + jy.confidence);
        jy.pos = plane.reflect(jx.pos);
      } else if (conf_a >= conf_b) {
        jy.pos = plane.reflect(jx.pos), jy.confidence = jx.confidence;
      } else {
        jx.pos = plane.reflect(jy.pos), jx.confidence = jy.confidence;
      }
    }
    if (!agree) ++replaced;
  }
  for (int j = 0; j < n; ++j)
    if (limbs.midline[j]) s.joints[j].pos = plane.project(s.joints[j].pos);
  return replaced;
}

}  // namespace supple
