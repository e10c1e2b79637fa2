#pragma once
// Pictures of image stacks (paper Fig. 1c): channels side by side, JET colours, empty pixels black.
#include "core/image_stack.h"
#include "core/rgb_image.h"

namespace supple {

struct PictureOptions {
  int gap = 4;      ///< pixels of white between channels
  int scale = 1;    ///< integer magnification
};

/// Each channel's values in [0, 1] mapped with JET; zero (empty) pixels are black. Row 0 on top.
RgbImage render_channels(const ImageStack& images, const PictureOptions& options = {});

}  // namespace supple
