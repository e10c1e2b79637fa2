#pragma once
// Pictures of image stacks (paper Fig. 1c): channels side by side, JET colours, empty pixels black.
#include <vector>

#include "core/image_stack.h"
#include "core/rgb_image.h"
#include "core/skeleton.h"
#include "profile/spherical_profile.h"

namespace supple {

struct PictureOptions {
  int gap = 4;      ///< pixels of white between channels
  int scale = 1;    ///< integer magnification
};

/// Each channel's values in [0, 1] mapped with JET; zero (empty) pixels are black. Row 0 on top.
RgbImage render_channels(const ImageStack& images, const PictureOptions& options = {});

/// render_channels of a SUPPLE image [3, H, W] (channel layout of profile/profile_grid.h) with a
/// skeleton in the canonical frame drawn on each channel: joints as dots coloured by
/// `branch_of_joint` (may be empty), bones as white lines (a bone that wraps around in phi is
/// left out in the channels where phi runs along an axis). `images`: what `profile` holds; for
/// ProfileVariant::cartesian the P_xyz depth images (profile/cartesian_profile.h).
RgbImage render_profile_with_skeleton(const ImageStack& profile, const Skeleton& canonical_skeleton,
                                      const std::vector<int>& branch_of_joint, const PictureOptions& options = {},
                                      ProfileVariant images = ProfileVariant::standard);

}  // namespace supple
