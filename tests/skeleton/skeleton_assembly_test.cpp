#include "skeleton/skeleton_assembly.h"

#include <gtest/gtest.h>

#include "core/errors.h"

#include "train/training_sample.h"
#include "core/random.h"

namespace supple {
namespace {

/// Perfect networks that read the true joints (the assembly logic is tested, not learning), with
/// heatmaps in the frame of `heat`.
class OracleNetworks : public AssemblyNetworks {
 public:
  OracleNetworks(std::vector<Spherical> joints, const CategoryLayout& layout, const HeatmapOptions& heat = {})
      : joints_(std::move(joints)), layout_(layout), heat_(heat) {}
  ImageStack locate(const ImageStack&) override { return branch_root_heatmaps(joints_, layout_, heat_); }
  std::vector<ImageStack> erase(const std::vector<ImageStack>& joint, const std::vector<ImageStack>& remaining) override {
    std::vector<ImageStack> out;
    for (std::size_t b = 0; b < joint.size(); ++b) {
      auto present = present_in(remaining[b]);
      if (!present.empty() && max_of(joint[b]) > 0.5) {
        const Vec3 p = to_cartesian(parse_joint(joint[b], heat_.frame).position);
        present.erase(std::min_element(present.begin(), present.end(), [&](int a, int c) {
          return (to_cartesian(joints_[a]) - p).norm() < (to_cartesian(joints_[c]) - p).norm();
        }));
      }
      out.push_back(render(present));
    }
    return out;
  }
  std::vector<ImageStack> filter(const std::vector<ImageStack>& previous, const std::vector<ImageStack>& remaining,
                                 const ImageStack&) override {
    std::vector<ImageStack> out;
    for (std::size_t b = 0; b < previous.size(); ++b) {
      const auto present = present_in(remaining[b]);
      if (present.empty() || max_of(previous[b]) < 0.5) {
        out.push_back(ImageStack(3, 128, 128));
        continue;
      }
      out.push_back(render({*std::min_element(present.begin(), present.end(), [&](int a, int c) {
        return chain_index(a) < chain_index(c);
      })}));
    }
    return out;
  }
  ImageStack mount(int branch, const ImageStack&, const std::vector<ImageStack>&) override {
    return render({layout_.branches[branch].junction});
  }

 private:
  int chain_index(int j) const {
    for (const Branch& br : layout_.branches)
      for (std::size_t k = 0; k < br.joints.size(); ++k)
        if (br.joints[k] == j) return int(k);
    return -1;
  }
  static float max_of(const ImageStack& h) { return *std::max_element(h.data.begin(), h.data.end()); }
  /// True joints whose Gaussian is present in the map.
  std::vector<int> present_in(const ImageStack& h) const {
    std::vector<int> out;
    for (int j = 0; j < int(joints_.size()); ++j) {
      // present when the map is hot at the joint's peak in all three channels
      const ImageStack one = joint_heatmap({joints_[j]}, heat_);
      bool all = true;
      for (int c = 0; c < 3 && all; ++c) {
        const float* d = one.channel(c);
        const std::size_t k = std::size_t(std::max_element(d, d + 128 * 128) - d);
        all = h.channel(c)[k] > 0.9f;
      }
      if (all) out.push_back(j);
    }
    return out;
  }
  ImageStack render(const std::vector<int>& idx) const {
    std::vector<Spherical> s;
    for (int j : idx) s.push_back(joints_[j]);
    return joint_heatmap(s, heat_);
  }
  std::vector<Spherical> joints_;
  const CategoryLayout& layout_;
  HeatmapOptions heat_;
};

/// Joints at random in the ball, every pair at least 6 pixels apart in every heatmap channel of
/// both frames.
std::vector<Spherical> separated_joints(int n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<Spherical> out;
  auto px = [](const Spherical& s, int c) {
    const double r = s.rho * 128, t = s.theta / M_PI * 128, f = s.phi / (2 * M_PI) * 128;
    return c == 0 ? Vec2(f, t) : c == 1 ? Vec2(r, f) : Vec2(t, r);
  };
  auto xyz_px = [](const Spherical& s, int c) {  // P_xyz channel c: rows axis c + 1, cols axis c + 2
    const Vec3 p = to_cartesian(s);
    return Vec2((p[(c + 1) % 3] + 1) * 64, (p[(c + 2) % 3] + 1) * 64);
  };
  while (int(out.size()) < n) {
    const Vec3 p(rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8));
    if (p.norm() > 0.85 || p.norm() < 0.1) continue;
    const Spherical s = to_spherical(p);
    bool ok = true;
    for (const Spherical& q : out)
      for (int c = 0; c < 3 && ok; ++c) {
        Vec2 d = px(s, c) - px(q, c);
        if (c == 0) d.x() -= 128 * std::round(d.x() / 128);  // phi wraps
        if (c == 1) d.y() -= 128 * std::round(d.y() / 128);
        ok = d.norm() >= 6 && (xyz_px(s, c) - xyz_px(q, c)).norm() >= 6;
      }
    if (ok) out.push_back(s);
  }
  return out;
}

TEST(SkeletonAssembly, PerfectNetworksGiveTheTrueSkeleton) {
  for (Category c : {Category::hand, Category::body, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    const std::vector<Spherical> joints = separated_joints(layout.num_joints(), 3);
    OracleNetworks nets(joints, layout);
    const Skeleton s = assemble_skeleton(ImageStack(3, 128, 128), layout, nets);
    ASSERT_EQ(int(s.joints.size()), layout.num_joints()) << category_name(c);
    for (const Joint& p : s.joints) {  // the true joint of the same name, within half a pixel
      const int t = layout.joint(p.name);
      EXPECT_LT((p.pos - to_cartesian(joints[t])).norm(), 0.5 / 128) << p.name;
      const int tp = layout.parents[t];
      if (tp < 0) EXPECT_EQ(p.parent, -1);
      else EXPECT_EQ(s.joints[p.parent].name, layout.joint_names[tp]) << p.name;
    }
  }
}

// The same with networks on P_xyz: heatmaps and parse in the Cartesian frame (pixel 2 / 128).
TEST(SkeletonAssembly, PerfectCartesianNetworksGiveTheTrueSkeleton) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<Spherical> joints = separated_joints(layout.num_joints(), 5);
  HeatmapOptions heat;
  heat.frame = HeatmapFrame::cartesian;
  OracleNetworks nets(joints, layout, heat);
  AssemblyOptions o;
  o.frame = HeatmapFrame::cartesian;
  const Skeleton s = assemble_skeleton(ImageStack(3, 128, 128), layout, nets, o);
  ASSERT_EQ(int(s.joints.size()), layout.num_joints());
  for (const Joint& p : s.joints) {
    const int t = layout.joint(p.name);
    EXPECT_LT((p.pos - to_cartesian(joints[t])).norm(), 1.0 / 128) << p.name;
    const int tp = layout.parents[t];
    if (tp < 0) EXPECT_EQ(p.parent, -1);
    else EXPECT_EQ(s.joints[p.parent].name, layout.joint_names[tp]) << p.name;
  }
}

TEST(SkeletonAssembly, MergedPeaksGiveAdaptiveCountsAndGenericNames) {
  const CategoryLayout layout = category_layout(Category::hand);
  std::vector<Spherical> joints = separated_joints(layout.num_joints(), 4);
  joints[layout.joint("index4")] = joints[layout.joint("index3")];  // two joints on one spot
  OracleNetworks nets(joints, layout);
  AssemblyOptions o;
  o.counts = JointCountRule::peaks;
  AssemblyTrace trace;
  const Skeleton s = assemble_skeleton(ImageStack(3, 128, 128), layout, nets, o, &trace);
  EXPECT_EQ(s.joints.size(), 24u);
  int generic = 0;
  for (const Joint& j : s.joints) generic += j.name.rfind("index_", 0) == 0;
  EXPECT_EQ(generic, 4);  // the index finger has 4 joints, not the layout's 5: generic names
  EXPECT_EQ(trace.joint_counts[1], 4);
  EXPECT_EQ(trace.branch_of_joint.size(), s.joints.size());
  EXPECT_EQ(trace.branch_maps.channels, 3 * layout.num_branches());
  // by the layout rule the chain keeps its 5 joints and their names
  const Skeleton by_layout = assemble_skeleton(ImageStack(3, 128, 128), layout, nets);
  EXPECT_EQ(by_layout.joints.size(), 25u);
  EXPECT_THROW(parse_joint_count_rule("many"), InvalidArgument);
}

}  // namespace
}  // namespace supple
