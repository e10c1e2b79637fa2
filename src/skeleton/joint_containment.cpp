#include "skeleton/joint_containment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "profile/profile_grid.h"

namespace supple {

void keep_joints_under_outer_surface(Skeleton& canonical, const ImageStack& profile, const ContainmentOptions& options) {
  SUPPLE_CHECK(profile.channels == 3, "keep_joints_under_outer_surface: need a [3, H, W] profile");
  const int rows = profile.rows, cols = profile.cols;  // rows phi, cols theta
  const float* ray = profile.channel(int(ProfileChannel::ray));
  if (std::none_of(ray, ray + std::size_t(rows) * cols, [](float v) { return v > 0; })) return;
  for (Joint& j : canonical.joints) {
    if (options.shape && std::abs((*options.shape)(options.shape_map * j.pos)) >= options.inside_winding) continue;
    Spherical s = to_spherical(j.pos);
    const PixelPosition px = channel_pixel(ProfileChannel::ray, s, rows, cols);
    const int r = ((int(std::lround(px.y)) % rows) + rows) % rows, c = std::clamp(int(std::lround(px.x)), 0, cols - 1);
    double bound = ray[std::size_t(r) * cols + c];
    if (bound <= 0) {  // the nearest hitting direction, by pixel distance (ties: first in row-major order)
      long best = std::numeric_limits<long>::max();
      int br = r, bc = c;
      for (int i = 0; i < rows; ++i)
        for (int k = 0; k < cols; ++k) {
          if (ray[std::size_t(i) * cols + k] <= 0) continue;
          const int di = std::min(std::abs(i - r), rows - std::abs(i - r)), dk = k - c;
          const long d = long(di) * di + long(dk) * dk;
          if (d < best) best = d, br = i, bc = k;
        }
      bound = ray[std::size_t(br) * cols + bc];
      s.phi = pixel_center(br, rows, 2 * M_PI);
      s.theta = pixel_center(bc, cols, M_PI);
    }
    s.rho = std::min(s.rho, bound);
    j.pos = to_cartesian(s);
  }
}

}  // namespace supple
