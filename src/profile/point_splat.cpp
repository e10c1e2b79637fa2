#include "profile/point_splat.h"

#include <cmath>

#include "core/errors.h"
#include "profile/profile_grid.h"

namespace supple {

ImageStack splat_points(const std::vector<Vec3>& pts, const SplatOptions& o) {
  SUPPLE_CHECK(o.rows > 0 && o.cols > 0 && o.radius >= 0, "splat_points: bad options");
  ImageStack out(3, o.rows, o.cols);
  // keep(c, current, candidate): whether the candidate value wins in channel c
  auto better = [](int c, float cur, float cand) {
    if (cur == 0) return true;
    if (c == 0) return cand > cur;
    return std::abs(cand - 0.5f) < std::abs(cur - 0.5f) || (std::abs(cand - 0.5f) == std::abs(cur - 0.5f) && cand < cur);
  };
  for (const Vec3& p : pts) {
    if (!(p.norm() > 0) || p.norm() > 1) continue;
    const Spherical s = to_spherical(p);
    const float value[3] = {float(s.rho), float(s.theta / M_PI), float(s.phi / (2 * M_PI))};
    for (int c = 0; c < 3; ++c) {
      const PixelPosition q = channel_pixel(ProfileChannel(c), s, o.rows, o.cols);
      const int x0 = int(std::lround(q.x)), y0 = int(std::lround(q.y));
      // phi wraps: rows of the ray channel, columns of the longitude channel
      const bool wrap_rows = c == 0, wrap_cols = c == 1;
      for (int dy = -o.radius; dy <= o.radius; ++dy)
        for (int dx = -o.radius; dx <= o.radius; ++dx) {
          if (dx * dx + dy * dy > o.radius * o.radius) continue;
          int y = y0 + dy, x = x0 + dx;
          if (wrap_rows) y = (y % o.rows + o.rows) % o.rows;
          if (wrap_cols) x = (x % o.cols + o.cols) % o.cols;
          if (y < 0 || y >= o.rows || x < 0 || x >= o.cols) continue;
          float& v = out.at(c, y, x);
          if (better(c, v, value[c])) v = value[c];
        }
    }
  }
  return out;
}

}  // namespace supple
