#include "skeleton/mirror_pass.h"

#include <unordered_map>
#include <utility>
#include <vector>

#include "category/category_layout.h"
#include "geometry/mirror_geometry.h"

namespace supple {

Skeleton average_with_mirror_pass(const Skeleton& first, const Skeleton& second) {
  const std::size_t n = first.joints.size();
  if (second.joints.size() != n) return first;
  for (std::size_t j = 0; j < n; ++j)
    if (first.joints[j].name != second.joints[j].name) return first;
  const auto index_of = [&](const std::string& name) {
    for (std::size_t k = 0; k < n; ++k)
      if (first.joints[k].name == name) return k;
    return n;
  };
  Skeleton out = first;
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t from = j;
    const std::size_t m = index_of(mirrored_name(first.joints[j].name));
    if (m < n && m != j &&
        crossed_matching_is_shorter(first.joints[j].pos, first.joints[m].pos, second.joints[j].pos, second.joints[m].pos))
      from = m;
    const Joint &a = first.joints[j], &b = second.joints[from];
    if ((a.pos - b.pos).norm() < kMirrorPassAgreement) {
      out.joints[j].pos = 0.5 * (a.pos + b.pos);
      out.joints[j].confidence = 0.5 * (a.confidence + b.confidence);
    } else if (b.confidence > a.confidence) {
      out.joints[j].pos = b.pos;
      out.joints[j].confidence = b.confidence;
    }
  }
  return out;
}

void uncross_mirror_pairs(Skeleton& s) {
  const std::size_t n = s.joints.size();
  std::vector<int> parents;
  std::unordered_map<std::string, int> index;
  for (std::size_t j = 0; j < n; ++j) parents.push_back(s.joints[j].parent), index.emplace(s.joints[j].name, int(j));
  for (int j : parents_first(parents)) {
    const auto it = index.find(mirrored_name(s.joints[j].name));
    if (it == index.end() || it->second <= j) continue;
    Joint &a = s.joints[j], &b = s.joints[it->second];
    if (a.parent < 0 || b.parent < 0 || a.parent == b.parent || std::size_t(a.parent) >= n || std::size_t(b.parent) >= n)
      continue;
    if (crossed_matching_is_shorter(s.joints[a.parent].pos, s.joints[b.parent].pos, a.pos, b.pos)) {
      std::swap(a.pos, b.pos);
      std::swap(a.confidence, b.confidence);
    }
  }
}

}  // namespace supple
