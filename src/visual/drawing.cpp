#include "visual/drawing.h"

#include <algorithm>
#include <cmath>

namespace supple {

Rgb branch_color(int branch) {
  static const Rgb kPalette[8] = {{230, 60, 60}, {60, 140, 230}, {60, 190, 90}, {240, 170, 30},
                                  {170, 80, 220}, {30, 200, 200}, {240, 110, 180}, {140, 140, 40}};
  return branch < 0 ? kPalette[7] : kPalette[branch % 7];
}

void draw_disc(RgbImage& im, double x, double y, int r, const Rgb& c) {
  const long cx = std::lround(x), cy = std::lround(y);
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const long px = cx + dx, py = cy + dy;
      if (dx * dx + dy * dy <= r * r && px >= 0 && py >= 0 && px < im.width && py < im.height)
        im.set(int(px), int(py), c[0], c[1], c[2]);
    }
}

void draw_line(RgbImage& im, double x0, double y0, double x1, double y1, const Rgb& c, int r) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double span = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  const int n = int(std::ceil(std::min(span, 1e5))) + 1;
  for (int k = 0; k <= n; ++k) {
    const double t = double(k) / n;
    draw_disc(im, x0 + t * (x1 - x0), y0 + t * (y1 - y0), r, c);
  }
}

}  // namespace supple
