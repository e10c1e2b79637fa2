#pragma once
// Joints the joint maps place steadily too far along (or short of) their bone. An animal's ear
// base comes out about 1.4 units (0.16 of its bone from the head) further up the ear than its
// label in 88 % of training-seed animals, against an IoU bound of about 3 (the label lies where
// the ear's tube starts on the skull, under the blend that joins the two). Such
// an offset is a property of the trained weights, measured on shapes of the training seed with
// the offsets off (scripts/bone_offsets.py over `supple eval --no-bone-offsets --joints-csv`),
// and is remeasured when the model changes. Frame: any (the offsets are fractions of bones).
#include <string>
#include <vector>

#include "core/skeleton.h"

namespace supple {

/// One joint's offset: it moves by `fraction` times its bone (its parent -> it) along that bone
/// (negative: toward the parent).
struct BoneOffset {
  std::string joint;
  double fraction = 0;
};

/// The offsets extraction applies to a category's skeletons ("body", "hand", "quadruped"; none
/// for others), measured for the shipped joint models on 120 shapes of the training seed and
/// mix (models/README.md gives the commands). Kept where they helped on 120 validation-seed
/// shapes (`supple eval`, CDJ / IoU % without -> with): animals, the ear bases and the head:
/// plain 1.27 / 83.30 -> 1.26 / 84.21, the training mix 1.80 / 80.89 -> 1.79 / 81.55. Not kept:
/// the neck's second joint, the ankles and the tail's second and last joints of animals too
/// (plain 83.84 %, the mix 81.66 %); a body's hands and feet (0.104 and 0.042 of their bones
/// outward; bodies with hair and clothes 2.04 / 59.92 -> 2.06 / 59.42, arms hanging 2.40 / 53.53
/// -> 2.44 / 52.14), the hands alone as measured on training-seed bodies with hair 0.3 and
/// clothes 0.3 (0.091: 2.04 / 60.56 but 2.43 / 52.83); a hand's middle fingertip (0.042; 2.38 /
/// 79.43 -> 2.39 / 79.38).
std::vector<BoneOffset> measured_bone_offsets(const std::string& category);

/// Moves each joint of `skeleton` named in `offsets` that has a parent by its fraction of its
/// bone, all from the positions before any moved (a joint's bone is the one it was extracted
/// with). Joints not found, roots and zero-length bones are left alone. Returns how many moved.
int offset_along_bones(Skeleton& skeleton, const std::vector<BoneOffset>& offsets);

}  // namespace supple
