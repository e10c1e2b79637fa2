#include "visual/mesh_render.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "visual/drawing.h"

namespace supple {

RenderView front_view() { return {}; }
RenderView side_view() { return {Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitY()).toRotationMatrix()}; }

RgbImage render_shape(const Mesh& mesh, const Skeleton& skel, const std::vector<int>& branch, const RenderView& view,
                      const RenderOptions& o) {
  SUPPLE_CHECK(o.size > 8, "render_shape: picture too small");
  RgbImage im(o.size, o.size);
  std::fill(im.rgb.begin(), im.rgb.end(), std::uint8_t(255));
  if (mesh.vertices.empty()) return im;
  std::vector<Vec3> v(mesh.num_vertices());
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k] = view.rotation * mesh.vertices[k];
    lo = lo.cwiseMin(v[k]);
    hi = hi.cwiseMax(v[k]);
  }
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-12});
  const double scale = o.size * (1 - 2 * o.margin) / extent;
  const Vec3 mid = 0.5 * (lo + hi);
  auto to_px = [&](const Vec3& p) { return Vec2(o.size / 2.0 + (p.x() - mid.x()) * scale, o.size / 2.0 - (p.y() - mid.y()) * scale); };
  std::vector<double> depth(std::size_t(o.size) * o.size, -std::numeric_limits<double>::infinity());
  const Vec3 light = Vec3(0.3, 0.5, 1.0).normalized();
  for (const Triangle& t : mesh.faces) {
    const Vec2 a = to_px(v[t[0]]), b = to_px(v[t[1]]), c = to_px(v[t[2]]);
    const Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.norm() == 0) continue;
    const double shade = 0.25 + 0.75 * std::abs(n.normalized().dot(light));  // two-sided
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(o.size - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(o.size - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double l1 = ((px - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (py - a.y())) / det;
        const double l2 = ((b.x() - a.x()) * (py - a.y()) - (px - a.x()) * (b.y() - a.y())) / det;
        if (l1 < 0 || l2 < 0 || l1 + l2 > 1) continue;
        const double z = v[t[0]].z() + l1 * (v[t[1]].z() - v[t[0]].z()) + l2 * (v[t[2]].z() - v[t[0]].z());
        double& d = depth[std::size_t(y) * o.size + x];
        if (z <= d) continue;
        d = z;
        const auto g = std::uint8_t(std::lround(40 + 180 * shade));
        im.set(x, y, g, g, std::uint8_t(std::min(255, g + 10)));
      }
  }
  for (std::size_t j = 0; j < skel.joints.size(); ++j) {
    const Joint& jt = skel.joints[j];
    const Rgb col = branch_color(j < branch.size() ? branch[j] : -1);
    const Vec2 p = to_px(view.rotation * jt.pos);
    if (jt.parent >= 0) {
      const Vec2 q = to_px(view.rotation * skel.joints[jt.parent].pos);
      draw_line(im, q.x(), q.y(), p.x(), p.y(), col, o.size / 256);
    }
  }
  const int dot = std::max(1, o.size / 128);
  for (std::size_t j = 0; j < skel.joints.size(); ++j) {
    const Vec2 p = to_px(view.rotation * skel.joints[j].pos);
    draw_disc(im, p.x(), p.y(), dot + 1, Rgb{0, 0, 0});
    draw_disc(im, p.x(), p.y(), dot, branch_color(j < branch.size() ? branch[j] : -1));
  }
  return im;
}

RgbImage contact_sheet(const std::vector<RgbImage>& pics, int columns) {
  SUPPLE_CHECK(!pics.empty() && columns > 0, "contact_sheet: nothing to paste");
  const int w = pics[0].width, h = pics[0].height;
  const int rows = (int(pics.size()) + columns - 1) / columns;
  RgbImage sheet(w * std::min<int>(columns, int(pics.size())), h * rows);
  std::fill(sheet.rgb.begin(), sheet.rgb.end(), std::uint8_t(255));
  for (std::size_t k = 0; k < pics.size(); ++k) {
    SUPPLE_CHECK(pics[k].width == w && pics[k].height == h, "contact_sheet: pictures differ in size");
    const int ox = int(k % columns) * w, oy = int(k / columns) * h;
    for (int y = 0; y < h; ++y)
      std::copy_n(&pics[k].rgb[std::size_t(y) * w * 3], w * 3, &sheet.rgb[(std::size_t(oy + y) * sheet.width + ox) * 3]);
  }
  return sheet;
}

}  // namespace supple
