#include "profile/profile_inverse.h"

#include "core/errors.h"

namespace supple {

std::vector<Vec3> profile_points(const ImageStack& p, ProfileChannel channel) {
  SUPPLE_CHECK(p.channels == 3, "profile_points: expected a 3-channel SUPPLE image");
  const int c = int(channel);
  std::vector<Vec3> out;
  for (int i = 0; i < p.rows; ++i)
    for (int j = 0; j < p.cols; ++j) {
      const double v = p.at(c, i, j);
      if (v == 0) continue;
      Spherical s;
      switch (channel) {
        case ProfileChannel::ray:
          s = {v, pixel_center(j, p.cols, M_PI), pixel_center(i, p.rows, 2 * M_PI)};
          break;
        case ProfileChannel::longitude:
          s = {pixel_center(i, p.rows, 1.0), v * M_PI, pixel_center(j, p.cols, 2 * M_PI)};
          break;
        case ProfileChannel::latitude:
          s = {pixel_center(j, p.cols, 1.0), pixel_center(i, p.rows, M_PI), v * 2 * M_PI};
          break;
      }
      out.push_back(to_cartesian(s));
    }
  return out;
}

std::vector<Vec3> profile_points(const ImageStack& p) {
  std::vector<Vec3> all;
  for (ProfileChannel c : {ProfileChannel::ray, ProfileChannel::longitude, ProfileChannel::latitude}) {
    const auto pts = profile_points(p, c);
    all.insert(all.end(), pts.begin(), pts.end());
  }
  return all;
}

}  // namespace supple
