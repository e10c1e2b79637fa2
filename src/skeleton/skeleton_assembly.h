#pragma once
// Skeleton inference (DESIGN 7, paper Eqn. 12): root from the summed LocNet branch maps, joint
// counts from peaks, then for all branches in one batch T = max J_b rounds of DiffEraser and
// DiffFilter, chaining each branch's joints in the order found, and DiffMounter junctions merged
// into the nearest existing joint, nearest first. Works in the canonical frame on [3, Hb, Wb]
// heatmaps; the networks are behind an interface so the assembly is testable without torch.
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "core/image_stack.h"
#include "core/skeleton.h"
#include "heatmap/joint_heatmap.h"

namespace supple {

/// The four modules' forward passes, each on a batch (one entry per branch).
class AssemblyNetworks {
 public:
  virtual ~AssemblyNetworks() = default;
  /// profile [3, Hb, Wb] (pooled P_rsc, or P_xyz for Cartesian networks) -> [3 B, Hb, Wb] branch-root maps.
  virtual ImageStack locate(const ImageStack& profile) = 0;
  /// (H(j_k), H(remaining)) -> H(remaining - j_k), each [3, Hb, Wb].
  virtual std::vector<ImageStack> erase(const std::vector<ImageStack>& joint, const std::vector<ImageStack>& remaining) = 0;
  /// (H(previous), H(remaining), profile) -> H(next joint).
  virtual std::vector<ImageStack> filter(const std::vector<ImageStack>& previous, const std::vector<ImageStack>& remaining,
                                         const ImageStack& profile) = 0;
  /// For branch b: (H(B^(b+)) + profile, the other branches' maps in order) -> H(junction of b).
  virtual ImageStack mount(int branch, const ImageStack& branch_map_plus_profile, const std::vector<ImageStack>& others) = 0;
};

/// How J_b, the number of joints of branch b, is chosen.
enum class JointCountRule {
  layout,  ///< the category layout's chain length (the generator's shapes all follow it)
  peaks,   ///< the peaks of LocNet's branch map, minus the root (paper 4.3; adaptive)
};
/// "layout" | "peaks"; throws InvalidArgument naming the accepted values.
JointCountRule parse_joint_count_rule(const std::string& name);

struct AssemblyOptions {
  JointCountRule counts = JointCountRule::layout;
  PeakOptions peaks;               ///< for JointCountRule::peaks
  int max_joints_per_branch = 12;  ///< cap on J_b (tails may be longer than the layout's)
  HeatmapFrame frame = HeatmapFrame::spherical;  ///< the networks' heatmaps (joint_heatmap.h)
};

/// What the assembly saw, for pictures and diagnostics.
struct AssemblyTrace {
  ImageStack branch_maps;            ///< the LocNet output, [3 B, Hb, Wb]
  std::vector<int> joint_counts;     ///< J_b per branch
  std::vector<int> branch_of_joint;  ///< per output joint: its branch, -1 for the root
};

/// Joints in canonical Cartesian coordinates, with layout names where a branch's joint count
/// matches the layout and "<branch>_<k>" otherwise, parents as found, confidence = the parsed
/// peak value. Joint 0 is the root. `trace` (optional) receives the intermediate results.
Skeleton assemble_skeleton(const ImageStack& profile, const CategoryLayout& layout, AssemblyNetworks& nets,
                           const AssemblyOptions& options = {}, AssemblyTrace* trace = nullptr);

/// Channels [3 g, 3 g + 3) of a stacked map.
ImageStack channel_group(const ImageStack& stacked, int group);

}  // namespace supple
