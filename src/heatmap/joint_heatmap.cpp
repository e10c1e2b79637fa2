#include "heatmap/joint_heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <vector>

#include "core/errors.h"

namespace supple {

namespace {

/// A point's three coordinates in a frame: (rho, theta, phi) or (x, y, z).
using Coords = std::array<double, 3>;

struct ChannelAxes {
  int row_coord, col_coord;  // which coordinate runs along rows / cols
};

/// The pixel grids of a frame: per channel its two coordinates, per coordinate its range
/// [lo, lo + range] and whether it wraps.
struct FrameAxes {
  ChannelAxes axes[3];
  double lo[3], range[3];
  bool wrap[3];
};
constexpr FrameAxes kSpherical{{{2, 1}, {0, 2}, {1, 0}}, {0, 0, 0}, {1.0, M_PI, 2 * M_PI}, {false, false, true}};
constexpr FrameAxes kCartesian{{{1, 2}, {2, 0}, {0, 1}}, {-1, -1, -1}, {2, 2, 2}, {false, false, false}};

const FrameAxes& axes_of(HeatmapFrame f) { return f == HeatmapFrame::cartesian ? kCartesian : kSpherical; }

Coords coords_of(const Spherical& s, HeatmapFrame f) {
  if (f == HeatmapFrame::spherical) return {s.rho, s.theta, s.phi};
  const Vec3 p = to_cartesian(s);
  return {p.x(), p.y(), p.z()};
}
Spherical spherical_of(const Coords& c, HeatmapFrame f) {
  if (f == HeatmapFrame::spherical) return {c[0], c[1], c[2]};
  return to_spherical(Vec3(c[0], c[1], c[2]));
}
Vec3 point_of(const Coords& c, HeatmapFrame f) {
  return f == HeatmapFrame::cartesian ? Vec3(c[0], c[1], c[2]) : to_cartesian(Spherical{c[0], c[1], c[2]});
}

/// Continuous pixel position of coordinate value x along an axis of n pixels.
double to_pixel(const FrameAxes& a, double x, int c, int n) { return (x - a.lo[c]) / a.range[c] * n - 0.5; }
/// Coordinate k's value x brought into its range when the axis is periodic.
double wrapped(const FrameAxes& a, double x, int k) {
  return a.wrap[k] ? a.lo[k] + std::fmod(std::fmod(x - a.lo[k], a.range[k]) + a.range[k], a.range[k]) : x;
}
double from_pixel(const FrameAxes& a, double p, int c, int n) { return wrapped(a, (p + 0.5) / n * a.range[c] + a.lo[c], c); }

/// Signed offset i - u, wrapped to the nearest copy when the axis is periodic.
double offset(double i, double u, int n, bool wrap) {
  double d = i - u;
  if (wrap) d -= n * std::round(d / n);
  return d;
}

/// The parabola through the logs of three samples at -1, 0, 1 (exact for a sampled Gaussian).
struct LogParabola {
  double vertex = 0;     ///< its vertex, pixels from the middle sample (meaningful when peaked)
  double curvature = 0;  ///< its second difference: < 0 at a peak, -1 / sigma^2 for a Gaussian
  bool peaked = false;   ///< curvature < 0 (never so when the middle sample is at the floor)
};
LogParabola log_parabola(double a, double b, double c) {
  constexpr double eps = 1e-12;
  const double la = std::log(std::max(a, eps)), lb = std::log(std::max(b, eps)), lc = std::log(std::max(c, eps));
  LogParabola p;
  p.curvature = la - 2 * lb + lc;
  p.peaked = p.curvature < 0;
  if (p.peaked) p.vertex = 0.5 * (la - lc) / p.curvature;
  return p;
}

/// Sub-pixel offset of a peak from three samples (log-parabola), in [-0.5, 0.5].
double refine(double a, double b, double c) {
  const LogParabola p = log_parabola(a, b, c);
  return p.peaked ? std::clamp(p.vertex, -0.5, 0.5) : 0.0;
}

struct ChannelPeak {
  double row = 0, col = 0, value = 0;
};

/// Wrap-aware read access to one heatmap channel (0 outside a non-periodic axis).
struct ChannelView {
  const ImageStack& h;
  int c;
  const FrameAxes& a;
  bool wrap_r = a.wrap[a.axes[c].row_coord], wrap_c = a.wrap[a.axes[c].col_coord];
  const float* d = h.channel(c);

  /// Wraps (rr, cc) along the periodic axes; false when it lies outside a non-periodic one.
  bool wrapped(int& rr, int& cc) const {
    if (wrap_r) rr = (rr % h.rows + h.rows) % h.rows;
    if (wrap_c) cc = (cc % h.cols + h.cols) % h.cols;
    return rr >= 0 && rr < h.rows && cc >= 0 && cc < h.cols;
  }

  double at(int rr, int cc) const { return wrapped(rr, cc) ? d[std::size_t(rr) * h.cols + cc] : 0.0; }

  /// Whether pixel (i, j) is a maximum of its (2 radius + 1)² window (neighbours outside the
  /// image ignored). With `first_of_ties`, an equal neighbour earlier in row-major order (after
  /// wrapping) is the peak instead, so a plateau counts once.
  bool is_local_max(int i, int j, int radius, bool first_of_ties) const {
    const double v = at(i, j);
    for (int di = -radius; di <= radius; ++di)
      for (int dj = -radius; dj <= radius; ++dj) {
        int a = i + di, b = j + dj;
        if ((!di && !dj) || !wrapped(a, b)) continue;
        const double w = d[std::size_t(a) * h.cols + b];
        if (w > v || (first_of_ties && w == v && (a < i || (a == i && b < j)))) return false;
      }
    return true;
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

ChannelPeak channel_peak(const ImageStack& h, int c, const FrameAxes& a) {
  const float* d = h.channel(c);
  const std::size_t n = std::size_t(h.rows) * h.cols;
  const std::size_t k = std::size_t(std::max_element(d, d + n) - d);
  return ChannelView{h, c, a}.refined_peak(int(k / h.cols), int(k % h.cols));
}

}  // namespace

ImageStack joint_heatmap(const std::vector<Spherical>& joints, const HeatmapOptions& o) {
  SUPPLE_CHECK(o.rows > 0 && o.cols > 0 && o.sigma > 0, "joint_heatmap: bad options");
  const FrameAxes& a = axes_of(o.frame);
  ImageStack h(3, o.rows, o.cols);
  const double inv = 1.0 / (2 * o.sigma * o.sigma);
  const int reach = int(std::ceil(4 * o.sigma));
  for (const Spherical& s : joints) {
    const Coords j = coords_of(s, o.frame);
    for (int c = 0; c < 3; ++c) {
      const int rc = a.axes[c].row_coord, cc = a.axes[c].col_coord;
      const bool wr = a.wrap[rc], wc = a.wrap[cc];
      const double u = to_pixel(a, j[rc], rc, o.rows), v = to_pixel(a, j[cc], cc, o.cols);
      float* d = h.channel(c);
      for (int di = -reach; di <= reach; ++di) {
        int i = int(std::round(u)) + di;
        if (wr) i = (i % o.rows + o.rows) % o.rows;
        else if (i < 0 || i >= o.rows) continue;
        const double du = offset(i, u, o.rows, wr);
        for (int dj = -reach; dj <= reach; ++dj) {
          int k = int(std::round(v)) + dj;
          if (wc) k = (k % o.cols + o.cols) % o.cols;
          else if (k < 0 || k >= o.cols) continue;
          const double dv = offset(k, v, o.cols, wc);
          float& x = d[std::size_t(i) * o.cols + k];
          x = std::max(x, float(std::exp(-(du * du + dv * dv) * inv)));
        }
      }
    }
  }
  return h;
}

namespace {

/// The frame's grids with the heatmap being parsed.
struct FrameMaps {
  const ImageStack& h;
  HeatmapFrame frame;
  const FrameAxes& a = axes_of(frame);

  /// Heatmap value of channel c at the pixel nearest to the point x (clamped to the image).
  double value_at(int c, const Coords& x) const {
    const auto pixel = [&](int axis, int n) {
      const int i = int(std::lround(to_pixel(a, x[axis], axis, n)));
      return a.wrap[axis] ? (i % n + n) % n : std::clamp(i, 0, n - 1);
    };
    const int r = pixel(a.axes[c].row_coord, h.rows), q = pixel(a.axes[c].col_coord, h.cols);
    return h.channel(c)[std::size_t(r) * h.cols + q];
  }
  double score_of(const Coords& x) const { return value_at(0, x) + value_at(1, x) + value_at(2, x); }

  /// The point with every non-periodic coordinate clamped to its range.
  Coords clamped(Coords x) const {
    for (int k = 0; k < 3; ++k)
      if (!a.wrap[k]) x[k] = std::clamp(x[k], a.lo[k], a.lo[k] + a.range[k]);
    return x;
  }
};

/// Local maxima (3 x 3, wrap-aware) of channel c of at least `floor`, strongest first, at most k.
std::vector<ChannelPeak> local_peaks(const FrameMaps& m, int c, double floor, std::size_t k) {
  const ChannelView view{m.h, c, m.a};
  std::vector<ChannelPeak> peaks;
  for (int i = 0; i < m.h.rows; ++i)
    for (int j = 0; j < m.h.cols; ++j) {
      if (view.at(i, j) >= floor && view.is_local_max(i, j, 1, false)) peaks.push_back(view.refined_peak(i, j));
    }
  std::stable_sort(peaks.begin(), peaks.end(), [](const ChannelPeak& a, const ChannelPeak& b) { return a.value > b.value; });
  if (peaks.size() > k) peaks.resize(k);
  return peaks;
}

bool excluded(const FrameMaps& m, const Coords& x, const ExcludedRegion* region) {
  return region && (point_of(x, m.frame) - region->centre).norm() < region->radius;
}

/// The point through a peak of channel c whose third coordinate maximises the sum of the two
/// other channels there (outside `region` when given); nullopt when every such point is excluded.
std::optional<Coords> complete_peak(const FrameMaps& m, int c, const ChannelPeak& peak, const ExcludedRegion* region) {
  const FrameAxes& a = m.a;
  const int rc = a.axes[c].row_coord, cc = a.axes[c].col_coord, t = 3 - rc - cc;
  Coords x{};
  x[rc] = from_pixel(a, peak.row, rc, m.h.rows);
  x[cc] = from_pixel(a, peak.col, cc, m.h.cols);
  const int others[2] = {(c + 1) % 3, (c + 2) % 3};
  const int n = a.axes[others[0]].row_coord == t ? m.h.rows : m.h.cols;
  std::vector<double> sum(n);
  for (int i = 0; i < n; ++i) {
    x[t] = from_pixel(a, i, t, n);
    sum[i] = excluded(m, m.clamped(x), region) ? -1.0 : m.value_at(others[0], x) + m.value_at(others[1], x);
  }
  const int best = int(std::max_element(sum.begin(), sum.end()) - sum.begin());
  if (sum[best] < 0) return std::nullopt;
  const bool wrap = a.wrap[t];
  const auto at = [&](int i) { return wrap ? sum[(i % n + n) % n] : (i < 0 || i >= n ? 0.0 : sum[i]); };
  const double off = (wrap || (best > 0 && best + 1 < n)) ? refine(at(best - 1), sum[best], at(best + 1)) : 0.0;
  x[t] = from_pixel(a, best + off, t, n);
  return m.clamped(x);
}

/// How far parse_joint looks beyond Eqn. 8's point.
struct CandidateSearch {
  double floor = 0.25;                  ///< local maxima of at least this fraction of the channel's peak
  std::size_t peaks = 4;                ///< per channel, strongest first
  const ExcludedRegion* region = nullptr;
};

/// A point through one of a channel's strongest local maxima, with its three channels' sum and
/// that maximum's rank among its channel's (0: the strongest).
struct Completion {
  Coords x;
  double score;
  std::size_t rank;
};

/// The points through each channel's `search.peaks` strongest local maxima of at least
/// `search.floor` times its peak, completed along the third axis outside `search.region`;
/// channel by channel, strongest peak first. `p`: the channels' peaks.
std::vector<Completion> peak_completions(const FrameMaps& m, const ChannelPeak (&p)[3], const CandidateSearch& search) {
  std::vector<Completion> out;
  for (int c = 0; c < 3; ++c) {
    const std::vector<ChannelPeak> peaks = local_peaks(m, c, search.floor * p[c].value, search.peaks);
    for (std::size_t k = 0; k < peaks.size(); ++k)
      if (const std::optional<Coords> x = complete_peak(m, c, peaks[k], search.region))
        out.push_back({*x, m.score_of(*x), k});
  }
  return out;
}

/// Checks the [3, H, W] shape and returns the channels' peaks.
void channel_peaks(const FrameMaps& m, ChannelPeak (&p)[3]) {
  const ImageStack& h = m.h;
  SUPPLE_CHECK(h.channels == 3 && h.rows > 0 && h.cols > 0, "parse_joint: expected a [3, H, W] heatmap");
  for (int c = 0; c < 3; ++c) p[c] = channel_peak(h, c, m.a);
}

/// Eqn. 8's point from the channels' peaks `p` (unless inside `region`), replaced by the
/// best-supported of `completions` when one scores higher.
std::optional<ParsedJoint> best_supported(const FrameMaps& m, const ChannelPeak (&p)[3],
                                          const std::vector<Completion>& completions, const ExcludedRegion* region) {
  const ImageStack& h = m.h;
  const FrameAxes& a = m.a;
  // candidates for each coordinate: (channel, along rows?)
  Coords value{};
  double best[3] = {-1, -1, -1};
  for (int c = 0; c < 3; ++c) {
    const int rc = a.axes[c].row_coord, cc = a.axes[c].col_coord;
    if (p[c].value > best[rc]) best[rc] = p[c].value, value[rc] = from_pixel(a, p[c].row, rc, h.rows);
    if (p[c].value > best[cc]) best[cc] = p[c].value, value[cc] = from_pixel(a, p[c].col, cc, h.cols);
  }
  std::optional<ParsedJoint> out;
  double top = -1;
  const Coords eqn8 = m.clamped(value);
  if (!excluded(m, eqn8, region)) {
    out = ParsedJoint{spherical_of(eqn8, m.frame), (best[0] + best[1] + best[2]) / 3.0};
    top = m.score_of(eqn8);
  }
  // Eqn. 8 mixes coordinates of different blobs when the channels disagree; then a point that
  // all three channels support better, through one of the strongest peaks, replaces it.
  for (const Completion& q : completions) {
    if (q.score > top + 1e-6) {
      top = q.score;
      out = ParsedJoint{spherical_of(q.x, m.frame), q.score / 3.0};
    }
  }
  return out;
}

std::optional<ParsedJoint> best_supported(const FrameMaps& m, const CandidateSearch& search) {
  ChannelPeak p[3];
  channel_peaks(m, p);
  return best_supported(m, p, peak_completions(m, p, search), search.region);
}

/// The completions as joints, strongest first, each farther than `merge` from every stronger one.
std::vector<ParsedJoint> distinct_candidates(const std::vector<Completion>& completions, double merge, HeatmapFrame frame) {
  std::vector<ParsedJoint> all;
  for (const Completion& q : completions) all.push_back({spherical_of(q.x, frame), q.score / 3.0});
  std::stable_sort(all.begin(), all.end(), [](const ParsedJoint& a, const ParsedJoint& b) { return a.confidence > b.confidence; });
  std::vector<ParsedJoint> out;
  for (const ParsedJoint& q : all) {
    const Vec3 x = to_cartesian(q.position);
    if (std::none_of(out.begin(), out.end(), [&](const ParsedJoint& o) { return (to_cartesian(o.position) - x).norm() < merge; }))
      out.push_back(q);
  }
  return out;
}

}  // namespace

ParsedJoint refine_joint(const ImageStack& h, const ParsedJoint& start, double max_pixels, HeatmapFrame frame) {
  SUPPLE_CHECK(h.channels == 3 && h.rows > 0 && h.cols > 0, "refine_joint: expected a [3, H, W] heatmap");
  const FrameAxes& a = axes_of(frame);
  const Coords x0 = coords_of(start.position, frame);
  Coords x = x0;
  const auto pixels = [&](int c, int k) { return a.axes[c].row_coord == k ? h.rows : h.cols; };
  for (int round = 0; round < 3; ++round) {
    for (int k = 0; k < 3; ++k) {
      double sum_w = 0, sum_wd = 0;
      for (int c = 0; c < 3; ++c) {
        const int rc = a.axes[c].row_coord, cc = a.axes[c].col_coord;
        if (rc != k && cc != k) continue;
        const ChannelView view{h, c, a};
        const int n = pixels(c, k);
        const double u = to_pixel(a, x[k], k, n);
        const int i = int(std::lround(u));
        if (!a.wrap[k] && (i < 1 || i + 1 >= n)) continue;
        const int other = rc == k ? cc : rc;
        const int j = int(std::lround(to_pixel(a, x[other], other, pixels(c, other))));
        const auto at = [&](int along) { return rc == k ? view.at(along, j) : view.at(j, along); };
        const LogParabola p = log_parabola(at(i - 1), at(i), at(i + 1));
        if (!p.peaked) continue;
        const double vertex = std::clamp(p.vertex, -1.0, 1.0);
        const double per_pixel = a.range[k] / n;  // coordinate units per pixel
        const double w = -p.curvature / (per_pixel * per_pixel);
        sum_w += w;
        sum_wd += w * (offset(i + vertex, u, n, a.wrap[k]) * per_pixel);
      }
      if (sum_w > 0) x[k] = wrapped(a, x[k] + sum_wd / sum_w, k);
    }
    x = FrameMaps{h, frame}.clamped(x);
  }
  const int finest = std::max(h.rows, h.cols);
  for (int k = 0; k < 3; ++k) {
    const double moved = offset(to_pixel(a, x[k], k, finest), to_pixel(a, x0[k], k, finest), finest, a.wrap[k]);
    if (std::abs(moved) > max_pixels) return start;
  }
  return {spherical_of(x, frame), start.confidence};
}

ParsedJoint parse_joint(const ImageStack& h, HeatmapFrame frame) { return *best_supported({h, frame}, {}); }

std::optional<ParsedJoint> parse_joint_outside(const ImageStack& h, const ExcludedRegion& region, HeatmapFrame frame) {
  return best_supported({h, frame}, {0.1, 6, &region});
}

std::vector<ParsedJoint> joint_candidates(const ImageStack& h, double floor, std::size_t peaks, double merge,
                                          HeatmapFrame frame) {
  const FrameMaps m{h, frame};
  ChannelPeak p[3];
  channel_peaks(m, p);
  return distinct_candidates(peak_completions(m, p, {floor, peaks, nullptr}), merge, frame);
}

JointParse parse_joint_with_candidates(const ImageStack& h, double merge, HeatmapFrame frame) {
  const FrameMaps m{h, frame};
  ChannelPeak p[3];
  channel_peaks(m, p);
  // one search through the candidates' peaks; parse_joint's are the strongest of them
  const CandidateSearch parse;
  const std::vector<Completion> wide =
      peak_completions(m, p, {parse.floor, std::max(parse.peaks, kCandidatePeaks), nullptr});
  std::vector<Completion> own;
  std::copy_if(wide.begin(), wide.end(), std::back_inserter(own), [&](const Completion& q) { return q.rank < parse.peaks; });
  return {*best_supported(m, p, own, nullptr), distinct_candidates(wide, merge, frame)};
}

int count_peaks(const ImageStack& h, const PeakOptions& o, HeatmapFrame frame) {
  const FrameAxes& ax = axes_of(frame);
  int most = 0;
  for (int c = 0; c < 3; ++c) {
    const ChannelView view{h, c, ax};
    int n = 0;
    for (int i = 0; i < h.rows; ++i)
      for (int j = 0; j < h.cols; ++j) n += view.at(i, j) > o.threshold && view.is_local_max(i, j, o.radius, true);
    most = std::max(most, n);
  }
  return most;
}

}  // namespace supple
