#include "skeleton/mirror_pass.h"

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

Skeleton average_with_mirror_pass(const Skeleton& first, const Skeleton& second, double bone_weight) {
  const std::size_t n = first.joints.size();
  if (second.joints.size() != n) return first;
  for (std::size_t j = 0; j < n; ++j)
    if (first.joints[j].name != second.joints[j].name) return first;
  Skeleton out = first;
  const std::vector<std::optional<BoneLength>> priors = priors_by_joint(first);
  const auto score = [&](const Skeleton& s, std::size_t k) {
    return std::log(std::max(s.joints[k].confidence, 1e-6)) - bone_weight * bone_misfit(s, k, priors);
  };
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t from = j;
    const int m = first.find_joint(mirrored_name(first.joints[j].name));
    if (m >= 0 && std::size_t(m) != j &&
        crossed_matching_is_shorter(first.joints[j].pos, first.joints[m].pos, second.joints[j].pos, second.joints[m].pos))
      from = std::size_t(m);
    const Joint &a = first.joints[j], &b = second.joints[from];
    if ((a.pos - b.pos).norm() < kMirrorPassAgreement) {
      out.joints[j].pos = 0.5 * (a.pos + b.pos);
      out.joints[j].confidence = 0.5 * (a.confidence + b.confidence);
    } else if (score(second, from) > score(first, j)) {
      out.joints[j].pos = b.pos;
      out.joints[j].confidence = b.confidence;
    }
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
