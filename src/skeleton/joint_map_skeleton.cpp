#include "skeleton/joint_map_skeleton.h"

#include <algorithm>

#include "core/errors.h"
#include "heatmap/joint_heatmap.h"

namespace supple {

void separate_mirror_pairs(const ImageStack& maps, const CategoryLayout& layout, std::vector<ParsedJoint>& parsed) {
  const std::vector<int> mirror = mirror_joints(layout);
  const auto at = [&](int j) { return to_cartesian(parsed[j].position); };
  for (int j = 0; j < layout.num_joints(); ++j) {
    const int m = mirror[j];
    if (m <= j || (at(j) - at(m)).norm() >= kMirrorSeparation) continue;
    const int keep = parsed[j].confidence >= parsed[m].confidence ? j : m, redo = keep == j ? m : j;
    if (auto q = parse_joint_outside(channel_group(maps, redo), {at(keep), kMirrorSeparation})) parsed[redo] = *q;
  }
  for (int j : parents_first(layout)) {
    const int m = mirror[j], pj = layout.parents[j], pm = m >= 0 ? layout.parents[m] : -1;
    if (m <= j || pj < 0 || pm < 0 || pj == pm) continue;
    const double kept = (at(j) - at(pj)).norm() + (at(m) - at(pm)).norm();
    const double swapped = (at(m) - at(pj)).norm() + (at(j) - at(pm)).norm();
    if (swapped < kept) std::swap(parsed[j], parsed[m]);
  }
}

Skeleton skeleton_from_joint_maps(const ImageStack& maps, const CategoryLayout& layout, AssemblyTrace* trace) {
  const int J = layout.num_joints(), B = layout.num_branches();
  SUPPLE_CHECK(maps.channels == 3 * J, "skeleton_from_joint_maps: need 3 channels per joint");
  std::vector<ParsedJoint> parsed(J);
  for (int j = 0; j < J; ++j) parsed[j] = parse_joint(channel_group(maps, j));
  separate_mirror_pairs(maps, layout, parsed);
  Skeleton sk;
  sk.category = category_name(layout.category);
  for (int j = 0; j < J; ++j)
    sk.joints.push_back({layout.joint_names[j], layout.parents[j], to_cartesian(parsed[j].position), true,
                         std::clamp(parsed[j].confidence, 0.0, 1.0)});
  if (trace) {
    const std::size_t plane = std::size_t(3) * maps.rows * maps.cols;
    trace->branch_maps = ImageStack(3 * B, maps.rows, maps.cols);
    trace->joint_counts.clear();
    trace->branch_of_joint.assign(J, -1);
    for (int b = 0; b < B; ++b) {
      std::vector<int> members = {layout.root};
      members.insert(members.end(), layout.branches[b].joints.begin(), layout.branches[b].joints.end());
      float* dst = trace->branch_maps.data.data() + b * plane;
      for (int j : members) {
        const float* src = maps.data.data() + j * plane;
        for (std::size_t p = 0; p < plane; ++p) dst[p] = std::max(dst[p], src[p]);
      }
      for (int j : layout.branches[b].joints) trace->branch_of_joint[j] = b;
      trace->joint_counts.push_back(int(layout.branches[b].joints.size()));
    }
  }
  return sk;
}

}  // namespace supple
