#pragma once
// Joints whose place between their neighbours the labels fix more tightly than the joint maps
// find it. A body's wrist lies 0.704 of the way from its elbow to its hand, with a spread of
// 0.018 over training-seed bodies, while the maps place it along the forearm to about 1.4 units
// (median, against an IoU bound of about 1). Such a fraction is a property of the category's
// labels, measured on generated training-seed shapes (scripts/bone_lengths.py), and the joint
// moves toward it along the line from its parent to its one child, keeping its offset across
// that line. Frame: any (fractions of the parent -> child line).
#include <string>
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// Where a joint's label lies between its parent p and its one child c: the fraction f of
/// (joint - p).(c - p) = f |c - p|^2 (0 at the parent, 1 at the child).
struct ChainFraction {
  std::string joint;
  double fraction = 0;
};

/// The fractions extraction places a category's joints at ("body", "hand", "quadruped"; none for
/// others): medians over 100 training-seed shapes of the training mix (`supple generate --count
/// 100`, bodies `--seed 1`, animals `--seed 3`, with the shares of models/README.md's latest
/// commands; `python3 scripts/bone_lengths.py DIR`), for the joints where moving toward them
/// helped on 120-shape validation-seed sets (`supple eval`, CDJ / IoU % without -> with):
/// - a body's wrists, collars and spine2 (spread 0.018, 0.038, 0.022): with hair and clothes
///   2.04 / 59.92 -> 2.01 / 60.83, arms hanging 2.40 / 53.53 -> 2.39 / 55.10, long-limbed chibi
///   1.34 / 55.48 -> 1.29 / 58.33; the five real humans 3.64 / 34.98 -> 3.64 / 38.89;
/// - an animal's ears' middle joints (at 0.6 of the ear's last two bones in every label):
///   plain 1.26 / 84.21 -> 1.25 / 84.34, the training mix 1.79 / 81.55 -> 1.79 / 81.92; the five
///   real animals 5.92 / 17.8 -> 5.91 / 17.8.
/// Not applied: a hand's joints and the rest of the body's and the animal's (an offline check on
/// the same sets' joints moved halfway: fewer within their bounds, or no more).
std::vector<ChainFraction> measured_chain_fractions(const std::string& category);

struct ChainFractionOptions {
  /// How far a joint moves from where the maps put it along its parent -> child line toward its
  /// fraction (0: not at all, 1: onto it). Chosen offline on the final joints of five 120-shape
  /// validation-seed body sets (with hair and clothes, arms hanging, long-limbed and short chibi,
  /// symmetric; `supple eval --joints-csv`): the wrists and collars within their IoU bounds 1172
  /// of 2400 as extracted, 1365 / 1399 / 1348 moved 0.5 / 0.75 / 1 of the way.
  double weight = 0.75;
};

/// Moves each joint of `skeleton` named in `fractions` that has a parent and exactly one child
/// along the line from the parent to the child, by options.weight of the way from its own
/// fraction to the named one, all from the positions before any moved. Joints not found, roots,
/// joints with no or several children and parents at their child are left alone. Returns how
/// many moved.
int place_at_chain_fractions(Skeleton& skeleton, const std::vector<ChainFraction>& fractions,
                             const ChainFractionOptions& options = {});

}  // namespace supple
