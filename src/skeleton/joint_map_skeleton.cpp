#include "skeleton/joint_map_skeleton.h"

#include <algorithm>

#include "core/errors.h"
#include "heatmap/joint_heatmap.h"

namespace supple {

Skeleton skeleton_from_joint_maps(const ImageStack& maps, const CategoryLayout& layout, AssemblyTrace* trace) {
  const int J = layout.num_joints(), B = layout.num_branches();
  SUPPLE_CHECK(maps.channels == 3 * J, "skeleton_from_joint_maps: need 3 channels per joint");
  Skeleton sk;
  sk.category = category_name(layout.category);
  for (int j = 0; j < J; ++j) {
    const ParsedJoint p = parse_joint(channel_group(maps, j));
    sk.joints.push_back({layout.joint_names[j], layout.parents[j], to_cartesian(p.position), true, std::clamp(p.confidence, 0.0, 1.0)});
  }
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
