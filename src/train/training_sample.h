#pragma once
// Training samples made on the fly (no disk) for the four SUPPLE modules (DESIGN 7, paper 4):
//   locnet  : P_rsc (3)                                    -> H(root + branch b) for every b (3 B)
//   eraser  : H(j_k) (3) + H(remaining) (3)                -> H(remaining - j_k) (3)
//             on random points in the unit ball (universal, no shape needed)
//   filter  : H(previous) (3) + H(remaining in branch) (3) + P_rsc (3) -> H(next joint) (3)
//   mounter : H(root + branch b) + P_rsc (3) + the other branches' maps (3 (B - 1)) -> H(junction of b) (3)
//   joints  : P_rsc (3) -> H(j) for every joint j of the layout, in layout order (3 J); the
//             one-pass variant (paper's P_rsc-e2e, the preliminary version), no recurrence
//   zoom    : P_rsc of a zoom view (3) -> H(joint) (3) + H(child) (3), in the view's frame: a
//             closer look (profile/zoom_view.h) about one of the category's zoom groups' joints
//             (category/category_layout.h), its centre off the joint by a random offset; a
//             child outside the view is drawn at kZoomChildReach in its direction
// Shapes come from the generator, lightly augmented, canonicalized under a random perturbation of
// the canonical frame. Heatmap inputs of filter and mounter are perturbed (joints jittered,
// amplitudes scaled) so the modules cope with predicted maps (teacher forcing). Inputs are at
// the heatmap size (P_rsc average-pooled). No torch.
#include <cstdint>
#include <string>
#include <vector>

#include "category/category_layout.h"
#include "core/random.h"
#include "core/image_stack.h"
#include "heatmap/joint_heatmap.h"
#include "profile/spherical_profile.h"
#include "profile/zoom_view.h"
#include "synth/mesh_augment.h"
#include "synth/shape_source.h"

namespace supple {

enum class Module { locnet, eraser, filter, mounter, joints, zoom };

/// The zoom module's child target lies at most this far from the view's centre (view units, 1 =
/// the view's radius): an elbow's wrist is often beyond the view, and its maps then point to it
/// from within the images.
constexpr double kZoomChildReach = 0.97;
Module parse_module(const std::string& name);  ///< throws InvalidArgument naming the accepted values
const char* module_name(Module m);

/// The range of SampleOptions::partial_scan_share: the share draw_augmentation cuts anyway, and
/// the most it can take from the unaugmented shapes.
constexpr double kMinPartialScanShare = 0.1, kMaxPartialScanShare = 0.4;

struct SampleOptions {
  int profile_size = 256;          ///< Ha = Wa (pooled to the heatmap size for the networks)
  int heatmap_size = 128;          ///< Hb = Wb, the networks' resolution
  double sigma = 2.0;              ///< the targets' Gaussian standard deviation, heatmap pixels
  double frame_jitter_deg = 10;    ///< random rotation of the canonical frame
  bool augment = true;             ///< random surface, image and heatmap augmentations
  /// With augment: the share of shapes cut to what a depth camera sees from a random direction
  /// (synth/mesh_augment.h partial_scan), in [kMinPartialScanShare, kMaxPartialScanShare]; beyond
  /// the minimum the extra share is taken from the shapes otherwise left unaugmented (at the
  /// minimum every draw is as it always was).
  double partial_scan_share = kMinPartialScanShare;
  ProfileVariant profile = ProfileVariant::standard;  ///< the input images' variant (ablations)
  /// zoom: the view's radius (canonical units; profile_size and heatmap_size are then the
  /// view's, ZoomOptions' 128 and 64 in training) and the standard deviation of its centre's
  /// offset from the joint, per axis (canonical units), as an estimate misplaces it.
  double zoom_radius = ZoomOptions{}.radius;
  double zoom_jitter = 0.015;
};

/// One shape's surface augmentation (with options.augment): holes (15 %), normal offsets
/// (15 %), a partial scan (options.partial_scan_share), extra components, deleted vertices,
/// decimation (10 % each), none (the rest). One uniform draw decides which, then its own
/// parameters.
AugmentOptions draw_augmentation(const SampleOptions& options, Random& rng);

/// The targets' heatmaps: heatmap_size², sigma, in the frame of the input images' variant
/// (heatmap_frame(profile)).
HeatmapOptions sample_heatmaps(const SampleOptions& options);

/// Channels in and out of a module for a layout with B branches.
int module_input_channels(Module m, const CategoryLayout& layout);
int module_output_channels(Module m, const CategoryLayout& layout);
/// What each group of 3 output channels maps: joint names (joints), branch names (locnet);
/// empty for the modules with one map.
std::vector<std::string> module_output_names(Module m, const CategoryLayout& layout);

struct NetSample {
  ImageStack input;                ///< [module_input_channels, Hb, Wb]
  ImageStack target;               ///< [module_output_channels, Hb, Wb]
  /// Canonical joints the target holds, for validation: locnet: the root; filter and mounter:
  /// the target joint; eraser: none. `has_joint` false for all-zero targets.
  Spherical joint;
  bool has_joint = false;
  std::vector<int> branch_joint_counts;  ///< locnet: joints per branch (for peak-count checks)
  std::vector<Spherical> joints;         ///< joints module: every joint, layout order; zoom: joint and child, view frame
};

/// Sample `seed` for module m of a category. Deterministic by seed. The eraser ignores source.
NetSample make_net_sample(Module m, const ShapeSource* source, const CategoryLayout& layout, std::uint64_t seed,
                          const SampleOptions& options = {});

/// Channels 3b..3b+2 for every branch b: the multi-joint heatmap of the root and branch b.
ImageStack branch_root_heatmaps(const std::vector<Spherical>& joints, const CategoryLayout& layout,
                                const HeatmapOptions& options);

}  // namespace supple
