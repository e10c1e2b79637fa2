#pragma once
// Image-space augmentations of SUPPLE images (paper Fig. 7 i): salt-and-pepper, Poisson and
// Gaussian noise on the non-empty pixels of a [3, H, W] image; values stay in [0, 1].
#include <cstdint>

#include "core/image_stack.h"

namespace supple {

struct ProfileNoiseOptions {
  double salt_pepper = 0;  ///< fraction of non-empty pixels set to 0 (pepper) or a random value (salt)
  double poisson = 0;      ///< Poisson noise: value ~ Poisson(v * peak) / peak with peak = 1 / poisson^2
  double gaussian = 0;     ///< standard deviation of additive Gaussian noise
};

void add_profile_noise(ImageStack& image, const ProfileNoiseOptions& options, std::uint64_t seed);

}  // namespace supple
