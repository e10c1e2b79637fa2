#include "profile/cartesian_profile.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace supple {

namespace {
inline double centre(int i, int n) { return -1.0 + 2.0 * (i + 0.5) / n; }
}  // namespace

ImageStack convert_to_cartesian(const Mesh& m, const CartesianOptions& o) {
  SUPPLE_CHECK(o.rows > 0 && o.cols > 0, "convert_to_cartesian: image size must be positive");
  ImageStack out(3, o.rows, o.cols);
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    std::vector<double> best(std::size_t(o.rows) * o.cols, -std::numeric_limits<double>::infinity());
    for (std::size_t f = 0; f < m.num_faces(); ++f) {
      const auto c = m.corners(f);
      const double ua[3] = {c[0][a], c[1][a], c[2][a]}, ub[3] = {c[0][b], c[1][b], c[2][b]};
      const double det = (ua[1] - ua[0]) * (ub[2] - ub[0]) - (ua[2] - ua[0]) * (ub[1] - ub[0]);
      if (det == 0) continue;  // seen edge-on
      const int i0 = std::max(0, int(std::ceil((std::min({ua[0], ua[1], ua[2]}) + 1) * o.rows / 2 - 0.5)));
      const int i1 = std::min(o.rows - 1, int(std::floor((std::max({ua[0], ua[1], ua[2]}) + 1) * o.rows / 2 - 0.5)));
      const int j0 = std::max(0, int(std::ceil((std::min({ub[0], ub[1], ub[2]}) + 1) * o.cols / 2 - 0.5)));
      const int j1 = std::min(o.cols - 1, int(std::floor((std::max({ub[0], ub[1], ub[2]}) + 1) * o.cols / 2 - 0.5)));
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) {
          const double pa = centre(i, o.rows) - ua[0], pb = centre(j, o.cols) - ub[0];
          const double l1 = (pa * (ub[2] - ub[0]) - pb * (ua[2] - ua[0])) / det;
          const double l2 = ((ua[1] - ua[0]) * pb - (ub[1] - ub[0]) * pa) / det;
          if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
          const double w = c[0][k] + l1 * (c[1][k] - c[0][k]) + l2 * (c[2][k] - c[0][k]);
          double& d = best[std::size_t(i) * o.cols + j];
          d = std::max(d, w);
        }
    }
    float* dst = out.channel(k);
    for (std::size_t p = 0; p < best.size(); ++p) dst[p] = std::isinf(best[p]) ? 0.f : float((1 + best[p]) / 2);
  }
  return out;
}

std::vector<Vec3> cartesian_points(const ImageStack& d, int k) {
  SUPPLE_CHECK(d.channels == 3 && k >= 0 && k < 3, "cartesian_points: expected channel 0..2 of 3");
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  std::vector<Vec3> out;
  for (int i = 0; i < d.rows; ++i)
    for (int j = 0; j < d.cols; ++j) {
      const float v = d.at(k, i, j);
      if (v == 0) continue;
      Vec3 p;
      p[k] = 2.0 * v - 1.0;
      p[a] = centre(i, d.rows);
      p[b] = centre(j, d.cols);
      out.push_back(p);
    }
  return out;
}

}  // namespace supple
