#include "skeleton/view_combination.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "category/bone_lengths.h"
#include "category/category_layout.h"
#include "geometry/mirror_geometry.h"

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
  Skeleton out = first;
  const std::size_t v = views.size();
  std::vector<const Joint*> e(v);
  std::vector<double> scores(v);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < v; ++i) {
      e[i] = &views[i]->joints[from[i][j]];
      scores[i] = score(*views[i], from[i][j]);
    }
    // the estimate most others agree with (ties: the higher score), averaged with those
    std::size_t best = 0, best_support = 0;
    for (std::size_t i = 0; i < v; ++i) {
      std::size_t support = 0;
      for (std::size_t k = 0; k < v; ++k) support += (e[i]->pos - e[k]->pos).norm() < options.agreement;
      if (support > best_support || (support == best_support && scores[i] > scores[best])) best = i, best_support = support;
    }
    Vec3 sum = Vec3::Zero();
    double confidence = 0;
    for (std::size_t k = 0; k < v; ++k)
      if ((e[best]->pos - e[k]->pos).norm() < options.agreement) sum += e[k]->pos, confidence += e[k]->confidence;
    out.joints[j].pos = sum / double(best_support);
    out.joints[j].confidence = confidence / double(best_support);
  }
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
