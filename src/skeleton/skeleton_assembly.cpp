#include "skeleton/skeleton_assembly.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"

namespace supple {

ImageStack channel_group(const ImageStack& s, int g) {
  SUPPLE_CHECK(3 * g + 3 <= s.channels, "channel_group: group out of range");
  ImageStack one(3, s.rows, s.cols);
  std::copy_n(s.data.begin() + std::size_t(3 * g) * s.rows * s.cols, one.data.size(), one.data.begin());
  return one;
}

JointCountRule parse_joint_count_rule(const std::string& name) {
  if (name == "layout") return JointCountRule::layout;
  if (name == "peaks") return JointCountRule::peaks;
  throw InvalidArgument("unknown joint count rule '" + name + "' (expected layout or peaks)");
}

Skeleton assemble_skeleton(const ImageStack& profile, const CategoryLayout& layout, AssemblyNetworks& nets,
                           const AssemblyOptions& o, AssemblyTrace* trace) {
  const int B = layout.num_branches();
  const ImageStack located = nets.locate(profile);
  SUPPLE_CHECK(located.channels == 3 * B, "assemble_skeleton: LocNet output must have 3 B channels");
  const int H = located.rows, W = located.cols;

  std::vector<ImageStack> branch_maps;
  ImageStack sum(3, H, W);
  for (int b = 0; b < B; ++b) {
    branch_maps.push_back(channel_group(located, b));
    for (std::size_t p = 0; p < sum.data.size(); ++p) sum.data[p] += branch_maps[b].data[p];
  }
  Skeleton sk;
  const ParsedJoint root = parse_joint(sum, o.frame);
  sk.joints.push_back({layout.joint_names[layout.root], -1, to_cartesian(root.position), true, std::min(1.0, root.confidence / B)});

  // joint counts, then T rounds of erase + filter for all branches at once
  std::vector<int> count(B);
  int T = 0;
  for (int b = 0; b < B; ++b) {
    const int n = o.counts == JointCountRule::layout ? int(layout.branches[b].joints.size()) : count_peaks(branch_maps[b], o.peaks, o.frame) - 1;
    T = std::max(T, count[b] = std::clamp(n, 0, o.max_joints_per_branch));
  }
  const ImageStack root_map = joint_heatmap({root.position}, HeatmapOptions{H, W, 2.0, o.frame});
  const ImageStack zero(3, H, W);
  std::vector<ImageStack> previous(B, root_map), remaining = branch_maps;
  std::vector<std::vector<int>> chain(B);
  for (int t = 0; t < T; ++t) {
    std::vector<ImageStack> prev_in(B, zero), rem_in(B, zero);
    for (int b = 0; b < B; ++b)
      if (t < count[b]) prev_in[b] = previous[b], rem_in[b] = remaining[b];
    const std::vector<ImageStack> rest = nets.erase(prev_in, rem_in);
    const std::vector<ImageStack> next = nets.filter(prev_in, rest, profile);
    for (int b = 0; b < B; ++b) {
      if (t >= count[b]) continue;
      remaining[b] = rest[b];
      previous[b] = next[b];
      const ParsedJoint j = parse_joint(next[b], o.frame);
      const Branch& br = layout.branches[b];
      const bool named = count[b] == int(br.joints.size());
      Joint joint;
      joint.name = named ? layout.joint_names[br.joints[t]] : br.name + "_" + std::to_string(t + 1);
      joint.parent = chain[b].empty() ? 0 : chain[b].back();
      joint.pos = to_cartesian(j.position);
      joint.confidence = std::clamp(j.confidence, 0.0, 1.0);
      chain[b].push_back(int(sk.joints.size()));
      sk.joints.push_back(joint);
    }
  }

  // junctions: each branch's first joint hangs from the existing joint nearest to its predicted
  // junction (not in the branch itself); the branches whose junction lies closest go first
  struct Mount {
    int branch;
    int target;
    double distance;
  };
  std::vector<Mount> mounts;
  for (int b = 0; b < B; ++b) {
    if (chain[b].empty()) continue;
    ImageStack own = branch_maps[b];
    for (std::size_t p = 0; p < own.data.size(); ++p) own.data[p] += profile.data[p];
    std::vector<ImageStack> others;
    for (int d = 0; d < B; ++d)
      if (d != b) others.push_back(branch_maps[d]);
    const Vec3 junction = to_cartesian(parse_joint(nets.mount(b, own, others), o.frame).position);
    Mount m{b, 0, std::numeric_limits<double>::infinity()};
    for (int j = 0; j < int(sk.joints.size()); ++j) {
      if (std::find(chain[b].begin(), chain[b].end(), j) != chain[b].end()) continue;
      const double d = (sk.joints[j].pos - junction).norm();
      if (d < m.distance) m.distance = d, m.target = j;
    }
    mounts.push_back(m);
  }
  std::stable_sort(mounts.begin(), mounts.end(), [](const Mount& a, const Mount& b) { return a.distance < b.distance; });
  for (const Mount& m : mounts) {
    // a branch may not hang from a joint that (transitively) hangs from itself
    bool cycle = false;
    for (int a = m.target; a >= 0; a = sk.joints[a].parent)
      if (a == chain[m.branch].front()) { cycle = true; break; }
    sk.joints[chain[m.branch].front()].parent = cycle ? 0 : m.target;
  }
  sk.category = category_name(layout.category);
  if (trace) {
    trace->branch_maps = located;
    trace->joint_counts = count;
    trace->branch_of_joint.assign(sk.joints.size(), -1);
    for (int b = 0; b < B; ++b)
      for (int j : chain[b]) trace->branch_of_joint[j] = b;
  }
  return sk;
}

}  // namespace supple
