#include "skeleton/joint_map_skeleton.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/random.h"
#include "geometry/primitive_shapes.h"
#include "heatmap/joint_heatmap.h"

namespace supple {
namespace {

/// A random skeleton of the layout: each joint 0.05-0.07 from its parent, left joints 0.04-0.06
/// further to +y than their parent, right joints to -y (so mirror pairs stay apart).
std::vector<Spherical> random_skeleton(const CategoryLayout& layout, Random& rng) {
  std::vector<Vec3> p(layout.num_joints(), Vec3(0.01, 0.02, 0.03));
  const std::vector<int> mirror = mirror_joints(layout);
  for (int j : parents_first(layout)) {
    if (j == layout.root) continue;
    const std::string& n = layout.joint_names[j];
    const double side = mirror[j] == j ? 0.0 : n.find("left") != std::string::npos ? 1.0 : -1.0;
    Vec3 step(rng.uniform(-1, 1), 0, rng.uniform(-1, 1));
    step = rng.uniform(0.05, 0.07) * step.normalized();
    step.y() = side * rng.uniform(0.04, 0.06);
    p[j] = p[layout.parents[j]] + step;
  }
  std::vector<Spherical> s;
  for (const Vec3& x : p) s.push_back(to_spherical(x));
  return s;
}

void set_map(ImageStack& maps, int j, const std::vector<Spherical>& joints, const HeatmapOptions& o = {}) {
  const ImageStack h = joint_heatmap(joints, o);
  std::copy(h.data.begin(), h.data.end(), maps.data.begin() + std::size_t(j) * h.data.size());
}

/// Adds to joint j's maps a blob of `height` at `joint` (the pixel-wise maximum with what they hold).
void add_blob(ImageStack& maps, int j, const Spherical& joint, float height) {
  const ImageStack h = joint_heatmap({joint});
  float* dst = maps.data.data() + std::size_t(j) * h.data.size();
  for (std::size_t i = 0; i < h.data.size(); ++i) dst[i] = std::max(dst[i], height * h.data[i]);
}

TEST(JointMapSkeleton, ExactMapsGiveTheJointsWithLayoutNamesAndParents) {
  for (Category c : {Category::body, Category::hand, Category::quadruped}) {
    const CategoryLayout layout = category_layout(c);
    Random rng(3);
    const std::vector<Spherical> joints = random_skeleton(layout, rng);
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
    AssemblyTrace trace;
    const Skeleton s = skeleton_from_joint_maps(maps, layout, &trace);
    ASSERT_EQ(int(s.joints.size()), layout.num_joints());
    for (int j = 0; j < layout.num_joints(); ++j) {
      EXPECT_EQ(s.joints[j].name, layout.joint_names[j]);
      EXPECT_EQ(s.joints[j].parent, layout.parents[j]);
      EXPECT_LT((s.joints[j].pos - to_cartesian(joints[j])).norm(), 0.5 / 128) << layout.joint_names[j];
      EXPECT_GT(s.joints[j].confidence, 0.8);
    }
    EXPECT_EQ(trace.branch_maps.channels, 3 * layout.num_branches());
    EXPECT_EQ(trace.branch_of_joint[layout.root], -1);
    // each branch map holds the root's peak and its own joints' peaks
    const ImageStack b0 = channel_group(trace.branch_maps, 0);
    EXPECT_EQ(count_peaks(b0), 1 + int(layout.branches[0].joints.size()));
  }
}

// The same with the maps of Cartesian (P_xyz) networks; a map parsed in the wrong frame misses.
TEST(JointMapSkeleton, CartesianMapsGiveTheJointsInTheirFrame) {
  const CategoryLayout layout = category_layout(Category::body);
  Random rng(4);
  const std::vector<Spherical> joints = random_skeleton(layout, rng);
  HeatmapOptions o;
  o.frame = HeatmapFrame::cartesian;
  ImageStack maps(3 * layout.num_joints(), 128, 128);
  for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]}, o);
  const Skeleton s = skeleton_from_joint_maps(maps, layout, nullptr, {HeatmapFrame::cartesian});
  const Skeleton wrong = skeleton_from_joint_maps(maps, layout);
  double worst = 0, wrong_mean = 0;
  for (int j = 0; j < layout.num_joints(); ++j) {
    worst = std::max(worst, (s.joints[j].pos - to_cartesian(joints[j])).norm());
    wrong_mean += (wrong.joints[j].pos - to_cartesian(joints[j])).norm() / layout.num_joints();
  }
  EXPECT_LT(worst, 0.5 * 2 / 128);  // half a pixel of a 2-unit axis
  EXPECT_GT(wrong_mean, 0.1);
}

// Both knees' maps hold both knees (as a mirror-invariant loss allows), and the elbows' maps
// are swapped: the knees come out apart, and every joint on the side of its parent.
TEST(JointMapSkeleton, MirrorPairsAreSeparatedAndKeptOnTheirParentsSide) {
  const CategoryLayout layout = category_layout(Category::body);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Random rng(seed);
    const std::vector<Spherical> joints = random_skeleton(layout, rng);
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
    const int lk = layout.joint("left_knee"), rk = layout.joint("right_knee");
    const int le = layout.joint("left_elbow"), re = layout.joint("right_elbow");
    set_map(maps, lk, {joints[lk], joints[rk]});
    set_map(maps, rk, {joints[lk], joints[rk]});
    set_map(maps, le, {joints[re]});
    set_map(maps, re, {joints[le]});
    const Skeleton s = skeleton_from_joint_maps(maps, layout);
    for (int j = 0; j < layout.num_joints(); ++j)
      EXPECT_LT((s.joints[j].pos - to_cartesian(joints[j])).norm(), 0.5 / 128) << layout.joint_names[j] << " seed " << seed;
  }
}

/// p's mirror image through the plane through `origin` normal to n (unit).
Vec3 mirrored(const Vec3& p, const Vec3& origin, const Vec3& n) { return p - 2 * (p - origin).dot(n) * n; }

// Both maps of a pair hold one of its joints only: the other comes out as its mirror image, for
// the knees through the plane halfway between the hips, for the hips (which share the pelvis, so
// no swap can part them) through the pelvis, between the knees; each on its own side.
TEST(JointMapSkeleton, APairWithOneBlobGetsItsMirrorImage) {
  const CategoryLayout layout = category_layout(Category::body);
  const int pelvis = layout.joint("pelvis"), lh = layout.joint("left_hip"), rh = layout.joint("right_hip");
  const int lk = layout.joint("left_knee"), rk = layout.joint("right_knee");
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Random rng(seed);
    std::vector<Spherical> joints = random_skeleton(layout, rng);
    const auto at = [&](int j) { return to_cartesian(joints[j]); };
    const bool hips = seed <= 4;
    const int left = hips ? lh : lk, right = hips ? rh : rk;
    const Vec3 origin = hips ? at(pelvis) : Vec3(0.5 * (at(lh) + at(rh)));
    const Vec3 n = hips ? (at(lk) - at(rk)).normalized() : (at(lh) - at(rh)).normalized();
    joints[right] = to_spherical(mirrored(at(left), origin, n));
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
    const int seen = seed % 2 ? left : right;  // the joint both maps hold
    set_map(maps, left, {joints[seen]});
    set_map(maps, right, {joints[seen]});
    const Skeleton s = skeleton_from_joint_maps(maps, layout);
    for (int j : {left, right})
      EXPECT_LT((s.joints[j].pos - at(j)).norm(), 1.0 / 128) << layout.joint_names[j] << " seed " << seed;
  }
}

// A collar's maps hold the neck's blob (its sibling under spine3) while the other collar's do
// not: it comes out on its own blob where its maps hold one beside the neck's, else as the other
// collar's mirror image through spine3, normal to the shoulders' offset; the neck stays.
TEST(JointMapSkeleton, AJointParsedOntoItsSiblingGetsItsOwnBlobOrItsMirrorImage) {
  const CategoryLayout layout = category_layout(Category::body);
  const int spine3 = layout.joint("spine3"), neck = layout.joint("neck");
  const int lc = layout.joint("left_collar"), rc = layout.joint("right_collar");
  const int ls = layout.joint("left_shoulder"), rs = layout.joint("right_shoulder");
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Random rng(seed);
    std::vector<Spherical> joints = random_skeleton(layout, rng);
    const auto at = [&](int j) { return to_cartesian(joints[j]); };
    const bool own_blob = seed % 2 == 0;
    // with a blob of its own the collar lies 0.02 off the mirror image, which would miss it
    const Vec3 off = own_blob ? Vec3(0, 0, 0.02) : Vec3::Zero();
    joints[rc] = to_spherical(mirrored(at(lc), at(spine3), (at(ls) - at(rs)).normalized()) + off);
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
    set_map(maps, rc, {joints[neck]});
    if (own_blob) add_blob(maps, rc, joints[rc], 0.7f);  // beside the neck's, at 0.7 of its height
    const Skeleton s = skeleton_from_joint_maps(maps, layout);
    for (int j : {lc, rc, neck})
      EXPECT_LT((s.joints[j].pos - at(j)).norm(), 1.0 / 128) << layout.joint_names[j] << " seed " << seed;
  }
}

// Both collars' maps hold one blob halfway between them (two collars at their typical
// separation lie within two heatmap pixels): they come out spread about it to that separation,
// each toward its own shoulder.
TEST(JointMapSkeleton, AMergedPairSharingItsParentIsSpreadToItsTypicalSeparation) {
  const CategoryLayout layout = category_layout(Category::body);
  const int lc = layout.joint("left_collar"), rc = layout.joint("right_collar");
  const int ls = layout.joint("left_shoulder"), rs = layout.joint("right_shoulder");
  const double apart = pair_separations(Category::body)[lc].median;
  ASSERT_GT(apart, 0.02);
  EXPECT_EQ(pair_separations(Category::body)[layout.joint("left_knee")].median, 0);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Random rng(seed);
    std::vector<Spherical> joints = random_skeleton(layout, rng);
    const auto at = [&](int j) { return to_cartesian(joints[j]); };
    // the pair's middle on the body's plane of symmetry: through spine3, normal to the shoulders
    const Vec3 n = (at(ls) - at(rs)).normalized(), half_way = 0.5 * (at(lc) + at(rc));
    const Vec3 mid = half_way - (half_way - at(layout.joint("spine3"))).dot(n) * n;
    joints[lc] = to_spherical(mid + 0.5 * apart * n);
    joints[rc] = to_spherical(mid - 0.5 * apart * n);
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
    set_map(maps, lc, {to_spherical(mid)});
    set_map(maps, rc, {to_spherical(mid)});
    const Skeleton s = skeleton_from_joint_maps(maps, layout);
    for (int j : {lc, rc})
      EXPECT_LT((s.joints[j].pos - at(j)).norm(), 1.0 / 128) << layout.joint_names[j] << " seed " << seed;
  }
}

/// An open hand: finger f's k-th joint at 0.1 + 0.06 k from a wrist near the origin, fingers
/// 1.2 rad apart, so like joints lie at least 0.11 apart (beyond kLikeSeparation).
std::vector<Spherical> open_hand(const CategoryLayout& layout) {
  std::vector<Spherical> s(layout.num_joints(), to_spherical(Vec3(0.01, 0.02, 0.1)));
  for (int f = 0; f < layout.num_branches(); ++f)
    for (std::size_t k = 0; k < layout.branches[f].joints.size(); ++k) {
      const double a = -2.4 + 1.2 * f, r = 0.1 + 0.06 * k;
      s[layout.branches[f].joints[k]] = to_spherical(Vec3(r * std::cos(a), r * std::sin(a), 0.1));
    }
  return s;
}

TEST(JointMapSkeleton, LikeJointsParsedToOneBlobArePartedByTheirOwnBlobs) {
  const CategoryLayout layout = category_layout(Category::hand);
  const std::vector<Spherical> joints = open_hand(layout);
  const int ring = layout.joint("ring4"), pinky = layout.joint("pinky4");
  ImageStack maps(3 * layout.num_joints(), 128, 128);
  for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
  // the ring tip's map: the little fingertip's blob, and its own weaker one
  ImageStack own = joint_heatmap({joints[ring]}), other = joint_heatmap({joints[pinky]});
  for (std::size_t i = 0; i < own.data.size(); ++i) own.data[i] = std::max(0.4f * own.data[i], 0.9f * other.data[i]);
  std::copy(own.data.begin(), own.data.end(), maps.data.begin() + std::size_t(ring) * own.data.size());
  Skeleton s = skeleton_from_joint_maps(maps, layout);
  for (int j = 0; j < layout.num_joints(); ++j)
    EXPECT_LT((s.joints[j].pos - to_cartesian(joints[j])).norm(), 0.5 / 128) << layout.joint_names[j];
  // a map with the neighbour's blob alone: nothing to move to, the joint stays on it
  other = joint_heatmap({joints[pinky]});
  std::copy(other.data.begin(), other.data.end(), maps.data.begin() + std::size_t(ring) * other.data.size());
  s = skeleton_from_joint_maps(maps, layout);
  EXPECT_LT((s.joints[ring].pos - to_cartesian(joints[pinky])).norm(), 0.5 / 128);
}

TEST(JointMapSkeleton, LikeJointsFartherThanTheSeparationStay) {
  const CategoryLayout layout = category_layout(Category::hand);
  std::vector<Spherical> joints = open_hand(layout);
  const int ring = layout.joint("ring4"), pinky = layout.joint("pinky4");
  // the two tips just beyond kLikeSeparation; the ring tip's map also holds a weak blob far from
  // every joint, where a wider separation would send it
  const Vec3 mid = 0.5 * (to_cartesian(joints[ring]) + to_cartesian(joints[pinky]));
  const Vec3 half = 0.5 * (kLikeSeparation + 0.01) * (to_cartesian(joints[ring]) - mid).normalized();
  joints[ring] = to_spherical(mid + half);
  joints[pinky] = to_spherical(mid - half);
  ImageStack maps(3 * layout.num_joints(), 128, 128);
  for (int j = 0; j < layout.num_joints(); ++j) set_map(maps, j, {joints[j]});
  ImageStack own = joint_heatmap({joints[ring]}), decoy = joint_heatmap({to_spherical(Vec3(0.0, 0.0, -0.4))});
  for (std::size_t i = 0; i < own.data.size(); ++i) own.data[i] = std::max(own.data[i], 0.5f * decoy.data[i]);
  std::copy(own.data.begin(), own.data.end(), maps.data.begin() + std::size_t(ring) * own.data.size());
  const Skeleton s = skeleton_from_joint_maps(maps, layout);
  EXPECT_LT((s.joints[ring].pos - to_cartesian(joints[ring])).norm(), 0.5 / 128);
  EXPECT_LT((s.joints[pinky].pos - to_cartesian(joints[pinky])).norm(), 0.5 / 128);
}

/// A body whose every bone has its prior's median length (category/bone_lengths.h): the spine
/// up +z, left hips and collars to +y, legs down -z, arms along +-y.
std::vector<Vec3> body_at_prior_lengths(const CategoryLayout& layout, const std::vector<BoneLength>& prior) {
  std::vector<Vec3> p(layout.num_joints(), Vec3(0.0, 0.0, 0.1));
  for (int j : parents_first(layout)) {
    if (j == layout.root) continue;
    const std::string& n = layout.joint_names[j];
    const double side = n.find("left") != std::string::npos ? 1 : n.find("right") != std::string::npos ? -1 : 0;
    const bool leg = n.find("knee") != std::string::npos || n.find("ankle") != std::string::npos ||
                     n.find("foot") != std::string::npos;
    const Vec3 dir = side == 0 ? Vec3(0, 0, 1) : leg ? Vec3(0, 0, -1) : Vec3(0, side, 0);
    p[j] = p[layout.parents[j]] + prior[j].median * dir;
  }
  return p;
}

/// Candidates: every joint its own position alone (confidence 1), as parsed.
void exact_candidates(const std::vector<Vec3>& x, std::vector<std::vector<ParsedJoint>>& candidates,
                      std::vector<ParsedJoint>& parsed) {
  candidates.assign(x.size(), {});
  parsed.assign(x.size(), {});
  for (std::size_t j = 0; j < x.size(); ++j) {
    parsed[j] = {to_spherical(x[j]), 1.0};
    candidates[j] = {parsed[j]};
  }
}

/// Joint j's maps peak at `decoy` (confidence `strong`), its own place x[j] weaker (`weak`); it
/// is parsed at the decoy.
void decoy_for(int j, const Vec3& decoy, double strong, double weak, const std::vector<Vec3>& x,
               std::vector<std::vector<ParsedJoint>>& candidates, std::vector<ParsedJoint>& parsed) {
  candidates[j] = {{to_spherical(decoy), strong}, {to_spherical(x[j]), weak}};
  parsed[j] = candidates[j][0];
}

/// Every parsed joint at its position in x.
void expect_at(const CategoryLayout& layout, const std::vector<ParsedJoint>& parsed, const std::vector<Vec3>& x) {
  for (int j = 0; j < layout.num_joints(); ++j)
    EXPECT_LT((to_cartesian(parsed[j].position) - x[j]).norm(), 1e-12) << layout.joint_names[j];
}

TEST(JointMapSkeleton, MirrorChainsTakeTheCandidatesTheirBonesFit) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<BoneLength> prior = bone_lengths(Category::body);
  const std::vector<Vec3> x = body_at_prior_lengths(layout, prior);
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(x, candidates, parsed);
  std::vector<ParsedJoint> unchanged = parsed;
  choose_chains(layout, prior, candidates, unchanged);
  expect_at(layout, unchanged, x);

  // the left elbow's map is stronger at the wrist (a bone of twice the length, then none)
  const int elbow = layout.joint("left_elbow"), wrist = layout.joint("left_wrist");
  decoy_for(elbow, x[wrist], 0.6, 0.5, x, candidates, parsed);
  // the right knee's map is stronger at the left knee, which the left leg keeps
  const int lk = layout.joint("left_knee"), rk = layout.joint("right_knee");
  decoy_for(rk, x[lk], 1.0, 0.5, x, candidates, parsed);
  choose_chains(layout, prior, candidates, parsed);
  expect_at(layout, parsed, x);
  EXPECT_DOUBLE_EQ(parsed[elbow].confidence, 0.5);

  // without priors (the hand's case) nothing changes
  parsed[rk] = candidates[rk][0];
  choose_chains(layout, {}, candidates, parsed);
  EXPECT_LT((to_cartesian(parsed[rk].position) - x[lk]).norm(), 1e-12);
}

// The left hand's map is stronger at a point folded back from the wrist onto the forearm, at the
// hand's prior length (so the length prior cannot tell): with the bend limits the chain takes
// the weaker candidate straight on, without them the folded one.
TEST(JointMapSkeleton, AChainDoesNotFoldBackBeyondTheTrainingShapesBends) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<BoneLength> prior = bone_lengths(Category::body);
  const std::vector<double> bends = bend_limits(Category::body);
  const std::vector<Vec3> x = body_at_prior_lengths(layout, prior);
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(x, candidates, parsed);
  const int elbow = layout.joint("left_elbow"), wrist = layout.joint("left_wrist"), hand = layout.joint("left_hand");
  const Vec3 folded = x[wrist] + (x[elbow] - x[wrist]).normalized() * (x[hand] - x[wrist]).norm();
  ASSERT_LT(-1.0, bends[hand]);
  decoy_for(hand, folded, 0.6, 0.5, x, candidates, parsed);
  std::vector<ParsedJoint> blind = parsed;
  choose_chains(layout, prior, candidates, blind);
  EXPECT_LT((to_cartesian(blind[hand].position) - folded).norm(), 1e-12);
  choose_chains(layout, prior, candidates, parsed, nullptr, bends);
  expect_at(layout, parsed, x);
}

// Two mirror chains of three joints hanging from a root, 0.2 apart: the right chain's maps are
// stronger on the left chain's bones (between its joints, so more than kMirrorSeparation from
// them, at bone lengths the priors allow). Each chain keeps off the other's bones: both stay.
TEST(JointMapSkeleton, AChainKeepsOffItsMirrorPartnersBones) {
  CategoryLayout layout;
  layout.category = Category::body;
  layout.joint_names = {"root", "left_a", "left_b", "left_c", "right_a", "right_b", "right_c"};
  layout.parents = {-1, 0, 1, 2, 0, 4, 5};
  layout.branches = {{"left", 0, {1, 2, 3}}, {"right", 0, {4, 5, 6}}};
  const std::vector<BoneLength> prior = {{0, 0}, {0.1, 0.05}, {0.2, 0.05}, {0.2, 0.05}, {0.1, 0.05}, {0.2, 0.05}, {0.2, 0.05}};
  const std::vector<Vec3> x = {Vec3(0, 0.1, 0),   Vec3(0.1, 0, 0),  Vec3(0.1, -0.2, 0), Vec3(0.1, -0.4, 0),
                               Vec3(-0.1, 0, 0), Vec3(-0.1, -0.2, 0), Vec3(-0.1, -0.4, 0)};
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(x, candidates, parsed);
  for (const auto& [joint, on] : {std::pair{5, Vec3(0.1, -0.1, 0)}, std::pair{6, Vec3(0.1, -0.3, 0)}}) {
    decoy_for(joint, on, 1.0, 0.5, x, candidates, parsed);
  }
  choose_chains(layout, prior, candidates, parsed);
  expect_at(layout, parsed, x);
}

TEST(JointMapSkeleton, ABendPenaltyNeedsOneLimitPerJoint) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<BoneLength> prior = bone_lengths(Category::body);
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(body_at_prior_lengths(layout, prior), candidates, parsed);
  EXPECT_THROW(choose_chains(layout, prior, candidates, parsed, nullptr, {0.5, 0.5}), std::exception);
}

// The pelvis's maps peak on spine2's blob (a joint other than its children), with weaker blobs
// of 0.7 at a decoy in front of it and 0.6 at its own place: the pelvis is chosen again off
// spine2, at the place its chains fit (the decoy is 0.2 off every bone of the priors; by
// confidence alone it would win), and the chains hang from it. A pelvis on its child's blob
// (the left hip's), or on no other joint, stays.
TEST(JointMapSkeleton, ARootParsedOntoAnotherJointIsChosenAgainWhereItsChainsFit) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<BoneLength> prior = bone_lengths(Category::body);
  const std::vector<Vec3> x = body_at_prior_lengths(layout, prior);
  const int pelvis = layout.root, spine2 = layout.joint("spine2"), hip = layout.joint("left_hip");
  const Vec3 decoy = x[pelvis] + Vec3(0.2, 0, 0);
  for (const int on : {spine2, hip, -1}) {
    ImageStack maps(3 * layout.num_joints(), 128, 128);
    std::vector<std::vector<ParsedJoint>> candidates;
    std::vector<ParsedJoint> parsed;
    exact_candidates(x, candidates, parsed);
    const Vec3 top = on >= 0 ? x[on] : x[pelvis];
    add_blob(maps, pelvis, to_spherical(top), 1.0f);
    add_blob(maps, pelvis, to_spherical(decoy), 0.7f);
    if (on >= 0) add_blob(maps, pelvis, to_spherical(x[pelvis]), 0.6f);
    parsed[pelvis] = {to_spherical(top), 1.0};
    candidates[pelvis] = {parsed[pelvis], {to_spherical(decoy), 0.7}};
    if (on >= 0) candidates[pelvis].push_back({to_spherical(x[pelvis]), 0.6});
    choose_root_and_chains(maps, layout, prior, {}, candidates, parsed);
    const Vec3 want = on == hip ? x[hip] : x[pelvis];
    EXPECT_LT((to_cartesian(parsed[pelvis].position) - want).norm(), 1.0 / 128) << on;
    for (int j = 0; j < layout.num_joints(); ++j) {
      if (j == pelvis) continue;
      EXPECT_LT((to_cartesian(parsed[j].position) - x[j]).norm(), 1e-12) << layout.joint_names[j] << " " << on;
    }
  }
}

// A chain does not jump through the air: the left arm's last joint (the hand) has a stronger
// peak as far from the wrist as the hand (the bone prior cannot tell them apart) but outside
// the shape, a tube of radius 0.01 around every bone (two of the decoy bone's three points lie
// beyond kOutsideMargin); with the shape the hand keeps its place.
TEST(JointMapSkeleton, ChainsKeepTheirBonesInsideTheShape) {
  const CategoryLayout layout = category_layout(Category::body);
  const std::vector<BoneLength> prior = bone_lengths(Category::body);
  const std::vector<Vec3> x = body_at_prior_lengths(layout, prior);
  Mesh tubes;
  for (int j = 0; j < layout.num_joints(); ++j) {
    if (j == layout.root) continue;
    CylinderOptions o;
    o.base = x[layout.parents[j]];
    o.axis = x[j] - o.base;
    o.radius = 0.01;
    o.segments = 16;
    o.stacks = 4;
    if (o.axis.norm() > 1e-9) append_mesh(tubes, make_cylinder(o));
  }
  const SurfaceWinding shape(tubes);
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(x, candidates, parsed);
  const int hand = layout.joint("left_hand"), wrist = layout.parents[hand];
  ASSERT_EQ(layout.joint_names[wrist], "left_wrist");
  const Vec3 decoy = x[wrist] + (x[hand] - x[wrist]).norm() * Vec3(0, 0, -1);
  decoy_for(hand, decoy, 0.6, 0.4, x, candidates, parsed);
  std::vector<ParsedJoint> blind = parsed;
  choose_chains(layout, prior, candidates, blind);
  EXPECT_LT((to_cartesian(blind[hand].position) - decoy).norm(), 1e-12);  // the stronger peak
  choose_chains(layout, prior, candidates, parsed, &shape);
  expect_at(layout, parsed, x);
}

TEST(JointMapSkeleton, FingersChooseApartFromEachOther) {
  const CategoryLayout layout = category_layout(Category::hand);
  const std::vector<BoneLength> prior = bone_lengths(Category::hand);
  // fingers fanned 0.5 rad apart in the plane z = 0.1, every bone at its prior's median
  std::vector<Vec3> x(layout.num_joints(), Vec3(0.0, 0.0, 0.1));
  for (int f = 0; f < layout.num_branches(); ++f) {
    const double a = 0.5 * (f - 2);
    int parent = layout.root;
    for (int j : layout.branches[f].joints) x[j] = x[parent] + prior[j].median * Vec3(std::cos(a), std::sin(a), 0), parent = j;
  }
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(x, candidates, parsed);
  // the ring tip's map is stronger at the little fingertip, which the little finger needs
  const int ring = layout.joint("ring4"), pinky = layout.joint("pinky4");
  decoy_for(ring, x[pinky], 1.0, 0.5, x, candidates, parsed);
  choose_chains(layout, prior, candidates, parsed);
  expect_at(layout, parsed, x);
}

TEST(JointMapSkeleton, FrontAndHindLegsChooseApartFromEachOther) {
  const CategoryLayout layout = category_layout(Category::quadruped);
  const std::vector<BoneLength> prior = bone_lengths(Category::quadruped);
  // the spine and head along +x, the tail up +z; each leg's first bone down and to its side,
  // the others down and toward the other leg of its side (the front legs back, the hind legs
  // forward), so the front and hind paws stand about 0.2 apart; every bone at its prior's median
  std::vector<Vec3> x(layout.num_joints(), Vec3(-0.45, 0.0, 0.2));
  const auto leg = [](const std::string& n) { return n.rfind("front", 0) == 0 || n.rfind("hind", 0) == 0; };
  for (int j : parents_first(layout)) {
    if (j == layout.root) continue;
    const std::string& n = layout.joint_names[j];
    const int parent = layout.parents[j];
    const double side = n.find("left") != std::string::npos ? 1 : -1;
    Vec3 dir = n.rfind("tail", 0) == 0 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
    if (leg(n)) dir = !leg(layout.joint_names[parent]) ? Vec3(0, side, -1) : Vec3(n[0] == 'f' ? -0.6 : 0.6, 0, -1);
    x[j] = x[parent] + prior[j].median * dir.normalized();
  }
  const int hind = layout.joint("hind_left_paw"), front = layout.joint("front_left_paw");
  ASSERT_LT((x[hind] - x[front]).norm(), 0.25);
  std::vector<std::vector<ParsedJoint>> candidates;
  std::vector<ParsedJoint> parsed;
  exact_candidates(x, candidates, parsed);
  // the hind left paw's map is much stronger at the front left paw, which the front leg takes
  // (a bone to it from the hind ankle is 4.7 spreads longer than the prior's median: a penalty
  // of 0.9 against the confidences' log ratio of 1.6)
  decoy_for(hind, x[front], 1.0, 0.2, x, candidates, parsed);
  choose_chains(layout, prior, candidates, parsed);
  expect_at(layout, parsed, x);
}

TEST(JointMapSkeleton, RejectsMapsOfTheWrongSize) {
  EXPECT_THROW(skeleton_from_joint_maps(ImageStack(9, 8, 8), category_layout(Category::hand)), InvalidArgument);
}

}  // namespace
}  // namespace supple
