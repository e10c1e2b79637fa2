#include "skinning/skin_weights.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

#include "core/errors.h"
#include "geometry/triangle_distance.h"

namespace supple {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Segment {
  Vec3 a, b;
};

double segment_distance(const Vec3& p, const Segment& s) { return (p - closest_point_on_segment(p, s.a, s.b)).norm(); }

/// The bone segments of every joint (see the header).
std::vector<std::vector<Segment>> joint_bones(const Skeleton& sk) {
  const int J = int(sk.joints.size());
  std::vector<std::vector<Segment>> bones(J);
  for (int j = 0; j < J; ++j) {
    const int p = sk.joints[j].parent;
    if (p >= 0) bones[p].push_back({sk.joints[p].pos, sk.joints[j].pos});
  }
  for (int j = 0; j < J; ++j) {
    if (!bones[j].empty()) continue;
    const int p = sk.joints[j].parent;
    const Vec3 tip = p >= 0 ? Vec3(sk.joints[j].pos + 0.5 * (sk.joints[j].pos - sk.joints[p].pos)) : sk.joints[j].pos;
    bones[j].push_back({sk.joints[j].pos, tip});
  }
  return bones;
}

/// A dense voxel grid over the mesh with a two-voxel empty border.
class VoxelGrid {
 public:
  VoxelGrid(const Mesh& mesh, const Skeleton& sk, int resolution) {
    Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    for (const Vec3& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    for (const Joint& j : sk.joints) lo = lo.cwiseMin(j.pos), hi = hi.cwiseMax(j.pos);
    h_ = std::max((hi - lo).maxCoeff(), 1e-9) / resolution;
    origin_ = lo - Vec3::Constant(2 * h_);
    for (int a = 0; a < 3; ++a) n_[a] = int(std::ceil((hi[a] - lo[a]) / h_)) + 5;
    solid_.assign(size(), 0);
    mark_surface(mesh);
    fill_inside();
  }

  double voxel() const { return h_; }
  std::size_t size() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }
  bool solid(std::size_t k) const { return solid_[k] != 0; }
  std::size_t index(int x, int y, int z) const { return (std::size_t(z) * n_[1] + y) * n_[0] + x; }
  std::array<int, 3> cell(const Vec3& p) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor((p[a] - origin_[a]) / h_)), 0, n_[a] - 1);
    return c;
  }
  std::size_t index(const Vec3& p) const {
    const auto c = cell(p);
    return index(c[0], c[1], c[2]);
  }
  Vec3 center(std::size_t k) const {
    const int x = int(k % n_[0]), y = int(k / n_[0] % n_[1]), z = int(k / (std::size_t(n_[0]) * n_[1]));
    return origin_ + h_ * Vec3(x + 0.5, y + 0.5, z + 0.5);
  }

  /// Geodesic distance through the solid from the voxels the segments pass through (or, when
  /// they miss the solid, from the solid voxel nearest to their first point).
  std::vector<double> distances(const std::vector<Segment>& bones) const {
    std::vector<double> d(size(), kInf);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (const Segment& s : bones) {
      const int steps = int(std::ceil((s.b - s.a).norm() / (0.5 * h_))) + 1;
      for (int i = 0; i <= steps; ++i) {
        const Vec3 p = s.a + (s.b - s.a) * (double(i) / steps);
        const std::size_t k = index(p);
        if (!solid_[k] || d[k] == 0) continue;
        d[k] = 0;
        queue.push({0.0, k});
      }
    }
    if (queue.empty()) {
      std::size_t best = 0;
      double best_d = kInf;
      for (std::size_t k = 0; k < size(); ++k)
        if (solid_[k]) {
          const double e = (center(k) - bones.front().a).squaredNorm();
          if (e < best_d) best_d = e, best = k;
        }
      if (best_d == kInf) return d;
      d[best] = std::sqrt(best_d);
      queue.push({d[best], best});
    }
    while (!queue.empty()) {
      const auto [dk, k] = queue.top();
      queue.pop();
      if (dk > d[k]) continue;
      const int x = int(k % n_[0]), y = int(k / n_[0] % n_[1]), z = int(k / (std::size_t(n_[0]) * n_[1]));
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int X = x + dx, Y = y + dy, Z = z + dz;
            if (X < 0 || Y < 0 || Z < 0 || X >= n_[0] || Y >= n_[1] || Z >= n_[2]) continue;
            const std::size_t m = index(X, Y, Z);
            if (!solid_[m]) continue;
            const double nd = dk + h_ * std::sqrt(double(dx * dx + dy * dy + dz * dz));
            if (nd < d[m]) d[m] = nd, queue.push({nd, m});
          }
    }
    return d;
  }

 private:
  double h_ = 1;
  Vec3 origin_;
  std::array<int, 3> n_{};
  std::vector<std::uint8_t> solid_;

  void mark_surface(const Mesh& mesh) {
    for (const Triangle& t : mesh.faces) {
      const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
      const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
      const int n = int(std::ceil(longest / (0.5 * h_))) + 1;
      for (int i = 0; i <= n; ++i)
        for (int k = 0; i + k <= n; ++k) solid_[index(a + (b - a) * (double(i) / n) + (c - a) * (double(k) / n))] = 1;
    }
    for (const Vec3& v : mesh.vertices) solid_[index(v)] = 1;
  }

  /// Everything a 6-connected fill from the border cannot reach becomes solid.
  void fill_inside() {
    std::vector<std::uint8_t> outside(size(), 0);
    std::vector<std::size_t> stack = {0};
    outside[0] = 1;
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      const int x = int(k % n_[0]), y = int(k / n_[0] % n_[1]), z = int(k / (std::size_t(n_[0]) * n_[1]));
      const int nb[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n_[0] || q[1] >= n_[1] || q[2] >= n_[2]) continue;
        const std::size_t m = index(q[0], q[1], q[2]);
        if (solid_[m] || outside[m]) continue;
        outside[m] = 1;
        stack.push_back(m);
      }
    }
    for (std::size_t k = 0; k < size(); ++k)
      if (!outside[k]) solid_[k] = 1;
  }
};

}  // namespace

SkinWeights compute_skin_weights(const Mesh& mesh, const Skeleton& sk, const SkinOptions& o) {
  SUPPLE_CHECK(!sk.joints.empty(), "compute_skin_weights: the skeleton has no joints");
  SUPPLE_CHECK(o.resolution >= 4 && o.resolution <= 1024, "compute_skin_weights: resolution must be in [4, 1024]");
  SUPPLE_CHECK(o.max_influences >= 1 && o.max_influences <= 4, "compute_skin_weights: max_influences must be in [1, 4]");
  SUPPLE_CHECK(o.falloff > 0, "compute_skin_weights: falloff must be positive");
  const int J = int(sk.joints.size());
  const std::size_t V = mesh.num_vertices();
  const auto bones = joint_bones(sk);
  const VoxelGrid grid(mesh, sk, o.resolution);
  // joints marked unweighted (helpers, IK targets) get no influence, unless no joint is weighted
  std::vector<char> bound(J, 0);
  bool any = false;
  for (int j = 0; j < J; ++j) {
    bound[j] = sk.joints[j].weighted;
    any = any || sk.joints[j].weighted;
  }
  if (!any) std::fill(bound.begin(), bound.end(), 1);
  std::vector<std::vector<double>> dist(J);
  tbb::parallel_for(0, J, [&](int j) { dist[j] = bound[j] ? grid.distances(bones[j]) : std::vector<double>(); });

  SkinWeights w;
  w.joints.assign(V, {0, 0, 0, 0});
  w.weights.assign(V, {0, 0, 0, 0});
  tbb::parallel_for(std::size_t(0), V, [&](std::size_t v) {
    const Vec3& p = mesh.vertices[v];
    const std::size_t k = grid.index(p);
    std::vector<double> d(J);
    bool reached = false;
    for (int j = 0; j < J; ++j) reached |= std::isfinite(d[j] = bound[j] ? dist[j][k] : kInf);
    if (!reached)  // a component no bone reaches: Euclidean distance to the bones
      for (int j = 0; j < J; ++j) {
        d[j] = kInf;
        if (bound[j])
          for (const Segment& s : bones[j]) d[j] = std::min(d[j], segment_distance(p, s));
      }
    std::vector<int> order(J);
    std::iota(order.begin(), order.end(), 0);
    const int n = std::min(o.max_influences, J);
    std::partial_sort(order.begin(), order.begin() + n, order.end(), [&](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
    double raw[4] = {0, 0, 0, 0}, total = 0;
    for (int i = 0; i < n; ++i)
      if (std::isfinite(d[order[i]])) total += raw[i] = std::pow(d[order[i]] + grid.voxel(), -o.falloff);
    for (int i = 0; i < n; ++i) {
      w.joints[v][i] = order[i];
      w.weights[v][i] = total > 0 ? float(raw[i] / total) : (i == 0 ? 1.0f : 0.0f);
    }
    // float rounding: make the sum exactly representable as 1 by folding the residue into the largest
    float sum = 0;
    for (int i = 1; i < 4; ++i) sum += w.weights[v][i];
    w.weights[v][0] = 1.0f - sum;
  });
  return w;
}

}  // namespace supple
