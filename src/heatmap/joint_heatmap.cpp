#include "heatmap/joint_heatmap.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.h"

namespace supple {

namespace {

struct ChannelAxes {
  // which spherical coordinate runs along rows / cols, its range, and whether it wraps
  int row_coord, col_coord;  // 0 rho, 1 theta, 2 phi
};
constexpr ChannelAxes kAxes[3] = {{2, 1}, {0, 2}, {1, 0}};
constexpr double kRange[3] = {1.0, M_PI, 2 * M_PI};

double coord(const Spherical& s, int c) { return c == 0 ? s.rho : c == 1 ? s.theta : s.phi; }

/// Continuous pixel position of coordinate value x along an axis of n pixels.
double to_pixel(double x, int c, int n) { return x / kRange[c] * n - 0.5; }
double from_pixel(double p, int c, int n) {
  double x = (p + 0.5) / n * kRange[c];
  if (c == 2) x = std::fmod(std::fmod(x, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
  return x;
}

/// Signed offset i - u, wrapped to the nearest copy when the axis is periodic.
double offset(double i, double u, int n, bool wrap) {
  double d = i - u;
  if (wrap) d -= n * std::round(d / n);
  return d;
}

/// Sub-pixel offset of a peak from three samples (log-parabola), in [-0.5, 0.5].
double refine(double a, double b, double c) {
  const double eps = 1e-12;
  const double la = std::log(std::max(a, eps)), lb = std::log(std::max(b, eps)), lc = std::log(std::max(c, eps));
  const double den = la - 2 * lb + lc;
  if (!(den < 0)) return 0;
  return std::clamp(0.5 * (la - lc) / den, -0.5, 0.5);
}

struct ChannelPeak {
  double row = 0, col = 0, value = 0;
};

/// Wrap-aware read access to one heatmap channel (0 outside a non-periodic axis).
struct ChannelView {
  const ImageStack& h;
  int c;
  bool wrap_r = kAxes[c].row_coord == 2, wrap_c = kAxes[c].col_coord == 2;
  const float* d = h.channel(c);

  double at(int rr, int cc) const {
    if (wrap_r) rr = (rr % h.rows + h.rows) % h.rows;
    if (wrap_c) cc = (cc % h.cols + h.cols) % h.cols;
    if (rr < 0 || rr >= h.rows || cc < 0 || cc >= h.cols) return 0.0;
    return d[std::size_t(rr) * h.cols + cc];
  }

  /// The peak at pixel (r, q) with its sub-pixel position (log-parabola per axis).
  ChannelPeak refined_peak(int r, int q) const {
    ChannelPeak p;
    p.value = at(r, q);
    p.row = r + ((wrap_r || (r > 0 && r + 1 < h.rows)) ? refine(at(r - 1, q), p.value, at(r + 1, q)) : 0.0);
    p.col = q + ((wrap_c || (q > 0 && q + 1 < h.cols)) ? refine(at(r, q - 1), p.value, at(r, q + 1)) : 0.0);
    return p;
  }
};

ChannelPeak channel_peak(const ImageStack& h, int c) {
  const float* d = h.channel(c);
  const std::size_t n = std::size_t(h.rows) * h.cols;
  const std::size_t k = std::size_t(std::max_element(d, d + n) - d);
  return ChannelView{h, c}.refined_peak(int(k / h.cols), int(k % h.cols));
}

}  // namespace

ImageStack joint_heatmap(const std::vector<Spherical>& joints, const HeatmapOptions& o) {
  SUPPLE_CHECK(o.rows > 0 && o.cols > 0 && o.sigma > 0, "joint_heatmap: bad options");
  ImageStack h(3, o.rows, o.cols);
  const double inv = 1.0 / (2 * o.sigma * o.sigma);
  const int reach = int(std::ceil(4 * o.sigma));
  for (const Spherical& j : joints)
    for (int c = 0; c < 3; ++c) {
      const int rc = kAxes[c].row_coord, cc = kAxes[c].col_coord;
      const double u = to_pixel(coord(j, rc), rc, o.rows), v = to_pixel(coord(j, cc), cc, o.cols);
      float* d = h.channel(c);
      for (int di = -reach; di <= reach; ++di) {
        int i = int(std::round(u)) + di;
        if (rc == 2) i = (i % o.rows + o.rows) % o.rows;
        else if (i < 0 || i >= o.rows) continue;
        const double du = offset(i, u, o.rows, rc == 2);
        for (int dj = -reach; dj <= reach; ++dj) {
          int k = int(std::round(v)) + dj;
          if (cc == 2) k = (k % o.cols + o.cols) % o.cols;
          else if (k < 0 || k >= o.cols) continue;
          const double dv = offset(k, v, o.cols, cc == 2);
          float& x = d[std::size_t(i) * o.cols + k];
          x = std::max(x, float(std::exp(-(du * du + dv * dv) * inv)));
        }
      }
    }
  return h;
}

namespace {

/// Heatmap value of channel c at the pixel nearest to the point s (0 outside the image).
double value_at(const ImageStack& h, int c, const Spherical& s) {
  const auto pixel = [](double x, int axis, int n) {
    int i = int(std::lround(to_pixel(x, axis, n)));
    if (axis == 2) return (i % n + n) % n;
    return std::clamp(i, 0, n - 1);
  };
  const int r = pixel(coord(s, kAxes[c].row_coord), kAxes[c].row_coord, h.rows);
  const int q = pixel(coord(s, kAxes[c].col_coord), kAxes[c].col_coord, h.cols);
  return h.channel(c)[std::size_t(r) * h.cols + q];
}

double score_of(const ImageStack& h, const Spherical& s) {
  return value_at(h, 0, s) + value_at(h, 1, s) + value_at(h, 2, s);
}

void set_coord(Spherical& s, int axis, double x) { (axis == 0 ? s.rho : axis == 1 ? s.theta : s.phi) = x; }

/// Local maxima (3 x 3, wrap-aware) of channel c of at least `floor`, strongest first, at most k.
std::vector<ChannelPeak> local_peaks(const ImageStack& h, int c, double floor, std::size_t k) {
  const ChannelView view{h, c};
  std::vector<ChannelPeak> peaks;
  for (int i = 0; i < h.rows; ++i)
    for (int j = 0; j < h.cols; ++j) {
      const double v = view.at(i, j);
      if (v < floor) continue;
      bool is_max = true;
      for (int di = -1; di <= 1 && is_max; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          if ((di || dj) && view.at(i + di, j + dj) > v) { is_max = false; break; }
      if (is_max) peaks.push_back(view.refined_peak(i, j));
    }
  std::stable_sort(peaks.begin(), peaks.end(), [](const ChannelPeak& a, const ChannelPeak& b) { return a.value > b.value; });
  if (peaks.size() > k) peaks.resize(k);
  return peaks;
}

bool excluded(const Spherical& s, const ExcludedRegion* region) {
  return region && (to_cartesian(s) - region->centre).norm() < region->radius;
}

Spherical clamped(const Spherical& s) { return {std::clamp(s.rho, 0.0, 1.0), std::clamp(s.theta, 0.0, M_PI), s.phi}; }

/// The point through a peak of channel c whose third coordinate maximises the sum of the two
/// other channels there (outside `region` when given); nullopt when every such point is excluded.
std::optional<Spherical> complete_peak(const ImageStack& h, int c, const ChannelPeak& peak, const ExcludedRegion* region) {
  const int rc = kAxes[c].row_coord, cc = kAxes[c].col_coord, t = 3 - rc - cc;
  Spherical s;
  set_coord(s, rc, from_pixel(peak.row, rc, h.rows));
  set_coord(s, cc, from_pixel(peak.col, cc, h.cols));
  const int others[2] = {(c + 1) % 3, (c + 2) % 3};
  const int n = kAxes[others[0]].row_coord == t ? h.rows : h.cols;
  std::vector<double> sum(n);
  for (int i = 0; i < n; ++i) {
    set_coord(s, t, from_pixel(i, t, n));
    sum[i] = excluded(clamped(s), region) ? -1.0 : value_at(h, others[0], s) + value_at(h, others[1], s);
  }
  const int best = int(std::max_element(sum.begin(), sum.end()) - sum.begin());
  if (sum[best] < 0) return std::nullopt;
  const bool wrap = t == 2;
  const auto at = [&](int i) { return wrap ? sum[(i % n + n) % n] : (i < 0 || i >= n ? 0.0 : sum[i]); };
  const double off = (wrap || (best > 0 && best + 1 < n)) ? refine(at(best - 1), sum[best], at(best + 1)) : 0.0;
  set_coord(s, t, from_pixel(best + off, t, n));
  return clamped(s);
}

/// How far parse_joint looks beyond Eqn. 8's point.
struct CandidateSearch {
  double floor = 0.25;                  ///< local maxima of at least this fraction of the channel's peak
  std::size_t peaks = 4;                ///< per channel, strongest first
  const ExcludedRegion* region = nullptr;
};

/// Eqn. 8's point (unless excluded), replaced by the best-supported candidate through the
/// channels' strongest local maxima when one scores higher.
std::optional<ParsedJoint> best_supported(const ImageStack& h, const CandidateSearch& search) {
  SUPPLE_CHECK(h.channels == 3 && h.rows > 0 && h.cols > 0, "parse_joint: expected a [3, H, W] heatmap");
  ChannelPeak p[3];
  for (int c = 0; c < 3; ++c) p[c] = channel_peak(h, c);
  // candidates for each coordinate: (channel, along rows?)
  double value[3] = {0, 0, 0}, best[3] = {-1, -1, -1};
  for (int c = 0; c < 3; ++c) {
    const int rc = kAxes[c].row_coord, cc = kAxes[c].col_coord;
    if (p[c].value > best[rc]) best[rc] = p[c].value, value[rc] = from_pixel(p[c].row, rc, h.rows);
    if (p[c].value > best[cc]) best[cc] = p[c].value, value[cc] = from_pixel(p[c].col, cc, h.cols);
  }
  std::optional<ParsedJoint> out;
  double top = -1;
  const Spherical eqn8 = clamped({value[0], value[1], value[2]});
  if (!excluded(eqn8, search.region)) {
    out = ParsedJoint{eqn8, (best[0] + best[1] + best[2]) / 3.0};
    top = score_of(h, eqn8);
  }
  // Eqn. 8 mixes coordinates of different blobs when the channels disagree; then a point that
  // all three channels support better, through one of the strongest peaks, replaces it.
  for (int c = 0; c < 3; ++c)
    for (const ChannelPeak& peak : local_peaks(h, c, search.floor * p[c].value, search.peaks)) {
      const std::optional<Spherical> s = complete_peak(h, c, peak, search.region);
      if (!s) continue;
      const double score = score_of(h, *s);
      if (score > top + 1e-6) {
        top = score;
        out = ParsedJoint{*s, score / 3.0};
      }
    }
  return out;
}

}  // namespace

ParsedJoint parse_joint(const ImageStack& h) { return *best_supported(h, {}); }

std::optional<ParsedJoint> parse_joint_outside(const ImageStack& h, const ExcludedRegion& region) {
  return best_supported(h, {0.1, 6, &region});
}

int count_peaks(const ImageStack& h, const PeakOptions& o) {
  int most = 0;
  for (int c = 0; c < 3; ++c) {
    const bool wrap_r = kAxes[c].row_coord == 2, wrap_c = kAxes[c].col_coord == 2;
    const float* d = h.channel(c);
    int n = 0;
    for (int i = 0; i < h.rows; ++i)
      for (int j = 0; j < h.cols; ++j) {
        const float v = d[std::size_t(i) * h.cols + j];
        if (v <= o.threshold) continue;
        bool is_max = true;
        for (int di = -o.radius; di <= o.radius && is_max; ++di)
          for (int dj = -o.radius; dj <= o.radius; ++dj) {
            if (!di && !dj) continue;
            int a = i + di, b = j + dj;
            if (wrap_r) a = (a % h.rows + h.rows) % h.rows;
            if (wrap_c) b = (b % h.cols + h.cols) % h.cols;
            if (a < 0 || a >= h.rows || b < 0 || b >= h.cols) continue;
            const float w = d[std::size_t(a) * h.cols + b];
            // ties: the first pixel in row-major order (after wrapping) is the peak
            if (w > v || (w == v && (a < i || (a == i && b < j)))) { is_max = false; break; }
          }
        n += is_max;
      }
    most = std::max(most, n);
  }
  return most;
}

}  // namespace supple
