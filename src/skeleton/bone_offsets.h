#pragma once
// Joints the joint maps place steadily off their labels: too far along (or short of) their bone,
// or too near their mirror partner. An animal's ear base comes out about 1.4 units (0.16 of its
// bone from the head) further up the ear than its label in 88 % of training-seed animals,
// against an IoU bound of about 3 (the label lies where the ear's tube starts on the skull,
// under the blend that joins the two), and 0.09 of that bone nearer the other ear (78 %); a
// body's foot 0.036 of its bone (about 0.5 units) nearer the other foot in 84 % of training-seed
// bodies, against a bound of 0.76. Such an offset is a property of the trained weights, measured
// on shapes of the training seed with the offsets and the chain fractions off
// (scripts/bone_offsets.py over `supple eval --no-bone-offsets --no-chain-fractions
// --joints-csv`), and is remeasured when the model changes. Frame: any (the offsets are
// fractions of bones).
#include <string>
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// One joint's offset, in fractions of its bone's length (its parent -> it): `along` that bone
/// (negative: toward the parent), then `apart` across it, away from its mirror partner (the joint
/// of the other side's name; negative: toward it).
struct BoneOffset {
  std::string joint;
  double along = 0;
  double apart = 0;
};

/// The offsets extraction applies to a category's skeletons ("body", "hand", "quadruped"; none
/// for others), measured for the shipped joint models on 120 shapes of the training seed and
/// mix (models/README.md gives the commands). Kept where they helped on 120 validation-seed
/// shapes (`supple eval`, CDJ / IoU % without -> with):
/// - animals, the ear bases and the head along their bones: plain 1.27 / 83.30 -> 1.26 / 84.21,
///   the training mix 1.80 / 80.89 -> 1.79 / 81.55; then the ear bases and the ears' middle
///   joints apart (with the chain fractions, skeleton/chain_fractions.h): 1.25 / 84.34 -> 1.24 /
///   84.58 and 1.79 / 81.92 -> 1.78 / 82.25; the five real animals 5.91 -> 5.88;
/// - bodies, the feet and wrists apart (the same way): with hair and clothes 2.01 / 60.83 ->
///   2.01 / 61.34, arms hanging 2.39 / 55.10 -> 2.38 / 56.32, symmetric 0.93 / 75.89 -> 0.91 /
///   80.81, long-limbed chibi 1.29 / 58.33 -> 1.29 / 58.60, chibi 1.56 / 55.63 -> 1.55 / 55.89;
///   the five real humans 3.64 -> 3.63.
/// Not kept (an offline check on the same sets' final joints): the ear tips apart, a body's feet
/// along (fewer within their bounds on two of five sets). Not kept earlier:
/// the neck's second joint, the ankles and the tail's second and last joints of animals too
/// (plain 83.84 %, the mix 81.66 %); a body's hands and feet (0.104 and 0.042 of their bones
/// outward; bodies with hair and clothes 2.04 / 59.92 -> 2.06 / 59.42, arms hanging 2.40 / 53.53
/// -> 2.44 / 52.14), the hands alone as measured on training-seed bodies with hair 0.3 and
/// clothes 0.3 (0.091: 2.04 / 60.56 but 2.43 / 52.83); a hand's middle fingertip (0.042; 2.38 /
/// 79.43 -> 2.39 / 79.38).
std::vector<BoneOffset> measured_bone_offsets(const std::string& category);

/// Moves each joint of `skeleton` named in `offsets` that has a parent by its offset, all from the
/// positions before any moved (a joint's bone and its direction from its partner are those it was
/// extracted with). Joints not found, roots and zero-length bones are left alone, and a joint
/// without a partner, or in line with its partner along its bone, only moves along it. Returns
/// how many moved.
int apply_bone_offsets(Skeleton& skeleton, const std::vector<BoneOffset>& offsets);

}  // namespace supple
