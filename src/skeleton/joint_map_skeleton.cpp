#include "skeleton/joint_map_skeleton.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "core/errors.h"
#include "geometry/mirror_geometry.h"
#include "geometry/triangle_distance.h"
#include "heatmap/joint_heatmap.h"
#include "skeleton/view_combination.h"

namespace supple {

namespace {

Vec3 position(const std::vector<ParsedJoint>& parsed, int j) { return to_cartesian(parsed[j].position); }

/// The plane that parts a mirror pair (j, m) and a reference point on each side (a: j's, b: m's).
struct PairSides {
  Vec3 a, b, origin, normal;
};

/// Halfway between the pair's parents, normal to their offset; for a pair sharing its parent
/// (hips), through the parent, normal to the offset of the pair's children (knees). nullopt when
/// the reference points are closer than kMirrorSeparation or there are none.
std::optional<PairSides> pair_sides(const CategoryLayout& layout, const std::vector<int>& mirror,
                                    const std::vector<ParsedJoint>& parsed, int j, int m) {
  const int pj = layout.parents[j], pm = layout.parents[m];
  PairSides s;
  if (pj != pm) {
    s.a = position(parsed, pj), s.b = position(parsed, pm), s.origin = 0.5 * (s.a + s.b);
  } else {
    int c = 0;
    while (c < layout.num_joints() && !(layout.parents[c] == j && mirror[c] >= 0 && layout.parents[mirror[c]] == m)) ++c;
    if (c == layout.num_joints()) return std::nullopt;
    s.a = position(parsed, c), s.b = position(parsed, mirror[c]), s.origin = position(parsed, pj);
  }
  if ((s.a - s.b).norm() < kMirrorSeparation) return std::nullopt;
  s.normal = (s.a - s.b).normalized();
  return s;
}

/// Joint `source` of the pair (j, m) and its mirror image, each on the side it is nearer.
void mirror_one(const PairSides& s, int j, int m, int source, std::vector<ParsedJoint>& parsed) {
  const Vec3 x = position(parsed, source);
  const Vec3 image = reflect_across_plane(x, s.origin, s.normal);
  const bool x_is_j = !crossed_matching_is_shorter(s.a, s.b, x, image);
  parsed[j].position = to_spherical(x_is_j ? x : image);
  parsed[m].position = to_spherical(x_is_j ? image : x);
}

/// Share of a bone's points at 1/4, 1/2 and 3/4 outside the shape (choose_chains), remembered
/// by the bone's ends; 0 without a shape.
class BoneOutside {
 public:
  explicit BoneOutside(const SurfaceWinding* shape) : shape_(shape) {}
  double operator()(const Vec3& a, const Vec3& b) {
    if (!shape_) return 0;
    const std::array<double, 6> key = {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
    const auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    int outside = 0;
    for (const double t : {0.25, 0.5, 0.75}) {
      const SurfaceWinding::Query q = shape_->query(a + t * (b - a));
      outside += std::abs(q.winding) < kOutsideWinding && q.nearest > kOutsideMargin;
    }
    return memo_[key] = outside / 3.0;
  }

 private:
  const SurfaceWinding* shape_;
  std::map<std::array<double, 6>, double> memo_;
};

/// One branch's choice: its joints and the score they reached.
struct ChainChoice {
  double score = 0;
  std::vector<ParsedJoint> joints;
};

/// How far apart (canonical units) a chain's joints keep from the joints other branches of its
/// group took: its first joint, and the rest.
struct Separation {
  double first = 0, rest = 0;
  double bones = 0;  ///< and the rest from the bones other branches took past their first (0: none)
};
constexpr Separation kMirrorApart{kMirrorSeparation, kMirrorSeparation, kPartnerBoneSeparation};

/// A bone: its two ends.
using Bone = std::pair<Vec3, Vec3>;

/// Penalty of the bend at `b` between the bones a -> b and b -> c (choose_chains): kBendWeight
/// times how far the cosine between them falls below `limit`; 0 for a bone of no length.
double bend_penalty(const Vec3& a, const Vec3& b, const Vec3& c, double limit) {
  const Vec3 u = b - a, v = c - b;
  const double norms = u.norm() * v.norm();
  if (!(norms > 0)) return 0;
  return kBendWeight * std::max(0.0, limit - u.dot(v) / norms);
}

/// The best chain of candidates for branch `b` (choose_chains), none within `separation` of
/// `taken`. Dynamic programming over pairs of consecutive joints' candidates (a bend spans three
/// joints): score[k][o][p] is the best chain up to joint k at option o with joint k - 1 at
/// option p (the junction, the only one, for k = 0). `above`: the junction's parent, for the
/// bend at the junction (none at the root).
ChainChoice best_chain(const Branch& b, const std::vector<BoneLength>& priors, const std::vector<double>& bends,
                       const std::vector<std::vector<ParsedJoint>>& candidates, const std::vector<ParsedJoint>& parsed,
                       const std::vector<Vec3>& taken, const std::vector<Bone>& taken_bones, const Separation& separation,
                       BoneOutside& outside, const std::optional<Vec3>& above) {
  constexpr double kFloor = 1e-3;  // the least confidence a log is taken of
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  struct Option {
    ParsedJoint joint;
    Vec3 x;
    double confidence;  // what it scores
  };
  const Vec3 junction = position(parsed, b.junction);
  std::vector<std::vector<Option>> options;
  for (int j : b.joints) {
    const double apart = j == b.joints.front() ? separation.first : separation.rest;
    std::vector<Option> level;
    for (const ParsedJoint& c : candidates[j]) {
      const Vec3 x = to_cartesian(c.position);
      const auto off_bones = [&] {
        return j == b.joints.front() || separation.bones <= 0 ||
               std::all_of(taken_bones.begin(), taken_bones.end(), [&](const Bone& e) {
                 return (closest_point_on_segment(x, e.first, e.second) - x).norm() >= separation.bones;
               });
      };
      if (std::all_of(taken.begin(), taken.end(), [&](const Vec3& y) { return (x - y).norm() >= apart; }) && off_bones())
        level.push_back({c, x, c.confidence});
    }
    if (level.empty()) level.push_back({parsed[j], position(parsed, j), kFloor});
    options.push_back(std::move(level));
  }
  const std::size_t n = b.joints.size();
  if (n == 0) return {};
  // score[k][o][p], from[k][o][p]: the option of joint k - 2 it came from
  std::vector<std::vector<std::vector<double>>> score(n);
  std::vector<std::vector<std::vector<int>>> from(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int j = b.joints[k];
    const std::size_t before = k == 0 ? 1 : options[k - 1].size();
    score[k].assign(options[k].size(), std::vector<double>(before, kNone));
    from[k].assign(options[k].size(), std::vector<int>(before, -1));
    // the bend at y (joint k - 1, or the junction) between w -> y and y -> x; none without w
    const auto bend = [&](const Vec3* w, const Vec3& y, const Vec3& x) {
      return bends.empty() || !w ? 0.0 : bend_penalty(*w, y, x, bends[j]);
    };
    for (std::size_t o = 0; o < options[k].size(); ++o) {
      const Vec3& x = options[k][o].x;
      const double own = std::log(std::max(options[k][o].confidence, kFloor));
      for (std::size_t p = 0; p < before; ++p) {
        const Vec3& y = k == 0 ? junction : options[k - 1][p].x;
        const double z = bone_z(priors[j], (x - y).norm());
        const double local = own - kBonePriorWeight * z * z - kOutsideWeight * outside(y, x);
        if (k == 0) {
          score[k][o][p] = local - bend(above ? &*above : nullptr, y, x);
          continue;
        }
        for (std::size_t q = 0; q < score[k - 1][p].size(); ++q) {
          if (score[k - 1][p][q] == kNone) continue;
          const double v = score[k - 1][p][q] + local - bend(k == 1 ? &junction : &options[k - 2][q].x, y, x);
          if (v > score[k][o][p]) score[k][o][p] = v, from[k][o][p] = int(q);
        }
      }
    }
  }
  ChainChoice out;
  out.score = kNone;
  std::size_t o = 0, p = 0;
  for (std::size_t a = 0; a < score[n - 1].size(); ++a)
    for (std::size_t c = 0; c < score[n - 1][a].size(); ++c)
      if (score[n - 1][a][c] > out.score) out.score = score[n - 1][a][c], o = a, p = c;
  out.joints.resize(n);
  for (std::size_t k = n; k-- > 0;) {
    out.joints[k] = options[k][o].joint;
    const int q = from[k][o][p];
    o = p, p = std::size_t(std::max(q, 0));
  }
  return out;
}

}  // namespace

double choose_chains(const CategoryLayout& layout, const std::vector<BoneLength>& priors,
                     const std::vector<std::vector<ParsedJoint>>& candidates, std::vector<ParsedJoint>& parsed,
                     const SurfaceWinding* shape, const std::vector<double>& bends) {
  if (priors.empty()) return 0;
  SUPPLE_CHECK(int(priors.size()) == layout.num_joints(), "choose_chains: one bone length per joint");
  SUPPLE_CHECK(bends.empty() || int(bends.size()) == layout.num_joints(), "choose_chains: one bend limit per joint");
  BoneOutside outside(shape);
  // the groups: each mirror pair of branches, the layout's alike branches, every other branch
  // alone; in layout order (by their first branch), so junctions are chosen before the chains
  // that hang from them
  std::vector<std::pair<std::vector<int>, Separation>> groups;
  const std::vector<int> mirror = mirror_joints(layout);
  const auto mirrored = [&](int a, int b) {
    return mirror[layout.branches[a].joints[0]] == layout.branches[b].joints[0] &&
           layout.branches[a].joints.size() == layout.branches[b].joints.size();
  };
  std::vector<bool> grouped(layout.num_branches(), false);
  for (const std::vector<int>& alike : layout.alike_branches) {
    bool holds_pair = false;
    for (int a : alike)
      for (int b : alike) holds_pair = holds_pair || (a != b && mirrored(a, b));
    groups.push_back({alike, holds_pair ? kMirrorApart : Separation{kLikeBaseSeparation, kLikeSeparation}});
    for (int b : alike) grouped[b] = true;
  }
  // mirror pairs outside the alike groups (a pair among alike branches chooses with them)
  for (int a = 0; a < layout.num_branches(); ++a)
    for (int b = a + 1; b < layout.num_branches(); ++b)
      if (!grouped[a] && !grouped[b] && mirrored(a, b)) groups.push_back({{a, b}, kMirrorApart});
  for (const auto& g : groups)
    for (int b : g.first) grouped[b] = true;
  for (int b = 0; b < layout.num_branches(); ++b)
    if (!grouped[b]) groups.push_back({{b}, kMirrorApart});
  const auto first = [](const std::vector<int>& g) { return *std::min_element(g.begin(), g.end()); };
  double score = 0;
  std::sort(groups.begin(), groups.end(), [&](const auto& x, const auto& y) { return first(x.first) < first(y.first); });
  for (auto& [group, separation] : groups) {
    std::vector<int> order = group;
    std::sort(order.begin(), order.end());
    double best = -std::numeric_limits<double>::infinity();
    std::vector<std::vector<ParsedJoint>> chosen(layout.num_branches());
    do {
      std::vector<Vec3> taken;
      std::vector<Bone> taken_bones;
      std::vector<std::vector<ParsedJoint>> picks(layout.num_branches());
      double total = 0;
      for (int b : order) {
        const int junction = layout.branches[b].junction;
        const std::optional<Vec3> above = layout.parents[junction] >= 0
                                              ? std::optional<Vec3>(position(parsed, layout.parents[junction]))
                                              : std::nullopt;
        const ChainChoice c = best_chain(layout.branches[b], priors, bends, candidates, parsed, taken, taken_bones,
                                          separation, outside, above);
        total += c.score;
        for (const ParsedJoint& p : c.joints) taken.push_back(to_cartesian(p.position));
        for (std::size_t k = 1; k < c.joints.size(); ++k)
          taken_bones.push_back({to_cartesian(c.joints[k - 1].position), to_cartesian(c.joints[k].position)});
        picks[b] = c.joints;
      }
      if (total > best) best = total, chosen = std::move(picks);
    } while (std::next_permutation(order.begin(), order.end()));
    score += best;
    for (int b : group)
      for (std::size_t k = 0; k < layout.branches[b].joints.size(); ++k) parsed[layout.branches[b].joints[k]] = chosen[b][k];
  }
  return score;
}

void choose_root_and_chains(const ImageStack& maps, const CategoryLayout& layout, const std::vector<BoneLength>& priors,
                            const std::vector<double>& bends, const std::vector<std::vector<ParsedJoint>>& candidates,
                            std::vector<ParsedJoint>& parsed, const JointMapOptions& options) {
  const int r = layout.root;
  int k = 0;  // the joint the root lies on, if any
  while (k < layout.num_joints() &&
         (k == r || layout.parents[k] == r || (position(parsed, r) - position(parsed, k)).norm() >= kSiblingCollision))
    ++k;
  std::vector<ParsedJoint> roots;  // the root's choices off that joint's blob
  if (k < layout.num_joints()) {
    const Vec3 blob = position(parsed, k);
    if (const auto q = parse_joint_outside(channel_group(maps, r), {blob, kMirrorSeparation}, options.frame))
      roots.push_back(*q);
    for (const ParsedJoint& c : candidates[r])
      if ((to_cartesian(c.position) - blob).norm() >= kMirrorSeparation) roots.push_back(c);
  }
  const double least = kLoneBlob * parsed[r].confidence;
  double best = -std::numeric_limits<double>::infinity();
  std::vector<ParsedJoint> chosen;
  for (const ParsedJoint& root : roots) {
    if (root.confidence < least || !(root.confidence > 0)) continue;
    std::vector<ParsedJoint> trial = parsed;
    trial[r] = root;
    const double v = std::log(root.confidence) + choose_chains(layout, priors, candidates, trial, options.shape, bends);
    if (v > best) best = v, chosen = std::move(trial);
  }
  if (chosen.empty())
    choose_chains(layout, priors, candidates, parsed, options.shape, bends);
  else
    parsed = std::move(chosen);
}

void separate_mirror_pairs(const ImageStack& maps, const CategoryLayout& layout, std::vector<ParsedJoint>& parsed,
                           HeatmapFrame frame) {
  const std::vector<int> mirror = mirror_joints(layout);
  const auto at = [&](int j) { return position(parsed, j); };
  // per pair (at its lower index), the joint whose mirror image the pair gets: -1 but where the
  // pair's maps hold one blob between them (the more confident) or one joint lies on a sibling
  // (the other)
  std::vector<int> source(layout.num_joints(), -1);
  for (int j = 0; j < layout.num_joints(); ++j) {
    const int m = mirror[j];
    if (m <= j || (at(j) - at(m)).norm() >= kMirrorSeparation) continue;
    const int keep = parsed[j].confidence >= parsed[m].confidence ? j : m, redo = keep == j ? m : j;
    const auto q = parse_joint_outside(channel_group(maps, redo), {at(keep), kMirrorSeparation}, frame);
    if (q && q->confidence >= kLoneBlob * parsed[keep].confidence)
      parsed[redo] = *q;
    else
      source[j] = keep;
  }
  // a joint of a pair parsed onto a sibling (a collar onto the neck) while its mirror is not:
  // parsed again outside that blob, else the mirror image of the other
  const auto sibling_under = [&](int j, int m) {
    for (int k = 0; k < layout.num_joints(); ++k)
      if (k != j && k != m && layout.parents[k] == layout.parents[j] && (at(j) - at(k)).norm() < kSiblingCollision) return k;
    return -1;
  };
  for (int j = 0; j < layout.num_joints(); ++j) {
    const int m = mirror[j];
    if (m <= j || source[j] >= 0 || layout.parents[j] != layout.parents[m]) continue;
    const int kj = sibling_under(j, m), km = sibling_under(m, j);
    if ((kj >= 0) == (km >= 0)) continue;
    const int c = kj >= 0 ? j : m, other = c == j ? m : j, k = kj >= 0 ? kj : km;
    const auto q = parse_joint_outside(channel_group(maps, c), {at(k), kMirrorSeparation}, frame);
    if (q && q->confidence >= kLoneBlob * parsed[other].confidence &&
        (to_cartesian(q->position) - at(other)).norm() >= kMirrorSeparation)
      parsed[c] = *q;
    else
      source[j] = other;
  }
  for (int j : parents_first(layout)) {
    const int m = mirror[j];
    if (m <= j || source[j] < 0 || layout.parents[j] < 0 || layout.parents[m] < 0) continue;
    if (const std::optional<PairSides> sides = pair_sides(layout, mirror, parsed, j, m))
      mirror_one(*sides, j, m, source[j], parsed);
  }
  // a pair sharing its parent parsed onto one blob between its joints (the collars' blobs lie
  // a pixel or two apart, so maps holding both sides show one): spread about its middle to its
  // typical separation, each joint toward its own child
  const std::vector<BoneLength> apart = pair_separations(layout.category);
  SUPPLE_CHECK(int(apart.size()) == layout.num_joints(), "separate_mirror_pairs: one pair separation per joint");
  for (int j = 0; j < layout.num_joints(); ++j) {
    const int m = mirror[j];
    if (m <= j || apart[j].median <= 0 || (at(j) - at(m)).norm() >= kMergedPair * apart[j].median) continue;
    if (const std::optional<PairSides> sides = pair_sides(layout, mirror, parsed, j, m)) {
      const Vec3 mid = 0.5 * (at(j) + at(m)), half = 0.5 * apart[j].median * sides->normal;
      parsed[j].position = to_spherical(mid + half);
      parsed[m].position = to_spherical(mid - half);
    }
  }
}

Skeleton skeleton_from_joint_maps(const ImageStack& maps, const CategoryLayout& layout, AssemblyTrace* trace,
                                  const JointMapOptions& options) {
  const HeatmapFrame frame = options.frame;
  const int J = layout.num_joints(), B = layout.num_branches();
  SUPPLE_CHECK(maps.channels == 3 * J, "skeleton_from_joint_maps: need 3 channels per joint");
  std::vector<ParsedJoint> parsed(J);
  std::vector<std::vector<ParsedJoint>> candidates(J);
  for (int j = 0; j < J; ++j) {
    JointParse q = parse_joint_with_candidates(channel_group(maps, j), kMirrorSeparation, frame);
    parsed[j] = q.joint;
    candidates[j] = std::move(q.candidates);
  }
  choose_root_and_chains(maps, layout, bone_lengths(layout.category), bend_limits(layout.category), candidates, parsed,
                         options);
  for (int j = 0; j < J; ++j) parsed[j] = refine_joint(channel_group(maps, j), parsed[j], kRefineReach, frame);
  separate_mirror_pairs(maps, layout, parsed, frame);
  Skeleton sk;
  sk.category = category_name(layout.category);
  for (int j = 0; j < J; ++j)
    sk.joints.push_back({layout.joint_names[j], layout.parents[j], to_cartesian(parsed[j].position), true,
                         std::clamp(parsed[j].confidence, 0.0, 1.0)});
  uncross_mirror_pairs(sk);
  if (trace) {
    const std::size_t plane = std::size_t(3) * maps.rows * maps.cols;
    trace->branch_maps = ImageStack(3 * B, maps.rows, maps.cols);
    trace->joint_counts.clear();
    trace->branch_of_joint.assign(J, -1);
    for (int b = 0; b < B; ++b) {
      std::vector<int> members = {layout.root};
      members.insert(members.end(), layout.branches[b].joints.begin(), layout.branches[b].joints.end());
      float* dst = trace->branch_maps.data.data() + b * plane;
      for (int j : members) {
        const float* src = maps.data.data() + j * plane;
        for (std::size_t p = 0; p < plane; ++p) dst[p] = std::max(dst[p], src[p]);
      }
      for (int j : layout.branches[b].joints) trace->branch_of_joint[j] = b;
      trace->joint_counts.push_back(int(layout.branches[b].joints.size()));
    }
  }
  return sk;
}

}  // namespace supple
