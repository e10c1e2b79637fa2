#pragma once
// Training samples made on the fly from the generator (no disk): a generated shape, lightly
// augmented, canonicalized under a random perturbation of the canonical frame, converted to its
// SUPPLE image, with the branch-root heatmaps of its skeleton as the LocNet target. No torch.
#include <cstdint>
#include <vector>

#include "category/category_layout.h"
#include "core/image_stack.h"
#include "heatmap/joint_heatmap.h"
#include "synth/shape_source.h"

namespace supple {

struct SampleOptions {
  int profile_size = 256;          ///< Ha = Wa
  HeatmapOptions heatmap;          ///< Hb, Wb, sigma
  double frame_jitter_deg = 10;    ///< random rotation of the canonical frame
  bool augment = true;             ///< random surface and image augmentations
};

struct TrainingSample {
  ImageStack profile;              ///< [3, Ha, Wa]
  ImageStack branch_heatmaps;      ///< [3 B, Hb, Wb]: branch b's channels 3b..3b+2 hold H(root + branch b)
  std::vector<Spherical> joints;   ///< canonical joints in the layout's order
};

/// Builds sample `seed` of a category. Deterministic by seed.
TrainingSample make_training_sample(const ShapeSource& source, const CategoryLayout& layout, std::uint64_t seed,
                                    const SampleOptions& options = {});

/// Channels 3b..3b+2 for every branch b: the multi-joint heatmap of the root and branch b.
ImageStack branch_root_heatmaps(const std::vector<Spherical>& joints, const CategoryLayout& layout,
                                const HeatmapOptions& options);

}  // namespace supple
