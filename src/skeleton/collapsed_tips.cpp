#include "skeleton/collapsed_tips.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <unordered_set>

#include "category/bone_lengths.h"
#include "category/category_layout.h"
#include "geometry/triangle_distance.h"

namespace supple {

namespace {

/// Index of the skeleton's joint nearest bone (parent -> joint) to p; -1 when no joint has a parent.
int nearest_bone(const Skeleton& s, const Vec3& p) {
  const int n = int(s.joints.size());
  double best = std::numeric_limits<double>::infinity();
  int nearest = -1;
  for (int j = 0; j < n; ++j) {
    const int q = s.joints[j].parent;
    if (q < 0 || q >= n) continue;
    const double e = (closest_point_on_segment(p, s.joints[q].pos, s.joints[j].pos) - p).squaredNorm();
    if (e < best) best = e, nearest = j;
  }
  return nearest;
}

/// The centre of a round end cap on `axis` (unit) from `base`: the distance c along the axis of
/// the sphere that fits, in least squares, the points of `cap` within `options.cap_window` radii
/// of `tip` (the farthest distance along the axis), with the radius refitted each round from
/// `radius`. None when fewer than `options.min_cap_points` points lie in the window, they span no
/// length along the axis, or the fit finds no sphere short of the tip.
std::optional<double> cap_centre(const std::vector<Vec3>& cap, const Vec3& base, const Vec3& axis, double tip,
                                 double radius, const TailEndOptions& options) {
  std::optional<double> centre;
  for (int round = 0; round < options.cap_rounds; ++round) {
    // perp^2 + t^2 = 2 t c + k over the points within the window, least squares in (c, k)
    double st = 0, stt = 0, sb = 0, stb = 0;
    int count = 0;
    for (const Vec3& p : cap) {
      const Vec3 d = p - base;
      const double t = d.dot(axis);
      if (t <= tip - options.cap_window * radius) continue;
      const double b = d.squaredNorm();
      st += t, stt += t * t, sb += b, stb += t * b, ++count;
    }
    const double spread = count * stt - st * st;  // count^2 times the variance of t
    if (count < options.min_cap_points || spread <= 1e-12 * count * count * radius * radius) break;
    const double det = 4 * spread;
    const double c = 2 * (count * stb - st * sb) / det, k = (stt * sb - st * stb) * 4 / det;
    const double r2 = k + c * c;
    if (r2 <= 0 || c >= tip) break;
    centre = c, radius = std::sqrt(r2);
  }
  return centre;
}

}  // namespace

int stretch_collapsed_tips(Skeleton& s, const std::vector<Vec3>& surface, const CollapsedTipOptions& options) {
  const std::optional<Category> category = find_category(s.category);
  if (!category || surface.empty()) return 0;
  const CategoryLayout layout = category_layout(*category);
  const std::vector<BoneLength> priors = bone_lengths(*category);
  std::vector<int> branch_of(layout.num_joints(), -1);
  for (int b = 0; b < layout.num_branches(); ++b)
    for (int j : layout.branches[b].joints) branch_of[j] = b;
  const int n = int(s.joints.size());
  std::vector<int> layout_index(n, -1);
  for (int j = 0; j < n; ++j) layout_index[j] = layout.find_joint(s.joints[j].name);
  const std::vector<std::vector<int>> children = s.children();
  const auto prior = [&](int j) { return layout_index[j] < 0 ? 0.0 : priors[layout_index[j]].median; };
  const auto bone_length = [&](int j) { return (s.joints[j].pos - s.joints[s.joints[j].parent].pos).norm(); };
  int moved = 0;
  for (int leaf = 0; leaf < n; ++leaf) {
    if (!children[leaf].empty() || layout_index[leaf] < 0) continue;
    const int branch = branch_of[layout_index[leaf]];
    std::vector<int> suffix;  // distal first
    int anchor = leaf;
    while (anchor >= 0 && layout_index[anchor] >= 0 && branch_of[layout_index[anchor]] == branch &&
           s.joints[anchor].parent >= 0 && s.joints[anchor].parent < n && prior(anchor) > 0 &&
           bone_length(anchor) < options.collapsed * prior(anchor)) {
      suffix.push_back(anchor);
      anchor = s.joints[anchor].parent;
    }
    if (suffix.empty()) continue;
    std::reverse(suffix.begin(), suffix.end());  // proximal first
    double total = 0;
    for (int j : suffix) total += prior(j);
    const Vec3 base = s.joints[anchor].pos;
    const double radius2 = 9 * total * total;
    const std::unordered_set<int> in_suffix(suffix.begin(), suffix.end());
    const int above = s.joints[anchor].parent;
    const Vec3 onward = above >= 0 && above < n ? (base - s.joints[above].pos).normalized() : Vec3::Zero();
    double far2 = (s.joints[leaf].pos - base).squaredNorm();
    std::optional<Vec3> tip;
    for (const Vec3& p : surface) {
      const double d2 = (p - base).squaredNorm();
      if (d2 > radius2 || d2 <= far2 || (p - base).dot(onward) < options.cone * std::sqrt(d2)) continue;
      if (in_suffix.count(nearest_bone(s, p))) far2 = d2, tip = p;
    }
    if (!tip) continue;
    const double reach = std::min(total, options.reach * std::sqrt(far2));
    if (reach <= (s.joints[leaf].pos - base).norm()) continue;
    const Vec3 u = (*tip - base).normalized();
    double along = 0;
    for (int j : suffix) {
      along += prior(j);
      s.joints[j].pos = base + u * (along * reach / total);
      ++moved;
    }
  }
  return moved;
}

bool reach_tail_end(Skeleton& s, const std::vector<Vec3>& surface, const TailEndOptions& options) {
  if (s.category != category_name(Category::quadruped) || surface.empty()) return false;
  const CategoryLayout layout = category_layout(Category::quadruped);
  const auto tail = std::find_if(layout.branches.begin(), layout.branches.end(), [](const Branch& b) { return b.name == "tail"; });
  if (tail == layout.branches.end()) return false;
  const int n = int(s.joints.size());
  const std::vector<std::vector<int>> children = s.children();
  const auto in_tail = [&](int j) {
    return std::find(tail->joints.begin(), tail->joints.end(), layout.find_joint(s.joints[j].name)) != tail->joints.end();
  };
  int leaf = -1;
  for (int j = 0; j < n && leaf < 0; ++j)
    if (children[j].empty() && s.joints[j].parent >= 0 && s.joints[j].parent < n && in_tail(j)) leaf = j;
  if (leaf < 0) return false;
  const Vec3 base = s.joints[s.joints[leaf].parent].pos, end = s.joints[leaf].pos;
  const Vec3 bone = end - base;
  if (bone.norm() <= 0) return false;
  const Vec3 onward = bone.normalized();
  // the leaf's own surface: points in the cone of its bone whose nearest bone is its own
  std::vector<Vec3> own;
  double radius2 = std::numeric_limits<double>::infinity();
  for (const Vec3& p : surface) {
    radius2 = std::min(radius2, (p - end).squaredNorm());
    if ((p - base).dot(onward) >= options.cone * (p - base).norm() && nearest_bone(s, p) == leaf) own.push_back(p);
  }
  double far2 = bone.squaredNorm();
  std::optional<Vec3> tip;
  for (const Vec3& p : own)
    if ((p - base).squaredNorm() > far2) far2 = (p - base).squaredNorm(), tip = p;
  if (!tip) return false;
  const Vec3 axis = (*tip - base).normalized();
  const double far = std::sqrt(far2), radius = std::sqrt(radius2);
  const double reach = cap_centre(own, base, axis, far, radius, options).value_or(far - radius);
  if (reach <= bone.norm()) return false;
  s.joints[leaf].pos = base + axis * reach;
  // the joints between: equal bones along the chain as it now runs
  std::vector<int> chain = {leaf};  // the tail's joints up to the leaf, first to last
  for (int p = s.joints[leaf].parent; p >= 0 && p < n && in_tail(p); p = s.joints[p].parent) chain.push_back(p);
  std::reverse(chain.begin(), chain.end());
  std::vector<Vec3> line;
  std::vector<double> arc = {0};
  for (int j : chain) {
    if (!line.empty()) arc.push_back(arc.back() + (s.joints[j].pos - line.back()).norm());
    line.push_back(s.joints[j].pos);
  }
  const int bones = int(chain.size()) - 1;
  for (int k = 1; k < bones; ++k) {
    const double at = arc.back() * k / bones;
    std::size_t i = 1;
    while (i + 1 < arc.size() && arc[i] < at) ++i;
    const double f = arc[i] > arc[i - 1] ? (at - arc[i - 1]) / (arc[i] - arc[i - 1]) : 0;
    s.joints[chain[k]].pos = line[i - 1] + f * (line[i] - line[i - 1]);
  }
  return true;
}

std::vector<LeafReach> measured_leaf_reaches(const std::string& category) {
  if (category == category_name(Category::body))
    return {
        {"left_foot", 0.7357},
        {"right_foot", 0.7357},
        {"left_hand", 0.5471},
        {"right_hand", 0.5471},
    };
  return {};
}

int place_leaves_by_reach(Skeleton& s, const std::vector<Vec3>& surface, const std::vector<LeafReach>& reaches,
                          const LeafReachOptions& options) {
  const int n = int(s.joints.size());
  const std::vector<std::vector<int>> children = s.children();
  struct Leaf {
    int joint;
    double fraction;
    Vec3 base, u;
    double reach = 0;
  };
  std::vector<Leaf> leaves;
  for (const LeafReach& r : reaches) {
    const int j = s.find_joint(r.joint);
    if (j < 0 || !children[j].empty() || s.joints[j].parent < 0 || s.joints[j].parent >= n) continue;
    const Vec3 base = s.joints[s.joints[j].parent].pos, bone = s.joints[j].pos - base;
    if (bone.norm() <= 0) continue;
    leaves.push_back({j, r.fraction, base, bone.normalized()});
  }
  for (const Vec3& p : surface) {
    int nearest = -2;  // found on the first leaf whose cone holds p
    for (Leaf& l : leaves) {
      const double along = (p - l.base).dot(l.u);
      if (along <= l.reach || along < options.cone * (p - l.base).norm()) continue;
      if (nearest == -2) nearest = nearest_bone(s, p);
      if (nearest == l.joint) l.reach = along;
    }
  }
  int moved = 0;
  for (const Leaf& l : leaves) {
    const Vec3 placed = l.base + l.fraction * l.reach * l.u;
    if (l.reach <= 0 || (placed - s.joints[l.joint].pos).norm() > options.max_move) continue;
    s.joints[l.joint].pos = placed;
    ++moved;
  }
  return moved;
}

bool stretches_collapsed_tips(const std::string& category) { return category == category_name(Category::quadruped); }

std::vector<TipReach> measured_tip_reaches(const std::string& category) {
  if (category == category_name(Category::quadruped))
    return {
        {"left_ear3", "left_ear1", 0.6972},
        {"right_ear3", "right_ear1", 0.6972},
    };
  return {};
}

int place_at_tip_reach(Skeleton& s, const std::vector<Vec3>& surface, const std::vector<TipReach>& reaches,
                       const TipReachOptions& options) {
  const int n = int(s.joints.size());
  struct Move {
    int joint;
    Vec3 pos;
  };
  std::vector<Move> moves;
  int moved = 0;
  for (const TipReach& r : reaches) {
    const int j = s.find_joint(r.joint), b = s.find_joint(r.base);
    if (j < 0 || b < 0) continue;
    std::vector<int> chain;  // the joints below the base down to j, last first
    for (int k = j; k >= 0 && k < n && k != b && int(chain.size()) < n; k = s.joints[k].parent) chain.push_back(k);
    if (chain.empty() || s.joints[chain.back()].parent != b) continue;
    const Vec3 base = s.joints[b].pos, line = s.joints[j].pos - base;
    if (line.norm() <= 0) continue;
    const Vec3 u = line.normalized();
    double far = 0;
    std::optional<Vec3> tip;
    for (const Vec3& p : surface) {
      const double along = (p - base).dot(u);
      if (along <= far || along < options.cone * (p - base).norm()) continue;
      if (std::find(chain.begin(), chain.end(), nearest_bone(s, p)) != chain.end()) far = along, tip = p;
    }
    if (!tip) continue;
    const Vec3 end = base + r.fraction * (*tip - base);
    if ((end - s.joints[j].pos).norm() > options.max_move) continue;
    for (int k : chain) moves.push_back({k, base + (s.joints[k].pos - base).dot(line) / line.squaredNorm() * (end - base)});
    ++moved;
  }
  for (const Move& m : moves) s.joints[m.joint].pos = m.pos;
  return moved;
}

}  // namespace supple
