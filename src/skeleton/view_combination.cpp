#include "skeleton/view_combination.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "category/bone_lengths.h"
#include "category/category_layout.h"
#include "geometry/mirror_geometry.h"
#include "skeleton/joint_map_skeleton.h"

namespace supple {

namespace {

/// Per joint of `s`, the prior length of its bone to its parent (nullopt: no prior), by name
/// through the layout of s.category.
std::vector<std::optional<BoneLength>> priors_by_joint(const Skeleton& s) {
  std::vector<std::optional<BoneLength>> out(s.joints.size());
  const std::optional<Category> c = find_category(s.category);
  if (!c) return out;
  const CategoryLayout layout = category_layout(*c);
  const std::vector<BoneLength> lengths = bone_lengths(*c);
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const int i = layout.find_joint(s.joints[j].name);
    if (i >= 0 && lengths[i].median > 0) out[j] = lengths[i];
  }
  return out;
}

/// Sum of squared z-scores of the bones joint k makes with its parent and children in s.
double bone_misfit(const Skeleton& s, std::size_t k, const std::vector<std::optional<BoneLength>>& priors) {
  const std::size_t n = s.joints.size();
  const auto z2 = [&](std::size_t child) {
    const int p = s.joints[child].parent;
    if (p < 0 || std::size_t(p) >= n || !priors[child]) return 0.0;
    const double z = bone_z(*priors[child], (s.joints[child].pos - s.joints[p].pos).norm());
    return z * z;
  };
  double sum = z2(k);
  for (std::size_t c = 0; c < n; ++c)
    if (s.joints[c].parent == int(k)) sum += z2(c);
  return sum;
}

/// One estimate of a joint with the estimates that agree with it: how many (itself included),
/// its score, their mean position and confidence.
struct Cluster {
  std::size_t support = 0;
  double score = 0;
  Vec3 mean = Vec3::Zero();
  double confidence = 0;
};

/// The order of clusters, best first: the most in agreement; ties: the higher score.
bool better_cluster(const Cluster& a, const Cluster& b) {
  return a.support != b.support ? a.support > b.support : a.score > b.score;
}

/// In the layout's alike groups without mirror pairs (a hand's fingers), a joint past its
/// branch's first whose best cluster lies within kLikeSeparation of another branch's joint
/// already placed takes its next cluster that does not; joints with the most support placed
/// first. `pick`: per joint, the index into its (best-first) clusters.
void keep_like_joints_apart(const Skeleton& s, const std::vector<std::vector<Cluster>>& clusters, std::vector<std::size_t>& pick) {
  const std::optional<Category> c = find_category(s.category);
  if (!c) return;
  const CategoryLayout layout = category_layout(*c);
  const std::vector<int> mirror = mirror_joints(layout);
  for (const std::vector<int>& group : layout.alike_branches) {
    // (skeleton joint, branch) of the group's joints past their branch's first found in s
    struct Member {
      std::size_t joint;
      int branch;
    };
    std::vector<Member> members;
    bool holds_pair = false;
    for (int b : group)
      for (int j : layout.branches[b].joints) {
        holds_pair = holds_pair || mirror[j] != j;
        const int k = s.find_joint(layout.joint_names[j]);
        if (k >= 0 && !clusters[k].empty() && j != layout.branches[b].joints.front()) members.push_back({std::size_t(k), b});
      }
    if (holds_pair) continue;  // a quadruped's legs: left and right stand close at times
    std::stable_sort(members.begin(), members.end(), [&](const Member& a, const Member& b) {
      return better_cluster(clusters[a.joint].front(), clusters[b.joint].front());
    });
    std::vector<std::pair<Vec3, int>> placed;  // position, branch
    for (const Member& m : members) {
      const auto clear = [&](const Cluster& x) {
        return std::all_of(placed.begin(), placed.end(), [&](const std::pair<Vec3, int>& p) {
          return p.second == m.branch || (x.mean - p.first).norm() >= kLikeSeparation;
        });
      };
      const std::vector<Cluster>& options = clusters[m.joint];
      std::size_t k = 0;
      while (k < options.size() && !clear(options[k])) ++k;
      pick[m.joint] = k < options.size() ? k : 0;
      placed.push_back({options[pick[m.joint]].mean, m.branch});
    }
  }
}

}  // namespace

Skeleton combine_view_estimates(const std::vector<Skeleton>& estimates, const ViewCombineOptions& options) {
  if (estimates.empty()) return {};
  const Skeleton& first = estimates.front();
  const std::size_t n = first.joints.size();
  // of each estimate with the first's joints (by name), the joint standing for each of the
  // first's: of a left/right pair, the one nearer the first's
  std::vector<const Skeleton*> views;
  std::vector<std::vector<std::size_t>> from;
  for (const Skeleton& e : estimates) {
    bool same = e.joints.size() == n;
    for (std::size_t j = 0; same && j < n; ++j) same = first.joints[j].name == e.joints[j].name;
    if (!same) continue;
    std::vector<std::size_t> f(n);
    std::vector<double> d(n);
    for (std::size_t j = 0; j < n; ++j) {
      f[j] = j;
      const int m = first.find_joint(mirrored_name(first.joints[j].name));
      if (m >= 0 && std::size_t(m) != j &&
          crossed_matching_is_shorter(first.joints[j].pos, first.joints[m].pos, e.joints[j].pos, e.joints[m].pos))
        f[j] = std::size_t(m);
      d[j] = (e.joints[f[j]].pos - first.joints[j].pos).norm();
    }
    if (n > 0) {
      std::nth_element(d.begin(), d.begin() + n / 2, d.end());
      if (d[n / 2] > options.reading) continue;  // another reading of the shape
    }
    views.push_back(&e);
    from.push_back(std::move(f));
  }
  const std::vector<std::optional<BoneLength>> priors = priors_by_joint(first);
  const auto score = [&](const Skeleton& s, std::size_t k) {
    return std::log(std::max(s.joints[k].confidence, 1e-6)) - options.bone_weight * bone_misfit(s, k, priors);
  };
  // per joint, the estimates' clusters: each estimate with those agreeing with it, best first
  // (the most in agreement; ties: the higher score)
  const std::size_t v = views.size();
  std::vector<std::vector<Cluster>> clusters(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<const Joint*> e(v);
    for (std::size_t i = 0; i < v; ++i) e[i] = &views[i]->joints[from[i][j]];
    for (std::size_t i = 0; i < v; ++i) {
      Cluster c{0, score(*views[i], from[i][j]), Vec3::Zero(), 0};
      for (std::size_t k = 0; k < v; ++k)
        if ((e[i]->pos - e[k]->pos).norm() < options.agreement) ++c.support, c.mean += e[k]->pos, c.confidence += e[k]->confidence;
      c.mean /= double(c.support);
      c.confidence /= double(c.support);
      clusters[j].push_back(c);
    }
    std::stable_sort(clusters[j].begin(), clusters[j].end(), better_cluster);
  }
  std::vector<std::size_t> pick(n, 0);
  if (options.keep_like_apart) keep_like_joints_apart(first, clusters, pick);
  Skeleton out = first;
  for (std::size_t j = 0; j < n; ++j)
    if (!clusters[j].empty()) out.joints[j].pos = clusters[j][pick[j]].mean, out.joints[j].confidence = clusters[j][pick[j]].confidence;
  return out;
}

void uncross_mirror_pairs(Skeleton& s) {
  const std::size_t n = s.joints.size();
  std::vector<int> parents;
  for (const Joint& j : s.joints) parents.push_back(j.parent);
  for (int j : parents_first(parents)) {
    const int m = s.find_joint(mirrored_name(s.joints[j].name));
    if (m <= j) continue;
    Joint &a = s.joints[j], &b = s.joints[m];
    if (a.parent < 0 || b.parent < 0 || a.parent == b.parent || std::size_t(a.parent) >= n || std::size_t(b.parent) >= n)
      continue;
    if (crossed_matching_is_shorter(s.joints[a.parent].pos, s.joints[b.parent].pos, a.pos, b.pos)) {
      std::swap(a.pos, b.pos);
      std::swap(a.confidence, b.confidence);
    }
  }
}

}  // namespace supple
