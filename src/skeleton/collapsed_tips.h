#pragma once
// Chain ends the maps cannot resolve: an animal's ear or tail tip spans a pixel or two of the
// heatmaps, so its joints parse onto one blob at its base (on 120 validation-seed animals the
// ears' last bone comes out under 0.3 of its true length in 80-90 % of shapes, the hind paws on
// their ankles in 45 %). The surface still shows how far the chain reaches: this lays such a
// collapsed end along it, moves a tail's end out to the tail's tip, places a body's feet and
// hands where their labels lie in their bones' reach, and an animal's ear tips where theirs lie
// on the way to the ear's tip. Canonical frame (1 = the bounding radius).
#include <string>
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// Chosen on 120 validation-seed animals of the training mix (`supple eval`, all passes): CDJ
/// 2.26 without; collapsed 0.3 / 0.5 / 0.7 / 1 with reach 0.65: 2.21 / 2.19 / 2.19 / 2.23;
/// collapsed 0.5 with reach 0.5 / 0.65 / 0.8: 2.19 / 2.19 / 2.21 (IoU 66.6 % without, 71.7 %
/// at 0.5 and 0.65); cone 0.3 / 0.5 / 0.8 (collapsed 0.3, reach 0.8): 2.23 / 2.23 / 2.25, none
/// 2.29.
struct CollapsedTipOptions {
  /// A bone counts as collapsed when shorter than this fraction of its prior median length
  /// (category/bone_lengths.h).
  double collapsed = 0.5;
  /// The re-laid end reaches at most this fraction of the way to the chain's farthest surface
  /// point (its last joint lies inside, short of the extremity).
  double reach = 0.65;
  /// Only surface points within this cosine of the chain's onward direction (the anchor's parent
  /// -> the anchor) count: the head's own surface around an ear's base does not.
  double cone = 0.5;
};

/// For `skeleton.category` "body", "hand" or "quadruped" (joints named as in the layout; others
/// are left alone): each leaf's collapsed suffix (the leaf and its ancestors up the leaf's
/// branch whose bones are collapsed) is laid out from its anchor (the first joint above it that
/// is not collapsed, at most the branch's junction) toward the farthest point of `surface` from
/// the anchor among those in the cone whose nearest bone of the skeleton is one of the
/// suffix's, at the prior median bone lengths, scaled down to `reach` of that distance when the
/// surface ends sooner. Nothing moves when no such point lies beyond the current leaf.
/// `surface`: points on the shape (mesh vertices or a cloud), canonical frame. Returns how many
/// joints moved.
int stretch_collapsed_tips(Skeleton& skeleton, const std::vector<Vec3>& surface, const CollapsedTipOptions& options = {});

/// The categories extraction stretches (skeleton/extract_pipeline.h): quadrupeds only. On 120
/// validation-seed shapes (`supple eval`), CDJ without -> with: quadrupeds 2.26 -> 2.19, bodies
/// 2.78 -> 2.84 (their hands, laid out toward the finger tips, came out worse; 2.80 at collapsed
/// 0.2 or reach 0.4), hands 3.74 -> 3.74.
bool stretches_collapsed_tips(const std::string& category);

/// How reach_tail_end finds the tail's tip and the centre of its round end.
struct TailEndOptions {
  /// Only surface points within this cosine of the last bone's direction, seen from its parent,
  /// count toward the tip.
  double cone = 0.5;
  /// The end cap: the points within this many radii of the tip along the axis (1: a hemisphere).
  double cap_window = 1.0;
  /// Rounds of the cap fit, each with the window of the radius the last one found.
  int cap_rounds = 3;
  /// Fewer points in the window than this: no fit, the leaf goes one radius short of the tip.
  int min_cap_points = 5;
};

/// A tail's last joint that stops short of the tail's end (on 120 validation-seed animals, 1.97
/// of the 9.2 of its bone short in the median, within the IoU's bound in 14 % of shapes): the
/// training rigs put it one tip radius inside the surface's extremity, and their tails have equal
/// bones. For a "quadruped" skeleton with a leaf in its layout's "tail" branch: the farthest point
/// of `surface` from the leaf's parent among those whose nearest bone of the skeleton is the
/// leaf's, within the cone of that bone's direction (`options.cone`), is the tip; the leaf moves
/// onto the ray from its parent to the tip, to the centre of the sphere fitted to those points
/// near the tip (the generator's tails end in a round cap about the last joint), or one radius
/// short of the tip where no sphere fits (the radius: the leaf's distance to `surface` before the
/// move), and the tail's joints between its first and the leaf are spread to equal bones along
/// the chain as it then runs. Nothing moves when the tip is no farther from the parent than the
/// leaf already is. `surface`: points on the shape (mesh vertices or a cloud), canonical frame.
/// Returns whether the tail moved.
/// On 120 validation-seed animals (`supple eval`, CDJ / IoU %; extraction runs it before the limb
/// centring): plain 1.30 / 80.92 without, 1.27 / 83.30 with; the training mix (bushy tails 0.3,
/// stocky 0.3, varied 0.4, carried tails 0.3) 1.84 / 79.09 and 1.80 / 80.94. After the
/// centring instead: 1.28 / 82.66 and 1.81 / 80.49; the leaf moved without the spread, after
/// the centring: 1.27 / 81.98 and 1.83 / 79.58.
/// The cap's centre for the radius (later models and steps; `supple eval` on the same seed, the
/// plain animals and the training mix): one radius short 1.245 / 84.58 and 1.782 / 82.25; the
/// cap fitted in a window of 0.7 / 1 / 1.5 radii 1.241 / 84.55 and 1.774 / 82.26, 1.238 / 84.91
/// and 1.765 / 82.56, 1.240 / 84.94 and 1.783 / 82.14; one round of the fit (window 1) 1.247 /
/// 84.39 and 1.777 / 82.29. The last tail joint within its bound: 54 and 64 of 120 -> 62 and 75.
/// A hand's fingertips, whose training labels lie one radius inside too, came out worse (120
/// validation-seed hands 2.38 / 79.43 without; all five fingers 2.71 / 78.49, the pinky alone
/// 2.40 / 79.80) and are left alone.
bool reach_tail_end(Skeleton& skeleton, const std::vector<Vec3>& surface, const TailEndOptions& options = {});

/// Where a leaf's label lies in the reach of its bone: `fraction` of the way from its parent to
/// the farthest reach of the surface beyond it, along its bone.
struct LeafReach {
  std::string joint;
  double fraction = 0;
};

/// The leaves extraction places by their reach (skeleton/extract_pipeline.h): a body's feet 0.7357
/// of the way from the ankle to the toes' tip, its hands 0.5471 from the wrist to the fingertips
/// (medians over 120 training-seed bodies of the training mix, `python3 scripts/leaf_reach.py DIR
/// foot hand`; the interquartile ranges on 120 validation-seed bodies 0.012 and 0.005, where the
/// maps place the feet and hands along their bones to about 0.5 and 0.9 units, against IoU bounds
/// of 0.76 and 0.99). None for other categories: an animal's paws, ear tips and tail end and a
/// hand's fingertips came out no better in an offline check on 120 validation-seed shapes (the
/// ear tips go by their tip reach instead, measured_tip_reaches).
std::vector<LeafReach> measured_leaf_reaches(const std::string& category);

struct LeafReachOptions {
  /// Only surface points within this cosine of the leaf's bone count (seen from its parent).
  double cone = 0.5;
  /// A leaf that would move further than this (canonical units) stays where it is: where the
  /// bone points off the limb, its cone finds another part's surface. Chosen on the final joints
  /// of five 120-shape validation-seed body sets (as for ChainFractionOptions::weight), from
  /// `supple eval --joints-csv` with and without the move: the feet and hands within their
  /// bounds 820 of 2400 as extracted, 1350 / 1361 / 1366 moved at most 0.025 / 0.03 / 0.04, 1362
  /// moved however far (the hands up to 0.22).
  double max_move = 0.04;
};

/// Each leaf of `skeleton` named in `reaches` (no children, a parent) moves along its bone (the
/// unit u of parent p -> leaf) to p + fraction * r u, r the farthest (v - p).u over the points v
/// of `surface` whose nearest bone of the skeleton is the leaf's and that lie in the cone (v -
/// p).u >= cone |v - p|; all from the positions before any moved. A leaf with no such point, of
/// zero length, or that would move further than options.max_move stays. `surface`: points on
/// the shape (mesh vertices or a cloud), canonical frame. Returns how many moved.
int place_leaves_by_reach(Skeleton& skeleton, const std::vector<Vec3>& surface, const std::vector<LeafReach>& reaches,
                          const LeafReachOptions& options = {});

/// Where a chain's last joint lies toward the point its surface tapers to on its axis (an
/// animal's ear): `fraction` of the way from the chain's `base` (an ancestor of `joint`) to the
/// farthest point of the chain's surface.
struct TipReach {
  std::string joint;
  std::string base;
  double fraction = 0;
};

/// The chain ends extraction places by their tip reach (skeleton/extract_pipeline.h): an
/// animal's ear tips (ear3), 0.6972 of the way from the ear's base (ear1) to the ear's tip (the
/// median over 120 training-seed animals of the training mix, `python3 scripts/leaf_reach.py DIR
/// ear3@ear1`; the generator puts ear3 at 0.75 of the ear's axis, and the axis ends one cap
/// radius inside the tip). None for other categories: a body's feet and hands on the ray to their
/// farthest point came out far worse than by their reach along the bone (LeafReach; the toes'
/// and fingers' farthest point lies off the limb's axis).
std::vector<TipReach> measured_tip_reaches(const std::string& category);

struct TipReachOptions {
  /// Only surface points within this cosine of the chain's line (base -> end) count.
  double cone = 0.5;
  /// A chain end that would move further than this (canonical units) stays, and its chain with
  /// it: the cone found another part's surface. On 120 validation-seed animals and 120 of the
  /// training mix (`supple eval`, CDJ / IoU %), with the ear tips by their tip reach: no bound
  /// 1.229 / 86.06 and 1.781 / 82.99, bounds of 0.05 / 0.1 / 0.2: 1.229 / 86.06 and 1.759 /
  /// 83.60, 1.229 / 86.06 and 1.740 / 83.59, as with none.
  double max_move = 0.1;
};

/// Each joint of `skeleton` named in `reaches` whose `base` is an ancestor moves onto the ray
/// from the base b to the tip: the farthest point of `surface` along the unit u of b -> joint
/// among those whose nearest bone of the skeleton is one of the chain's (the bones below b down
/// to the joint) and that lie in the cone (v - b).u >= cone |v - b|; it goes `fraction` of the
/// way to the tip, and the chain's joints between keep their fraction of the way from b to it
/// (their projection on the line before). All from the positions before any moved; a chain with
/// no such point, of zero length, or whose end would move further than options.max_move stays.
/// `surface`: points on the shape (mesh vertices or a cloud), canonical frame. Returns how many
/// chain ends moved.
/// The ear tips by their tip reach, last in extraction (`supple eval`, CDJ / IoU % without ->
/// with): 120 validation-seed animals 1.238 / 84.91 -> 1.229 / 86.06, 120 of the training mix
/// 1.765 / 82.56 -> 1.740 / 83.59; the ears' two outer joints within their bounds 339 and 319 of
/// 480 -> 372 and 352 (the tips alone 149 and 144 of 240 -> 169 and 165).
int place_at_tip_reach(Skeleton& skeleton, const std::vector<Vec3>& surface, const std::vector<TipReach>& reaches,
                       const TipReachOptions& options = {});

}  // namespace supple
